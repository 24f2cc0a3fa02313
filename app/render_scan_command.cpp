// shellfrag render-scan RUN.h5 -o scan.png: the fragments of a simulated run laid flat on a
// page and rasterised as a scanner would see them (imaging/render_scan.hpp), with optional
// seeded scanner noise, plus the ground truth beside the image (scan.truth.h5: the exact pixel
// mass of every piece, imaging/scan_truth.hpp). Synthetic data, marked as such.
#include <iostream>
#include <memory>
#include <string>
#include <string_view>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/imaging/render_scan_files.hpp"
#include "terminal_progress.hpp"

namespace shellfrag::app {
namespace {

using namespace shellfrag::imaging;

void run_render_scan(RenderRequest request) {
  request.command = command_line();
  TerminalProgress progress("render-scan");
  const RenderedFiles files =
      render_scan_to_files(request, [&](std::string_view stage, double done) { progress.update(stage, done); });
  progress.finish();

  const RenderedScan& scan = files.scan;
  const std::string& truth = files.truth_file;
  const RenderSettings& s = request.settings;
  const PieceTotals pieces = piece_totals(scan, s.dust_px);
  std::cout << "wrote " << request.image_file << " (" << scan.image.width << " x " << scan.image.height << " px, "
            << shortest_decimal(s.dpi) << " dpi, page " << significant(scan.page_width_mm, 4) << " x "
            << significant(scan.page_height_mm, 4) << " mm";
  if (scan.page_grown) std::cout << ", grown beyond " << s.page << " to fit the pieces";
  std::cout << ") and " << truth << " (synthetic ground truth)\n";
  std::cout << "shell: " << shortest_decimal(s.shell_diameter_mm)
            << " mm diameter (R = " << significant(files.shell.radius, 4) << " m of the run); " << scan.pieces.size()
            << " pieces, " << pieces.total_px << " px in all; " << pieces.below_dust << " below the dust cut-off of "
            << s.dust_px << " px (" << pieces.below_dust_px << " px, kept in the total mass)";
  if (pieces.hole_px > 0) std::cout << "; " << pieces.hole_px << " px of holes inside pieces";
  std::cout << '\n';
  std::cout << "unrolling: Lambert equal-area about each fragment's centre; planar / spherical area = "
            << significant(scan.planar_to_sphere, 6) << "; widest piece reaches "
            << significant(scan.max_angular_radius_deg, 3) << " deg from its centre\n";
  if (s.noisy()) {
    std::cout << "noise: blur " << shortest_decimal(s.blur_px) << " px, illumination drop "
              << shortest_decimal(s.illumination) << ", gaussian sigma " << shortest_decimal(s.noise)
              << " grey levels, " << scan.speck_px.size() << " dust specks";
    if (scan.specks_not_placed > 0) std::cout << " (" << scan.specks_not_placed << " found no free place)";
    std::cout << "; seed " << s.seed << '\n';
  } else {
    std::cout << "noise: none (two grey levels: scan --no-fill-holes gives back the true masses exactly)\n";
  }
  // The truth is each piece's own pixels (area_px): scan must not fill holes, or an enclosed
  // hole, often where another piece was cut out, is counted as mass.
  std::cout << "scan it with: shellfrag scan " << request.image_file << " --no-fill-holes --dust " << s.dust_px << '\n';
}

}  // namespace

void add_render_scan_command(CLI::App& app) {
  auto o = std::make_shared<RenderRequest>();
  const RenderSettings d;
  CLI::App* sub = app.add_subcommand(
      "render-scan", "Lay the fragments of a run flat and rasterise them as a synthetic scan with ground truth");
  sub->add_option("run", o->run, "Run file of shellfrag simulate (.h5)")->required();
  sub->add_option("-o,--output", o->image_file, "Scan image to write (.png, with its dpi)")->required();
  sub->add_option("--truth", o->truth_file, "Ground-truth file (.h5; default: the image's name with .truth.h5)");
  sub->add_option("--dpi", o->settings.dpi, "Scanner resolution (default " + shortest_decimal(d.dpi) + ")");
  sub->add_option("--shell-diameter-mm", o->settings.shell_diameter_mm,
                  "Diameter of the physical shell in mm (default " + shortest_decimal(d.shell_diameter_mm) + ")");
  sub->add_option("--page", o->settings.page, "Page size: a4 (default), letter or fit (grown when the pieces need it)");
  sub->add_option("--margin-mm", o->settings.margin_mm,
                  "Free border of the page (default " + shortest_decimal(d.margin_mm) + " mm)");
  sub->add_option("--gap-mm", o->settings.gap_mm,
                  "Least gap between pieces (default " + shortest_decimal(d.gap_mm) + " mm)");
  sub->add_option(
      "--dust", o->settings.dust_px,
      "Dust cut-off in px the truth is stated for; specks are smaller (default " + std::to_string(d.dust_px) + ")");
  sub->add_option("--blur", o->settings.blur_px, "Gaussian blur sigma in px (default 0)");
  sub->add_option("--illumination", o->settings.illumination,
                  "Relative brightness drop across the page, uneven lamp (default 0)");
  sub->add_option("--noise", o->settings.noise, "Gaussian scanner noise sigma in grey levels (default 0)");
  sub->add_option("--dust-specks", o->settings.dust_specks, "Number of dust specks on the page (default 0)");
  sub->add_option("--seed", o->settings.seed, "Seed of the noise and the specks (default 1)")->check(seed_value());
  sub->add_option("--compression", o->compression, "PNG compression level 0-9 (default 6; 9: smallest, slowest)")
      ->check(CLI::Range(0, 9));
  sub->callback([o] { run_render_scan(*o); });
}

}  // namespace shellfrag::app
