#pragma once
// The files of `shellfrag criticality`: criticality.json (the resolved options, every control
// value's averages, the critical point, exponents with their bootstrap spread and the paper's
// value, the transition, the collapse and tau by MLE) and its two derived CSV tables. The
// report reads criticality.json (report/criticality_section).
#include <string>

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

}  // namespace shellfrag::sweep
