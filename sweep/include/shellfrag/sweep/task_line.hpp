#pragma once
// The line that reports a finished task of a sweep or a match: "[k/n] NAME: 352 fragments,
// Mmax/Mtot = 0.12, wall 14 s" or "[k/n] NAME: FAILED: why", and the time left after it.
#include <cstddef>
#include <string>

#include "shellfrag/sweep/sweep_runner.hpp"
#include "shellfrag/sweep/sweep_task.hpp"

namespace shellfrag::sweep {

// `finished` of `to_run` tasks are done, this one included.
std::string finished_task_line(const SweepTask& task, const TaskRecord& record, std::size_t finished,
                               std::size_t to_run);

// The time left, from the mean wall time per finished task so far (tasks run side by side, so
// this is the sweep's own rate): "; ETA 3 min 20 s"; "" before the first and after the last.
std::string eta_text(double elapsed_s, std::size_t finished, std::size_t to_run);

}  // namespace shellfrag::sweep
