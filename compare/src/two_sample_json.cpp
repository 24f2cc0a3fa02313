#include "shellfrag/compare/two_sample_json.hpp"

namespace shellfrag {

void write_two_sample_fields(JsonWriter& w, const TwoSampleComparison& r) {
  w.key("cut").value(r.cut);
  w.key("n_a").value(r.n_a);
  w.key("n_b").value(r.n_b);
  w.key("ks").value(r.ks);
  w.key("ks_p").value(r.ks_p);
  w.key("ks_p_asymptotic").value(r.ks_p_asymptotic);
  w.key("ad").value(r.ad);
  w.key("ad_p").value(r.ad_p);
  w.key("permutations").value(r.permutations);
  w.key("tau_a").value(r.fit_a.tau);
  w.key("tau_a_err").value(r.fit_a.tau_err);
  w.key("tau_b").value(r.fit_b.tau);
  w.key("tau_b_err").value(r.fit_b.tau_err);
  w.key("tau_difference").value(r.tau_difference);
  w.key("tau_difference_err").value(r.tau_difference_err);
  w.key("tau_difference_low").value(r.tau_difference_low);
  w.key("tau_difference_high").value(r.tau_difference_high);
}

}  // namespace shellfrag
