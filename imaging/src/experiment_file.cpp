#include "shellfrag/imaging/experiment_file.hpp"

#include <algorithm>
#include <utility>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::imaging {

ExperimentRecord read_experiment_file(const std::string& path) {
  ExperimentRecord e;
  SampleFile sf = read_mass_sample(path);
  e.sample = std::move(sf.sample);
  e.written_by = sf.written_by;
  for (const auto& [k, v] : e.sample.provenance) {
    if (k == "synthetic" && v == "true") e.synthetic = true;
  }
  if (sf.format != SampleFormat::hdf5) return e;
  const h5::File file = h5::File::open_read(path);
  e.command = file.string_attribute("command").value_or("");
  e.settings = file.string_attribute("settings").value_or("");
  e.metadata = read_experiment_metadata(file);
  if (!file.has("images")) return e;
  const h5::Group images = file.open_group("images");
  std::vector<std::pair<std::int64_t, ScannedImageRecord>> ordered;
  for (const auto& name : images.children()) {
    const h5::Group g = images.open_group(name);
    ScannedImageRecord info;
    info.name = name;
    info.file = g.string_attribute("file").value_or(name);
    info.fragments = static_cast<std::int64_t>(g.number_attribute("fragments").value_or(0));
    info.dust_count = static_cast<std::int64_t>(g.number_attribute("dust_count").value_or(0));
    info.dpi = g.number_attribute("dpi_x").value_or(0);
    if (g.has("area_px")) info.masses = g.read_doubles("area_px");
    info.total_px = g.number_attribute("total_px").value_or(0);
    ordered.emplace_back(static_cast<std::int64_t>(g.number_attribute("index").value_or(0)), std::move(info));
  }
  std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [index, info] : ordered) e.images.push_back(std::move(info));
  return e;
}

}  // namespace shellfrag::imaging
