#pragma once
// How many tasks run at once on this machine (sweep --jobs, match --jobs).
#include <string>

namespace shellfrag::sweep {

// "auto" -> 0 (one per core, RunOptions::jobs), else a count in [1, 1024]; UsageError otherwise.
int parse_jobs(const std::string& text);

}  // namespace shellfrag::sweep
