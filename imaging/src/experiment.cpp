#include "shellfrag/imaging/experiment.hpp"

#include <algorithm>
#include <functional>

#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/csv_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::imaging {
namespace {

std::vector<const ImageObject*> fragments_of(const ImageScan& scan) {
  std::vector<const ImageObject*> out;
  for (const auto& o : scan.objects) {
    if (o.kind == ObjectKind::fragment) out.push_back(&o);
  }
  return out;
}

template <typename T>
void write_column(h5::Group& group, const std::string& name, const std::vector<const ImageObject*>& objects,
                  const std::function<T(const ImageObject&)>& get) {
  std::vector<T> values;
  values.reserve(objects.size());
  for (const auto* o : objects) values.push_back(get(*o));
  group.write(name, std::span<const T>(values));
}

void write_image_group(h5::Group& images, const Experiment& e, std::size_t index) {
  const ScannedImage& image = e.images[index];
  const ImageScan& s = image.scan;
  h5::Group g = images.create_group(image.name);
  using I = std::int64_t;
  g.set_attribute("file", std::string_view(image.file));
  g.set_attribute("index", static_cast<I>(index));
  g.set_attribute("width", I{s.width});
  g.set_attribute("height", I{s.height});
  g.set_attribute("bit_depth", I{s.bit_depth});
  if (s.resolution) {
    g.set_attribute("dpi_x", s.resolution->dpi_x);
    g.set_attribute("dpi_y", s.resolution->dpi_y);
    g.set_attribute("pixel_area_mm2", s.resolution->pixel_area_mm2());
  }
  g.set_attribute("resolution_source", std::string_view(s.resolution ? s.resolution->source : "none"));
  if (!s.comment.empty()) g.set_attribute("comment", std::string_view(s.comment));
  g.set_attribute("synthetic", std::string_view(is_synthetic_comment(s.comment) ? "true" : "false"));
  g.set_attribute("foreground", name_of(e.settings.foreground));
  g.set_attribute("illumination", name_of(s.illumination));
  g.set_attribute("threshold_method", name_of(s.threshold_method));
  if (s.threshold) g.set_attribute("threshold", *s.threshold);
  g.set_attribute("connectivity", I{e.settings.connectivity});
  g.set_attribute("objects", static_cast<I>(s.objects.size()));
  g.set_attribute("fragments", s.count(ObjectKind::fragment));
  g.set_attribute("dust_count", s.count(ObjectKind::dust));
  g.set_attribute("dust_px", s.pixels(ObjectKind::dust));
  g.set_attribute("border_count", static_cast<I>(std::count_if(s.objects.begin(), s.objects.end(),
                                                               [](const auto& o) { return o.touches_border; })));
  g.set_attribute("border_excluded", s.count(ObjectKind::border));
  g.set_attribute("border_excluded_px", s.pixels(ObjectKind::border));
  g.set_attribute("foreground_px", s.foreground_px);
  g.set_attribute("hole_px", s.hole_px);
  g.set_attribute("objects_split", s.objects_split);
  g.set_attribute("total_px", s.total_px());
  g.set_attribute("settings", std::string_view(e.settings_toml));

  const auto f = fragments_of(s);
  write_column<I>(g, "label", f, [](const ImageObject& o) { return o.label; });
  write_column<I>(g, "area_px", f, [](const ImageObject& o) { return o.area_px; });
  if (s.resolution) {
    const double a = s.resolution->pixel_area_mm2();
    write_column<double>(g, "area_mm2", f, [a](const ImageObject& o) { return static_cast<double>(o.area_px) * a; });
  }
  write_column<double>(g, "cx", f, [](const ImageObject& o) { return o.cx; });
  write_column<double>(g, "cy", f, [](const ImageObject& o) { return o.cy; });
  write_column<I>(g, "bbox_x", f, [](const ImageObject& o) { return I{o.bbox_x}; });
  write_column<I>(g, "bbox_y", f, [](const ImageObject& o) { return I{o.bbox_y}; });
  write_column<I>(g, "bbox_w", f, [](const ImageObject& o) { return I{o.bbox_w}; });
  write_column<I>(g, "bbox_h", f, [](const ImageObject& o) { return I{o.bbox_h}; });
  write_column<I>(g, "perimeter_px", f, [](const ImageObject& o) { return o.perimeter_px; });
  write_column<double>(g, "eq_diameter_px", f, [](const ImageObject& o) { return o.eq_diameter_px; });
  write_column<I>(g, "touches_border", f, [](const ImageObject& o) { return I{o.touches_border ? 1 : 0}; });
  std::vector<I> dust;
  for (const auto& o : s.objects) {
    if (o.kind == ObjectKind::dust) dust.push_back(o.area_px);
  }
  g.write("dust_area_px", std::span<const I>(dust));
}

}  // namespace

void Experiment::add(std::string file, ImageScan scan) {
  std::string base = std::filesystem::path(file).filename().string();
  if (base.empty()) base = "image";
  std::string name = base;
  for (int k = 2; std::any_of(images.begin(), images.end(), [&](const auto& i) { return i.name == name; }); ++k) {
    name = base + "-" + std::to_string(k);
  }
  images.push_back({std::move(file), std::move(name), std::move(scan)});
}

