#pragma once
// The fields of one estimator row and of one likelihood-ratio test in JSON, written the same
// way by every tool that reports them (`shellfrag fit --json`, the report's fit numbers).
#include "shellfrag/compare/estimator_table.hpp"
#include "shellfrag/compare/vuong_test.hpp"
#include "shellfrag/core/json_writer.hpp"

namespace shellfrag {

// Into the object the caller has open: n, n_tail, tau, tau_err, tau_low, tau_high, xmin, xmax,
// ks, p_value, m0, m0_err, log_likelihood, error (null when the method gave a result).
void write_estimator_row_fields(JsonWriter& json, const EstimatorRow& row);

// Into the object the caller has open: alternative, nested, xmin, log_likelihood_ratio,
// normalised_ratio, p_value, p_value_chi2, favoured.
void write_vuong_fields(JsonWriter& json, const VuongResult& test, double xmin);

}  // namespace shellfrag
