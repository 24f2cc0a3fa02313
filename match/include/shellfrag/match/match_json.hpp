#pragma once
// match.json, the record of `shellfrag match`: at its top `matched` = {parameter ("energy" or
// "pressure"), value, low, high, unit, low_bounded, high_bounded, identifiable}, then the
// options and inputs, and every evaluation (load, round, runs, fragments above the cut and
// all four objectives with their errors), ascending in load.
#include <string>

#include "shellfrag/match/load_match.hpp"

namespace shellfrag::match {

std::string match_json(const LoadMatch& match, const MatchOptions& options);

}  // namespace shellfrag::match
