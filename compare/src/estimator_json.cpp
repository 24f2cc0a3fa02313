#include "shellfrag/compare/estimator_json.hpp"

namespace shellfrag {

void write_estimator_row_fields(JsonWriter& j, const EstimatorRow& row) {
  j.key("n").value(row.n);
  j.key("n_tail").value(row.n_tail);
  j.key("tau").value(row.tau);
  j.key("tau_err").value(row.tau_err);
  j.key("tau_low").value(row.tau_low);
  j.key("tau_high").value(row.tau_high);
  j.key("xmin").value(row.xmin);
  j.key("xmax").value(row.xmax);
  j.key("ks").value(row.ks);
  j.key("p_value").value(row.p_value);
  j.key("m0").value(row.m0);
  j.key("m0_err").value(row.m0_err);
  j.key("log_likelihood").value(row.log_likelihood);
  if (row.error.empty()) {
    j.key("error").null();
  } else {
    j.key("error").value(row.error);
  }
}

void write_vuong_fields(JsonWriter& j, const VuongResult& v, double xmin) {
  j.key("alternative").value(v.alternative);
  j.key("nested").value(v.nested);
  j.key("xmin").value(xmin);
  j.key("log_likelihood_ratio").value(v.log_likelihood_ratio);
  j.key("normalised_ratio").value(v.normalised_ratio);
  j.key("p_value").value(v.p_value);
  j.key("p_value_chi2").value(v.p_value_chi2);
  j.key("favoured").value(v.favoured);
}

}  // namespace shellfrag
