#include "shellfrag/imaging/scan_truth.hpp"

#include <functional>

#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::imaging {
namespace {

template <typename T>
void column(h5::Group& g, const std::string& name, const RenderedScan& scan,
            const std::function<T(const TruePiece&)>& get) {
  std::vector<T> values;
  values.reserve(scan.pieces.size());
  for (const auto& p : scan.pieces) values.push_back(get(p));
  g.write(name, std::span<const T>(values));
}

}  // namespace

MassSample truth_sample(const RenderedScan& scan, const RenderSettings& settings, const ShellGeometry& shell) {
  MassSample s;
  s.unit = "px";
  s.resolution_limit = static_cast<double>(settings.dust_px);
  double total = 0;
  for (const auto& p : scan.pieces) {
    total += static_cast<double>(p.area_px);
    if (!p.below_dust(settings.dust_px)) s.masses.push_back(static_cast<double>(p.area_px));
  }
  s.total_mass = total;
  s.provenance = {{"synthetic", "true"},
                  {"source", "shellfrag render-scan"},
                  {"run_file", shell.source},
                  {"run_seed", std::to_string(shell.seed)},
                  {"dpi", shortest_decimal(settings.dpi)},
                  {"shell_diameter_mm", shortest_decimal(settings.shell_diameter_mm)},
                  {"noise_seed", std::to_string(settings.seed)}};
  return s;
}

void write_scan_truth(const RenderedScan& scan, const RenderSettings& settings, const ShellGeometry& shell,
                      const TruthInfo& info, const std::filesystem::path& path, const std::string& display_name) {
  using I = std::int64_t;
  h5::File file = h5::File::create(path, display_name);
  file.set_attribute("written_by", written_by());
  file.set_attribute("shellfrag_kind", std::string_view("synthetic scan truth"));
  file.set_attribute("synthetic", std::string_view("true"));
  file.set_attribute("command", info.command);
  file.set_attribute("settings", info.settings_toml);
  file.set_attribute("image", info.image_file);
  file.set_attribute("run_file", shell.source);
  file.set_attribute("run_written_by", shell.written_by);
  file.set_attribute("run_seed", shell.seed);
  // What remakes the run, since the run file itself is often temporary: its command, resolved
  // scene and checksum.
  file.set_attribute("run_command", shell.run_command);
  file.set_attribute("run_scene", shell.scene);
  file.set_attribute("run_sha256", info.run_sha256);
  file.set_attribute("width", I{scan.image.width});
  file.set_attribute("height", I{scan.image.height});
  file.set_attribute("dpi", settings.dpi);
  file.set_attribute("page_width_mm", scan.page_width_mm);
  file.set_attribute("page_height_mm", scan.page_height_mm);
  file.set_attribute("page_grown", I{scan.page_grown ? 1 : 0});
  file.set_attribute("shell_diameter_mm", settings.shell_diameter_mm);
  file.set_attribute("planar_to_sphere_area", scan.planar_to_sphere);
  file.set_attribute("max_angular_radius_deg", scan.max_angular_radius_deg);
  file.set_attribute("dust_px", settings.dust_px);
  {
    h5::Group fragments = file.create_group("fragments");
    write_mass_sample(fragments, truth_sample(scan, settings, shell));
    std::vector<I> piece;
    for (std::size_t i = 0; i < scan.pieces.size(); ++i) {
      if (!scan.pieces[i].below_dust(settings.dust_px)) piece.push_back(static_cast<I>(i));
    }
    fragments.write("piece", std::span<const I>(piece));
  }
  {
    h5::Group g = file.create_group("pieces");
    column<I>(g, "fragment", scan, [](const TruePiece& p) { return p.flat.fragment; });
    column<I>(g, "node_count", scan, [](const TruePiece& p) { return p.flat.node_count; });
    column<double>(g, "sim_mass", scan, [](const TruePiece& p) { return p.flat.sim_mass; });
    column<double>(g, "sphere_area_mm2", scan, [](const TruePiece& p) { return p.flat.sphere_area_mm2; });
    column<double>(g, "planar_area_mm2", scan, [](const TruePiece& p) { return p.flat.planar_area_mm2; });
    column<double>(g, "angular_radius_deg", scan, [](const TruePiece& p) { return p.flat.angular_radius_deg; });
    column<I>(g, "area_px", scan, [](const TruePiece& p) { return p.area_px; });
    column<I>(g, "hole_px", scan, [](const TruePiece& p) { return p.hole_px; });
    column<double>(g, "cx", scan, [](const TruePiece& p) { return p.cx; });
    column<double>(g, "cy", scan, [](const TruePiece& p) { return p.cy; });
    column<I>(g, "bbox_x", scan, [](const TruePiece& p) { return I{p.bbox.x}; });
    column<I>(g, "bbox_y", scan, [](const TruePiece& p) { return I{p.bbox.y}; });
    column<I>(g, "bbox_w", scan, [](const TruePiece& p) { return I{p.bbox.w}; });
    column<I>(g, "bbox_h", scan, [](const TruePiece& p) { return I{p.bbox.h}; });
    const auto dust = settings.dust_px;
    column<I>(g, "below_dust", scan, [dust](const TruePiece& p) { return I{p.below_dust(dust) ? 1 : 0}; });
  }
  file.write("dust_specks", std::span<const I>(scan.speck_px));
  file.close();
}

}  // namespace shellfrag::imaging
