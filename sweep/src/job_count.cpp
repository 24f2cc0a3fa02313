#include "shellfrag/sweep/job_count.hpp"

#include <exception>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::sweep {

int parse_jobs(const std::string& text) {
  if (text == "auto") return 0;
  std::size_t used = 0;
  int jobs = 0;
  try {
    jobs = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || jobs < 1 || jobs > 1024) {
    throw UsageError("--jobs " + text + ": must be auto or an integer in [1, 1024]");
  }
  return jobs;
}

}  // namespace shellfrag::sweep
