// shellfrag render-scan RUN.h5 -o scan.png: the fragments of a simulated run laid flat on a
// page and rasterised as a scanner would see them (imaging/render_scan.hpp), with optional
// seeded scanner noise, plus the ground truth beside the image (scan.truth.h5: the exact pixel
// mass of every piece, imaging/scan_truth.hpp). Synthetic data, marked as such.
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/sha256.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/imaging/render_scan.hpp"
#include "shellfrag/imaging/scan_truth.hpp"
#include "shellfrag/imaging/shell_geometry.hpp"
#include "terminal_progress.hpp"

namespace shellfrag::app {
namespace {

using namespace shellfrag::imaging;

struct RenderOptions {
  std::string run, output, truth;
  int compression = 6;
  RenderSettings settings;
};

// "scan.png" -> "scan.truth.h5"
std::string default_truth_path(const std::string& png) {
  std::filesystem::path p(png);
  return p.replace_extension(".truth.h5").string();
}

std::string settings_toml(const RenderSettings& s) {
  std::ostringstream t;
  t << "dpi = " << shortest_decimal(s.dpi) << "\nshell_diameter_mm = " << shortest_decimal(s.shell_diameter_mm)
    << "\npage = \"" << s.page << "\"\nmargin_mm = " << shortest_decimal(s.margin_mm)
    << "\ngap_mm = " << shortest_decimal(s.gap_mm) << "\ndust_px = " << s.dust_px
    << "\nblur_px = " << shortest_decimal(s.blur_px) << "\nillumination = " << shortest_decimal(s.illumination)
    << "\nnoise = " << shortest_decimal(s.noise) << "\ndust_specks = " << s.dust_specks << "\nseed = " << s.seed
    << '\n';
  return t.str();
}

void run_render_scan(const RenderOptions& o) {
  require_output_extension(o.output, "-o", "render-scan writes PNG (it carries the dpi)", {".png"});
  const std::string truth = o.truth.empty() ? default_truth_path(o.output) : o.truth;
  require_output_extension(truth, "--truth", "the truth file is HDF5", {".h5", ".hdf5"});
  refuse_overwriting_inputs({{"run", o.run}}, {{"-o", o.output}, {"--truth", truth}});
  validate(o.settings);
  TerminalProgress progress("render-scan");
  progress.update("reading the run", 0);
  const ShellGeometry shell = read_shell_geometry(o.run);
  AtomicFile png(o.output), truth_file(truth);  // fail now on a missing folder
  const RenderedScan scan =
      render_scan(shell, o.settings, [&](std::string_view stage, double done) { progress.update(stage, done); });
  progress.update("writing the PNG", 0);
  const std::string run_sha256 = sha256_file(o.run);
  // Marked in the image itself (PNG tEXt Comment), so that scan and report can say so.
  const std::string comment = "synthetic: rendered by shellfrag render-scan from a simulated run (not a real scan); " +
                              written_by() + "; run sha256 " + run_sha256 + "; " + command_line();
  write_grey_image(scan.image, png.temp_path(), o.compression, comment);
  progress.update("writing the truth file", 0);
  write_scan_truth(scan, o.settings, shell, {command_line(), settings_toml(o.settings), o.output, run_sha256},
                   truth_file.temp_path(), truth);
  AtomicFile* const both[] = {&png, &truth_file};
  AtomicFile::commit_together(both);
  progress.finish();

  const RenderSettings& s = o.settings;
  std::int64_t total = 0, below = 0, below_px = 0, holes = 0;
  for (const auto& p : scan.pieces) {
    total += p.area_px;
    holes += p.hole_px;
    if (p.below_dust(s.dust_px)) {
      ++below;
      below_px += p.area_px;
    }
  }
  std::cout << "wrote " << o.output << " (" << scan.image.width << " x " << scan.image.height << " px, "
            << shortest_decimal(s.dpi) << " dpi, page " << significant(scan.page_width_mm, 4) << " x "
            << significant(scan.page_height_mm, 4) << " mm";
  if (scan.page_grown) std::cout << ", grown beyond " << s.page << " to fit the pieces";
  std::cout << ") and " << truth << " (synthetic ground truth)\n";
  std::cout << "shell: " << shortest_decimal(s.shell_diameter_mm)
            << " mm diameter (R = " << significant(shell.radius, 4) << " m of the run); " << scan.pieces.size()
            << " pieces, " << total << " px in all; " << below << " below the dust cut-off of " << s.dust_px << " px ("
            << below_px << " px, kept in the total mass)";
  if (holes > 0) std::cout << "; " << holes << " px of holes inside pieces";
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
  std::cout << "scan it with: shellfrag scan " << o.output << " --no-fill-holes --dust " << s.dust_px << '\n';
}

}  // namespace

void add_render_scan_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  const RenderSettings d;
  CLI::App* sub = app.add_subcommand(
      "render-scan", "Lay the fragments of a run flat and rasterise them as a synthetic scan with ground truth");
  sub->add_option("run", o->run, "Run file of shellfrag simulate (.h5)")->required();
  sub->add_option("-o,--output", o->output, "Scan image to write (.png, with its dpi)")->required();
  sub->add_option("--truth", o->truth, "Ground-truth file (.h5; default: the image's name with .truth.h5)");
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
