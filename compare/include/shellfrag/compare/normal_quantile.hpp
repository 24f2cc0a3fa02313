#pragma once
// z of a two-sided normal interval: P(|Z| <= z) = confidence, e.g. 1.959964 for 0.95. The
// intervals of a difference of two taus (two_sample_test, the report's common-range tau)
// are value +- z * error.
namespace shellfrag {

// confidence in (0, 1).
double two_sided_normal_quantile(double confidence);

}  // namespace shellfrag