bool Experiment::every_image_has_resolution() const {
  return !images.empty() &&
         std::all_of(images.begin(), images.end(), [](const auto& i) { return i.scan.resolution.has_value(); });
}

MassSample pooled_sample(const Experiment& e, bool in_mm2) {
  if (in_mm2 && !e.every_image_has_resolution()) {
    throw InputError("mm^2 sample needs a resolution for every image (give --dpi)");
  }
  MassSample sample;
  sample.unit = in_mm2 ? "mm2" : "px";
  double total = 0;
  std::int64_t dust_count = 0, dust_px = 0, border_count = 0, border_px = 0;
  for (const auto& image : e.images) {
    const ImageScan& s = image.scan;
    const double scale = in_mm2 ? s.resolution->pixel_area_mm2() : 1.0;
    for (const auto* o : fragments_of(s)) sample.masses.push_back(static_cast<double>(o->area_px) * scale);
    total += static_cast<double>(s.total_px()) * scale;
    sample.resolution_limit = std::max(sample.resolution_limit, static_cast<double>(e.settings.dust_px) * scale);
    dust_count += s.count(ObjectKind::dust);
    dust_px += s.pixels(ObjectKind::dust);
    border_count += s.count(ObjectKind::border);
    border_px += s.pixels(ObjectKind::border);
  }
  // The sum of the masses, computed like validate() does, may exceed `total` by rounding.
  sample.total_mass = std::max(total, sum_of_masses(sample.masses));
  const auto synthetic = static_cast<std::size_t>(std::count_if(
      e.images.begin(), e.images.end(), [](const auto& i) { return is_synthetic_comment(i.scan.comment); }));
  sample.provenance = {
      {"origin", "shellfrag scan of " + std::to_string(e.images.size()) + " image(s)"},
      // "true" when every image says in its file that it is synthetic (render-scan's PNG comment).
      {"synthetic", synthetic == e.images.size() ? "true"
                    : synthetic == 0             ? "false"
                                                 : "mixed"},
      {"dust", std::to_string(dust_count) + " objects under the " + std::to_string(e.settings.dust_px) +
                   " px cut-off, " + std::to_string(dust_px) + " px, counted in total_mass only"},
      {"border_excluded", std::to_string(border_count) + " objects touching the image edge, " +
                              std::to_string(border_px) + " px, counted in total_mass only"},
      {"command", e.command},
  };
  validate(sample, "scan");
  return sample;
}

void write_experiment_hdf5(const Experiment& e, const std::filesystem::path& path, const std::string& display_name) {
  h5::File file = h5::File::create(path, display_name);
  file.set_attribute("shellfrag_kind", std::string_view("experiment"));
  file.set_attribute("written_by", std::string_view(written_by()));
  file.set_attribute("command", std::string_view(e.command));
  file.set_attribute("settings", std::string_view(e.settings_toml));
  file.set_attribute("images", static_cast<std::int64_t>(e.images.size()));
  write_experiment_metadata(file, e.settings.experiment);
  std::vector<std::int64_t> image_index, label;
  for (std::size_t i = 0; i < e.images.size(); ++i) {
    for (const auto* o : fragments_of(e.images[i].scan)) {
      image_index.push_back(static_cast<std::int64_t>(i));
      label.push_back(o->label);
    }
  }
  for (const bool mm2 : {false, true}) {
    if (mm2 && !e.every_image_has_resolution()) continue;
    h5::Group group = file.create_group(mm2 ? "fragments_mm2" : "fragments");
    write_mass_sample(group, pooled_sample(e, mm2));
    group.write("image", std::span<const std::int64_t>(image_index));
    group.write("label", std::span<const std::int64_t>(label));
  }
  {
    h5::Group images = file.create_group("images");
    for (std::size_t i = 0; i < e.images.size(); ++i) write_image_group(images, e, i);
  }
  file.close();
}

void write_fragment_csv(const Experiment& e, std::ostream& out) {
  out << "image,label,area_px,area_mm2,cx,cy,bbox_x,bbox_y,bbox_w,bbox_h,perimeter_px,eq_diameter_px,touches_border\n";
  for (const auto& image : e.images) {
    const ImageScan& s = image.scan;
    const std::string name = csv_field(image.name);
    for (const auto* o : fragments_of(s)) {
      out << name << ',' << o->label << ',' << o->area_px << ',';
      if (s.resolution) out << shortest_decimal(static_cast<double>(o->area_px) * s.resolution->pixel_area_mm2());
      out << ',' << shortest_decimal(o->cx) << ',' << shortest_decimal(o->cy) << ',' << o->bbox_x << ',' << o->bbox_y
          << ',' << o->bbox_w << ',' << o->bbox_h << ',' << o->perimeter_px << ','
          << shortest_decimal(o->eq_diameter_px) << ',' << (o->touches_border ? 1 : 0) << '\n';
    }
  }
}

}  // namespace shellfrag::imaging
