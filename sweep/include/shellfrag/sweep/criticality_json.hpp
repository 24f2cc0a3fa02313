#pragma once
// The files of `shellfrag criticality`: criticality.json (the resolved options, every control
// value's averages, the critical point, exponents with their bootstrap spread and the paper's
// value, the transition, the collapse and tau by MLE) and its two derived CSV tables. The
// report reads criticality.json (report/criticality_section).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "shellfrag/core/json_value.hpp"
#include "shellfrag/sweep/criticality_analysis.hpp"
#include "shellfrag/sweep/sweep_results.hpp"

namespace shellfrag::sweep {

struct CriticalityRecordSource {
  std::string folder;   // the sweep folder as given
  std::string command;  // the command line, stored for reproduction
};

// The text of criticality.json (ends with a newline).
std::string criticality_json(const SweepResults& results, const CriticalityAnalysis& analysis,
                             const CriticalityOptions& options, const CriticalityRecordSource& source);

// criticality-controls.csv: one row per control value; criticality-collapse.csv: one row per
// bin of every collapse curve. Both start with a comment naming criticality.json as their source.
std::string criticality_controls_csv(const CriticalityAnalysis& analysis, const std::string& command);
std::string criticality_collapse_csv(const CriticalityAnalysis& analysis, const std::string& command);

// What criticality.json says, the one struct its readers use: the analysis as far as the file
// holds it (no events; lines without their residual sums; tau by MLE only when fitted) and
// the sweep it describes.
struct CriticalityRecord {
  std::string folder;  // the sweep folder as the analysis was given it
  sim::Loading loading = sim::Loading::pressure;
  std::int64_t nodes = 0;
  std::size_t run_files = 0;
  std::size_t bootstrap_replicates = 0;
  std::string criterion;  // the abrupt / continuous criterion in words
  CriticalityAnalysis analysis;
  [[nodiscard]] std::string_view load() const { return sim::loading_name(loading); }
  [[nodiscard]] std::string_view control() const { return sim::load_symbol(loading); }
  [[nodiscard]] std::string_view unit() const { return sim::load_unit(loading); }
};

// The record of an analysis just made (what criticality_json writes, without reading it back).
CriticalityRecord criticality_record(const SweepResults& results, const CriticalityAnalysis& analysis,
                                     const CriticalityOptions& options, const std::string& folder);

// criticality.json parsed: InputError naming `source` and the field when one that the record
// needs is missing or of the wrong kind. Each realization's drop (older files) and tau by MLE
// may be absent.
CriticalityRecord read_criticality_record(const JsonValue& document, const std::string& source);

}  // namespace shellfrag::sweep
