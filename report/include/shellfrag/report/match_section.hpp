#pragma once
// The match section of the report, from the match.json of `shellfrag match`: the matched load
// with its interval, the objective against the load (with the interval shaded), F(m/M_shell)
// of the experiment beside the model's runs at the best evaluated load with the KS test, and
// the table of every evaluation.
#include <string>

#include "shellfrag/match/match_json.hpp"
#include "shellfrag/report/report_section.hpp"

namespace shellfrag::report {

// id "match". InputError when the experiment or a run file the record names is missing.
ReportSection match_section(const match::MatchRecord& record, double bins_per_decade);

}  // namespace shellfrag::report
