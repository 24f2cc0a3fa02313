#pragma once
// Inside report/: what the plots of log-binned F(m) share (mass distributions, rescaled
// distributions, the matched experiment and model).
#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"

namespace shellfrag::report {

// The axes of such a plot: log-log, labelled in powers of ten, on a light grid.
inline constexpr std::string_view log_log_axes =
    "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid lc rgb '#dddddd'\n";

// The data block `name` for `using 1:2:3:4 with yerrorbars`: bin centre, F, F - error, F + error.
// The lower end stays above F / 1000, so that an error bar as large as F still ends on a log axis.
inline DataBlock error_bar_block(std::string name, std::span<const LogBin> bins) {
  DataBlock block{std::move(name), {{}, {}, {}, {}}};
  for (const LogBin& b : bins) {
    block.columns[0].push_back(b.centre);
    block.columns[1].push_back(b.density);
    block.columns[2].push_back(std::max(b.density - b.error, b.density * 1e-3));
    block.columns[3].push_back(b.density + b.error);
  }
  return block;
}

}  // namespace shellfrag::report
