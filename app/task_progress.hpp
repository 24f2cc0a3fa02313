#pragma once
// One line per finished task of a sweep or a match: "[k/n] NAME: 352 fragments, Mmax/Mtot =
// 0.12, wall 14 s", with the time left when stdout is a terminal.
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <string>

#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sweep/sweep_runner.hpp"
#include "shellfrag/sweep/sweep_task.hpp"

namespace shellfrag::app {

// The time left, from the mean wall time per finished task so far (tasks run side by side, so
// this is the sweep's own rate): "ETA 3 min 20 s".
inline std::string eta_text(double elapsed_s, std::size_t finished, std::size_t to_run) {
  if (finished == 0 || finished >= to_run) return "";
  const long left = std::lround(elapsed_s / static_cast<double>(finished) * static_cast<double>(to_run - finished));
  return "; ETA " + (left >= 60 ? std::to_string(left / 60) + " min " : std::string()) + std::to_string(left % 60) +
         " s";
}

// `elapsed_s`: since the first task started; `indent` before the line (match nests them).
inline void print_finished_task(const sweep::SweepTask& task, const sweep::TaskRecord& r, std::size_t finished,
                                std::size_t to_run, double elapsed_s, const std::string& indent = "") {
  // On a terminal each line ends with the time left; logs and pipes get the lines alone.
  static const bool terminal = ::isatty(STDOUT_FILENO) != 0;
  std::string line = indent + "[" + std::to_string(finished) + "/" + std::to_string(to_run) + "] " + task.name + ": ";
  if (r.status == sweep::TaskStatus::done) {
    line += std::to_string(r.fragments) + " fragments, Mmax/Mtot = " + significant(r.largest_fraction, 4) + ", wall " +
            significant(r.wall_seconds, 3) + " s";
  } else {
    line += "FAILED: " + r.error;
  }
  if (r.runner > 0) line += " (rank " + std::to_string(r.runner) + ")";
  if (terminal) {
    line += eta_text(elapsed_s, finished, to_run);
  }
  std::cout << line << std::endl;
}

}  // namespace shellfrag::app
