#pragma once
// The bin centres of the least-squares line through F(m) as the user writes them
// (fit --ls-range LO:HI, either end may be empty).
#include <string>
#include <utility>

namespace shellfrag {

// "LO:HI" -> {LO, HI}, numbers >= 0 with LO below HI; an empty end is NaN (EstimatorOptions:
// from xmin, to the largest mass). UsageError naming --ls-range otherwise.
std::pair<double, double> parse_ls_range(const std::string& text);

}  // namespace shellfrag
