#include "shellfrag/report/report_inputs.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/sha256.hpp"
#include "shellfrag/imaging/experiment_file.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::report {
namespace {

InputFile describe_file(const std::string& path, const std::string& role) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file (" + role + ")");
  InputFile f;
  f.path = path;
  f.role = role;
  f.bytes = std::filesystem::file_size(path, ec);
  f.sha256 = sha256_file(path);
  return f;
}

Series series(const h5::File& file, const std::string& name) {
  Series s;
  const std::string base = "observables/" + name;
  if (!file.has(base + "/time") || !file.has(base + "/value")) return s;
  s.time = file.read_doubles(base + "/time");
  s.value = file.read_doubles(base + "/value");
  if (s.time.size() != s.value.size())
    throw InputError(file.file_name() + ": /" + base + ": time and value differ in length");
  return s;
}

void require_sample(const MassSample& s, const std::string& path) {
  if (s.masses.empty()) throw InputError(path + ": the fragment-mass sample is empty");
  if (!(s.total_mass > 0)) throw InputError(path + ": the sample states no total mass");
}

}  // namespace

ExperimentInput read_experiment(const std::string& path) {
  ExperimentInput e;
  e.file = describe_file(path, "experiment");
  e.label = std::filesystem::path(path).stem().string();
  imaging::ExperimentRecord r = imaging::read_experiment_file(path);
  e.sample = std::move(r.sample);
  e.file.written_by = r.written_by;
  e.file.command = r.command;
  require_sample(e.sample, path);
  e.images = std::move(r.images);
  e.settings = std::move(r.settings);
  e.synthetic = r.synthetic;
  e.metadata = r.metadata;
  return e;
}

ModelInput read_model(const std::string& path) {
  ModelInput m;
  m.file = describe_file(path, "model");
  m.label = std::filesystem::path(path).stem().string();
  if (!h5::has_hdf5_signature(path))
    throw InputError(path + ": not an HDF5 run file (model runs come from shellfrag simulate)");
  const h5::File file = h5::File::open_read(path);
  if (!file.has("particles/shell/initial_position") || !file.has("fragments")) {
    throw InputError(path + ": not a run file of shellfrag simulate (no /particles/shell or /fragments)");
  }
  const SampleFile sf = read_mass_sample(path);
  m.sample = sf.sample;
  m.file.written_by = sf.written_by;
  require_sample(m.sample, path);
  if (file.has("parameters")) {
    const h5::Group p = file.open_group("parameters");
    m.scene = p.string_attribute("scene").value_or("");
    m.file.command = p.string_attribute("command").value_or("");
    m.seed = static_cast<std::int64_t>(p.number_attribute("seed").value_or(0));
  }
  if (!m.scene.empty()) {
    Config scene = Config::from_string(m.scene, path + ":/parameters/@scene");
    m.load_kind = scene.text("load.kind", "");
    if (m.load_kind == "impact" && scene.contains("load.energy")) {
      m.load = scene.number("load.energy", 0);
      m.load_text = "E0 = " + significant(m.load, 4) + " J";
    } else if (m.load_kind == "impact" && scene.contains("load.velocity")) {
      m.load = scene.number("load.velocity", 0);
      m.load_text = "v0 = " + significant(m.load, 4) + " m/s";
    } else if (m.load_kind == "pressure") {
      m.load = scene.number("load.pressure", 0);
      m.load_text = "P0 = " + significant(m.load, 4) + " Pa";
    }
  }
  if (file.has("run")) {
    const h5::Group run = file.open_group("run");
    m.wall_time_s = run.number_attribute("wall_time_s").value_or(0);
    m.affine_c = run.number_attribute("affine_elastic_constant_C").value_or(0);
  }
  m.kinetic = series(file, "kinetic_energy");
  m.elastic = series(file, "elastic_energy");
  m.pressure_work = series(file, "pressure_work");
  m.dissipated = series(file, "dissipated_energy");
  m.broken_energy = series(file, "broken_spring_energy");
  m.bending = series(file, "bending_energy");
  m.angular = series(file, "angular_energy");
  m.plate = series(file, "plate_energy");
  m.dv = series(file, "relative_volume_change");
  m.intact_springs = series(file, "intact_springs");
  if (file.has("breaks/time")) m.break_time = file.read_doubles("breaks/time");
  m.positions = file.read_doubles("particles/shell/initial_position");
  m.nodes = static_cast<std::int64_t>(m.positions.size() / 3);
  if (file.has("particles/shell/final_position"))
    m.final_positions = file.read_doubles("particles/shell/final_position");
  if (m.final_positions.size() != m.positions.size()) m.final_positions.clear();
  if (file.has("particles/shell/fragment")) m.node_fragment = file.read_int64("particles/shell/fragment");
  if (m.node_fragment.size() != static_cast<std::size_t>(m.nodes)) m.node_fragment.clear();
  if (file.has("connectivity/springs")) m.springs = static_cast<std::int64_t>(file.shape("connectivity/springs").at(0));
  m.node_mass_min = m.sample.resolution_limit;
  return m;
}

JsonInput read_json_input(const std::string& path, const std::string& role) {
  JsonInput input{describe_file(path, role), {}};
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw InputError(path + ": cannot read (" + role + ")" + errno_reason());
  input.document = parse_json(text.str(), path);
  return input;
}

}  // namespace shellfrag::report
