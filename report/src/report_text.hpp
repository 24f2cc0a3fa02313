#pragma once
// Inside report/: small text helpers shared by the section builders.
#include <cmath>
#include <string>
#include <string_view>

#include "shellfrag/core/number_text.hpp"

namespace shellfrag::report {

// A number for a table: 4 significant digits, "–" when not finite.
inline std::string num(double x, int digits = 4) { return std::isfinite(x) ? significant(x, digits) : "–"; }

// "x &plusmn; e" for an HTML table: x to `digits` significant digits, e to 2; "-" when x is not
// finite, x alone when e is not.
inline std::string with_error(double x, double e, int digits = 4) {
  if (!std::isfinite(x)) return "-";
  return significant(x, digits) + (std::isfinite(e) ? " &plusmn; " + significant(e, 2) : "");
}

// A gnuplot string literal shown as plain text in enhanced mode: single-quoted, the enhanced
// markup characters escaped (egg_1 stays egg_1, not egg with a subscript 1).
inline std::string gp_text(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "''";
    } else {
      if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') out += '\\';
      out += c;
    }
  }
  return out + "'";
}

// Colour of sample i in every plot (experiments first, then models).
inline std::string sample_colour(std::size_t i) {
  static constexpr const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                            "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};
  return colours[i % (sizeof(colours) / sizeof(colours[0]))];
}

// <figure> with an inline SVG and a caption (caption is markup).
inline std::string figure_html(const std::string& svg, const std::string& caption) {
  return "<figure>\n" + svg + "\n<figcaption>" + caption + "</figcaption>\n</figure>\n";
}

}  // namespace shellfrag::report
