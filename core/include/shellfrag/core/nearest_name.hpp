#pragma once
// Suggestions for misspelt names (options, subcommands, config keys).
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace shellfrag {

// Levenshtein distance (insertions, deletions, substitutions; each costs 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `name`, if it is close enough to be a plausible typo:
// distance <= max(2, |name| / 3). Ties go to the first candidate.
std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string> candidates);

// " (did you mean 'x'?)" or "" when nothing is close: ready to append to a message.
std::string did_you_mean(std::string_view name, std::span<const std::string> candidates);

}  // namespace shellfrag
