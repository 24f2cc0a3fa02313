#pragma once
// Helpers for the statistical tests of compare/: reading the bundled reference files and the
// tolerance of an observed coverage fraction, derived from the binomial spread.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace shellfrag::testing {

inline std::vector<double> read_numbers(const std::string& path) {
  std::ifstream in(path);
  std::vector<double> v;
  for (double x = 0; in >> x;) v.push_back(x);
  return v;
}

inline std::string reference_file(const std::string& name) {
  return std::string(SHELLFRAG_SOURCE_DIR) + "/tests/data/clauset-examples/" + name;
}

// Expects that `hits` of `trials` intervals of nominal level `level` covered the truth, within
// `sigmas` binomial standard deviations sqrt(level (1 - level) / trials). With 4 sigma a
// correct interval fails about once in 16000 runs; the seeds are fixed, so a pass is stable.
inline void expect_coverage(std::size_t hits, std::size_t trials, double level, double sigmas,
                            const std::string& what) {
  const double rate = static_cast<double>(hits) / static_cast<double>(trials);
  const double tol = sigmas * std::sqrt(level * (1.0 - level) / static_cast<double>(trials));
  EXPECT_NEAR(rate, level, tol) << what << ": " << hits << " of " << trials << " intervals covered the truth";
}

}  // namespace shellfrag::testing
