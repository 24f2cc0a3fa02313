#pragma once
// Global threshold by Otsu's rule (N. Otsu, IEEE Trans. SMC 9, 62, 1979), on a histogram.
#include <cstdint>
#include <optional>
#include <span>

namespace shellfrag::imaging {

// The grey level t that maximises the between-class variance w0 w1 (mu0 - mu1)^2 of the split
// {values <= t} | {values > t}, over t in [0, histogram.size() - 2]. Where several t give the
// same maximum (a histogram with an empty gap between two populations: every t in the gap is
// optimal), the middle of that run of t is returned (rounded down), so that an image with
// two grey levels a < b is split at (a + b - 1) / 2 rather than at a. nullopt for a
// histogram with fewer than two occupied levels (a blank page: nothing to split).
std::optional<int> otsu_threshold(std::span<const std::uint64_t> histogram);

}  // namespace shellfrag::imaging
