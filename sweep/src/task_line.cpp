#include "shellfrag/sweep/task_line.hpp"

#include <cmath>

#include "shellfrag/core/number_text.hpp"

namespace shellfrag::sweep {

std::string finished_task_line(const SweepTask& task, const TaskRecord& r, std::size_t finished, std::size_t to_run) {
  std::string line = "[" + std::to_string(finished) + "/" + std::to_string(to_run) + "] " + task.name + ": ";
  if (r.status == TaskStatus::done) {
    line += std::to_string(r.fragments) + " fragments, Mmax/Mtot = " + significant(r.largest_fraction, 4) + ", wall " +
            significant(r.wall_seconds, 3) + " s";
  } else {
    line += "FAILED: " + r.error;
  }
  if (r.runner > 0) line += " (rank " + std::to_string(r.runner) + ")";
  return line;
}

std::string eta_text(double elapsed_s, std::size_t finished, std::size_t to_run) {
  if (finished == 0 || finished >= to_run) return "";
  const long left = std::lround(elapsed_s / static_cast<double>(finished) * static_cast<double>(to_run - finished));
  return "; ETA " + (left >= 60 ? std::to_string(left / 60) + " min " : std::string()) + std::to_string(left % 60) +
         " s";
}

}  // namespace shellfrag::sweep
