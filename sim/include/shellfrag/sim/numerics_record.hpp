#pragma once
// The files of `shellfrag numerics`: numerics.json (the options, and per scene its file, the
// resolved scene and the work-precision study) and the tables ladder.csv, orders.csv and
// stability.csv, written and read here and nowhere else (the report's numerics section draws
// from the record).
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/sim/work_precision.hpp"

namespace shellfrag::sim {

struct NumericsScene {
  std::string file;            // the scene file as given
  std::string resolved_scene;  // every key with the value used (TOML)
  WorkPrecisionStudy study;
};

struct NumericsRecord {
  std::string command;  // the command line, stored for reproduction
  WorkPrecisionOptions options;
  std::vector<NumericsScene> scenes;
};

// One scene's study as a JSON object, as numerics.json holds it under "scenes" (the report's
// numerics section writes its numbers with it too).
void write_study_json(JsonWriter& json, const WorkPrecisionStudy& study);

// The text of numerics.json (ends with a newline); written_by is the version's.
std::string numerics_json(const NumericsRecord& record);

// One row per ladder point, convergence order or stability row of every scene (header first).
std::string numerics_ladder_csv(const NumericsRecord& record);
std::string numerics_orders_csv(const NumericsRecord& record);
std::string numerics_stability_csv(const NumericsRecord& record);

// numerics.json parsed: InputError naming `source` for a document of another kind, or naming
// the field that is missing or of the wrong kind.
NumericsRecord read_numerics_record(const JsonValue& document, std::string_view source);

}  // namespace shellfrag::sim
