#pragma once
// What `shellfrag report` reads: experiment files (`shellfrag scan -o`, or any mass sample:
// HDF5, CSV, text), model run files (`shellfrag simulate`) and the JSON of the numerics and
// criticality studies, with what each holds beyond
// its fragment-mass sample. A field is empty when the file does not hold it, and the report
// leaves out what depends on it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/imaging/experiment_file.hpp"
#include "shellfrag/imaging/experiment_metadata.hpp"

namespace shellfrag::report {

// Facts every input file gets in the provenance section.
struct InputFile {
  std::string path;  // as named on the command line
  std::string role;  // "experiment", "model", "numerics" or "criticality"
  std::uintmax_t bytes = 0;
  std::string sha256;      // of the file's bytes
  std::string written_by;  // the shellfrag version that wrote it; empty for a foreign file
  std::string command;     // the command that wrote it, when stored
};

using ScannedImageInfo = imaging::ScannedImageRecord;

struct ExperimentInput {
  InputFile file;
  std::string label;                     // short name for legends: the file's stem
  MassSample sample;                     // /fragments: pixel masses
  std::vector<ScannedImageInfo> images;  // empty for a plain mass sample
  std::string settings;                  // scan settings (TOML), when stored
  bool synthetic = false;                // a render-scan page or a sample marked synthetic
  imaging::ExperimentMetadata metadata;  // what the lab stated (unstated for a plain sample)
};

// An observable of a run: (time [s], value) at the observation steps.
struct Series {
  std::vector<double> time, value;
  [[nodiscard]] bool empty() const { return time.empty(); }
};

struct ModelInput {
  InputFile file;
  std::string label;
  MassSample sample;      // /fragments: masses in kg
  std::string load_kind;  // "impact" or "pressure"
  double load = 0;        // E0 [J] (impact) or P0 [Pa] (pressure)
  std::string load_text;  // "E0 = 800 J"
  std::int64_t seed = 0, nodes = 0, springs = 0;
  double wall_time_s = 0;
  std::string scene;  // resolved scene (TOML)
  Series kinetic, elastic, pressure_work, dissipated, broken_energy, dv, intact_springs;
  // Stored in the optional terms, empty when the scene has none: bending hinges, angular
  // springs at the corners, the plate's contact [J].
  Series bending, angular, plate;
  std::vector<double> break_time;           // time of every break, ascending [s]
  std::vector<double> positions;            // (N, 3) initial positions [m]
  std::vector<double> final_positions;      // (N, 3) [m]; empty when the file has none
  std::vector<std::int64_t> node_fragment;  // (N)
  double affine_c = 0;                      // E_el = C e^2 of a uniform expansion [J]
  double node_mass_min = 0;                 // one node's mass: the resolution limit
};

// InputError naming the file for a missing, unreadable or empty input; a sample without a
// total mass cannot be put beside the others (masses are compared as fractions of it).
ExperimentInput read_experiment(const std::string& path);
ModelInput read_model(const std::string& path);

// A JSON document another command wrote for the report (numerics.json of `shellfrag numerics`,
// criticality.json of `shellfrag criticality`), with its checksum for the provenance.
struct JsonInput {
  InputFile file;
  JsonValue document;
};
// InputError naming the file when it is missing, unreadable or not valid JSON.
JsonInput read_json_input(const std::string& path, const std::string& role);

}  // namespace shellfrag::report
