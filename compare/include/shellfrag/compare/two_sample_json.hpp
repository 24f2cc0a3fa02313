#pragma once
// The fields of a two-sample comparison in JSON, written the same way by every tool that
// reports one (`shellfrag fit --json` comparisons, the report's comparison table numbers).
#include "shellfrag/compare/two_sample_test.hpp"
#include "shellfrag/core/json_writer.hpp"

namespace shellfrag {

// Into the object the caller has open: cut, n_a, n_b, ks, ks_p, ks_p_asymptotic, ad, ad_p,
// permutations, tau_a, tau_a_err, tau_b, tau_b_err, tau_difference (+ _err, _low, _high).
void write_two_sample_fields(JsonWriter& json, const TwoSampleComparison& comparison);

}  // namespace shellfrag
