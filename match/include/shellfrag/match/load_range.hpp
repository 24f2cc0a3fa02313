#pragma once
// The loads a match searches, as the user writes them (match --range LO:HI, J or Pa).
#include <string>
#include <utility>

namespace shellfrag::match {

// "LO:HI" -> {LO, HI} with 0 < LO < HI, both finite; UsageError naming --range otherwise.
std::pair<double, double> parse_load_range(const std::string& text);

}  // namespace shellfrag::match
