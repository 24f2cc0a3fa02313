#pragma once
// The text `shellfrag criticality` prints: the averages per control value, the critical point,
// the transition, the exponents beside the paper's, the collapse and tau by MLE. The numbers
// are criticality.json's (criticality_json.hpp); this is their reading for a person.
#include <ostream>
#include <string_view>

#include "shellfrag/sweep/criticality_analysis.hpp"
#include "shellfrag/sweep/sweep_results.hpp"

namespace shellfrag::sweep {

// The summary to `out`; what the reader must know about the folder or a fit (tasks without a
// complete run file, a tau that needs care) to `warnings`, one line each, "warning: ...".
void write_criticality_text(std::ostream& out, std::ostream& warnings, const SweepResults& results,
                            const CriticalityAnalysis& analysis, const CriticalityOptions& options,
                            std::string_view folder);

}  // namespace shellfrag::sweep
