#pragma once
// One line per finished task of a sweep or a match (sweep/task_line.hpp), with the time left
// when stdout is a terminal.
#include <unistd.h>

#include <iostream>
#include <string>

#include "shellfrag/sweep/task_line.hpp"

namespace shellfrag::app {

// `elapsed_s`: since the first task started; `indent` before the line (match nests them).
inline void print_finished_task(const sweep::SweepTask& task, const sweep::TaskRecord& r, std::size_t finished,
                                std::size_t to_run, double elapsed_s, const std::string& indent = "") {
  // On a terminal each line ends with the time left; logs and pipes get the lines alone.
  static const bool terminal = ::isatty(STDOUT_FILENO) != 0;
  std::string line = indent + sweep::finished_task_line(task, r, finished, to_run);
  if (terminal) line += sweep::eta_text(elapsed_s, finished, to_run);
  std::cout << line << std::endl;
}

}  // namespace shellfrag::app
