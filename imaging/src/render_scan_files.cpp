#include "shellfrag/imaging/render_scan_files.hpp"

#include <filesystem>
#include <sstream>

#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/sha256.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/imaging/grey_image.hpp"
#include "shellfrag/imaging/scan_truth.hpp"

namespace shellfrag::imaging {

std::string default_truth_path(const std::string& image_file) {
  std::filesystem::path p(image_file);
  return p.replace_extension(".truth.h5").string();
}

std::string render_settings_toml(const RenderSettings& s) {
  std::ostringstream t;
  t << "dpi = " << shortest_decimal(s.dpi) << "\nshell_diameter_mm = " << shortest_decimal(s.shell_diameter_mm)
    << "\npage = \"" << s.page << "\"\nmargin_mm = " << shortest_decimal(s.margin_mm)
    << "\ngap_mm = " << shortest_decimal(s.gap_mm) << "\ndust_px = " << s.dust_px
    << "\nblur_px = " << shortest_decimal(s.blur_px) << "\nillumination = " << shortest_decimal(s.illumination)
    << "\nnoise = " << shortest_decimal(s.noise) << "\ndust_specks = " << s.dust_specks << "\nseed = " << s.seed
    << '\n';
  return t.str();
}

RenderedFiles render_scan_to_files(const RenderRequest& o, const RenderProgress& progress) {
  const auto stage = [&](std::string_view name, double done) {
    if (progress) progress(name, done);
  };
  require_output_extension(o.image_file, "-o", "render-scan writes PNG (it carries the dpi)", {".png"});
  RenderedFiles out;
  out.truth_file = o.truth_file.empty() ? default_truth_path(o.image_file) : o.truth_file;
  require_output_extension(out.truth_file, "--truth", "the truth file is HDF5", {".h5", ".hdf5"});
  refuse_overwriting_inputs({{"run", o.run}}, {{"-o", o.image_file}, {"--truth", out.truth_file}});
  validate(o.settings);
  stage("reading the run", 0);
  out.shell = read_shell_geometry(o.run);
  AtomicFile png(o.image_file), truth_file(out.truth_file);  // fail now on a missing folder
  out.scan = render_scan(out.shell, o.settings, progress);
  stage("writing the PNG", 0);
  const std::string run_sha256 = sha256_file(o.run);
  // Marked in the image itself (PNG tEXt Comment), so that scan and report can say so.
  const std::string comment = "synthetic: rendered by shellfrag render-scan from a simulated run (not a real scan); " +
                              written_by() + "; run sha256 " + run_sha256 + "; " + o.command;
  write_grey_image(out.scan.image, png.temp_path(), o.compression, comment);
  stage("writing the truth file", 0);
  write_scan_truth(out.scan, o.settings, out.shell,
                   {o.command, render_settings_toml(o.settings), o.image_file, run_sha256}, truth_file.temp_path(),
                   out.truth_file);
  AtomicFile* const both[] = {&png, &truth_file};
  AtomicFile::commit_together(both);
  return out;
}

PieceTotals piece_totals(const RenderedScan& scan, std::int64_t dust_px) {
  PieceTotals t;
  for (const auto& p : scan.pieces) {
    t.total_px += p.area_px;
    t.hole_px += p.hole_px;
    if (p.below_dust(dust_px)) {
      ++t.below_dust;
      t.below_dust_px += p.area_px;
    }
  }
  return t;
}

}  // namespace shellfrag::imaging
