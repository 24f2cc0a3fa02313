#pragma once
// How much memory a reader may take for one input, so that a file that claims an enormous
// size (a decompression bomb, a corrupt header) is refused with the number instead of
// ending in std::bad_alloc or the kernel's OOM killer.
//
// The budget is the smallest of: the machine's MemAvailable (/proc/meminfo), the headroom
// of this process's cgroup (cgroup v2 memory.max - memory.current: a Slurm or container
// limit), and SHELLFRAG_MEMORY_LIMIT when set (bytes, or with a K, M, G or T suffix of
// powers of 1024, e.g. 4G). Unknown parts are left out; with none known there is no limit.
#include <cstdint>
#include <optional>
#include <string>

namespace shellfrag {

// The budget in bytes, nullopt when nothing bounds it. InputError for a malformed
// SHELLFRAG_MEMORY_LIMIT.
std::optional<std::uint64_t> memory_budget_bytes();

// "3.2 GB" (decimal units, two significant digits below 10).
std::string memory_text(double bytes);

// Throws InputError "WHAT needs about N GB of memory; M GB are available (...)" when `bytes`
// exceeds the budget.
void require_memory(double bytes, const std::string& what);

}  // namespace shellfrag
