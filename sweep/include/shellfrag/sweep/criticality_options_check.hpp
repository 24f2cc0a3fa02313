#pragma once
// The criticality options as a user gives them (shellfrag criticality): checked before the
// sweep folder is read, and the bracket "LO:HI" read into the analysis's numbers.
#include "shellfrag/sweep/criticality_analysis.hpp"

namespace shellfrag::sweep {

// UsageError naming the option (--bootstrap, --window, --bins-per-decade, --min-nodes,
// --tau-max-u, --bracket) when one is out of range; reads a non-empty options.bracket_text
// into options.critical.bracket_low and bracket_high (LO below HI).
void resolve_criticality_options(CriticalityOptions& options);

}  // namespace shellfrag::sweep
