#pragma once
// Likelihood-ratio tests of the power law against alternatives on the same tail m >= xmin
// (Vuong 1989; Clauset, Shalizi and Newman, SIAM Review 51, 661, 2009, section 5 and
// appendix C). Each model is fitted by maximum likelihood to the tail:
//   power_law         p ~ m^-tau                                (tau = 1 + n / sum ln(m/A))
//   lognormal         p ~ exp(-(ln m - mu)^2 / (2 sigma^2)) / m, truncated to m >= A
//   exponential       p ~ exp(-lambda m)                       (lambda = 1 / (mean - A))
//   cutoff_power_law  p ~ m^-tau exp(-m/m0)                    (cutoff_power_law.hpp)
// with A = xmin for continuous data. For discrete data all four use the midpoint rule
// (normalisation from A = xmin - 1/2), so the ratio compares like with like; the exact discrete
// power law of power_law_fit.hpp is not mixed in. The midpoint rule bends the models by
// eps ~ tau (tau + 1) / (24 xmin^2); over n masses that moves R by about n eps^2, enough for a
// log-normal to "win" on an exact discrete power law at xmin = 2. So discrete data with
// n eps^2 > 0.1 are refused (InputError naming the xmin that would do; src/midpoint_rule.hpp).
//
// R = sum_i [ln p_pl(m_i) - ln p_alt(m_i)]: R > 0 favours the power law. Non-nested
// alternatives (lognormal, exponential): p = erfc(|R| / sqrt(2 n sigma^2)), sigma^2 the
// variance of the pointwise differences (CSN eq. C.6), the probability of a |R| this large
// if both fit equally well. Nested (the power law is the cut-off model at 1/m0 = 0, on the
// boundary of its parameter space): 2|R| follows the 50:50 mixture of chi^2_0 and chi^2_1
// (Self and Liang 1987), so p = erfc(sqrt(|R|)) / 2, half the plain chi^2_1 tail.
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/compare/cutoff_power_law.hpp"
#include "shellfrag/compare/power_law_fit.hpp"

namespace shellfrag {

struct VuongResult {
  std::string alternative;  // "lognormal", "exponential", "cutoff_power_law"
  bool nested = false;
  double log_likelihood_ratio = 0.0;  // R
  double normalised_ratio = 0.0;      // R / (sqrt(n) sigma)
  double p_value = 0.0;
  // Nested only: the plain chi^2_1 tail erfc(sqrt|R|) that CSN and the powerlaw package report
  // (twice p_value), for comparison with published tables; NaN for non-nested alternatives.
  double p_value_chi2 = std::numeric_limits<double>::quiet_NaN();
  std::string favoured;  // "power_law", the alternative, or "neither" (p >= significance)
  // The alternative's fitted parameters: lognormal (mu, sigma); exponential (lambda, -);
  // cutoff_power_law (tau, m0).
  double parameter1 = 0.0;
  double parameter2 = 0.0;
};

struct VuongOptions {
  MassKind kind = MassKind::continuous;
  double xmin = 0.0;          // > 0
  double significance = 0.1;  // as in CSN
  // The cut-off fit of these masses at the same kind and xmin, when the caller already has it
  // (it is not refitted then); nullptr: fitted here.
  const CutoffPowerLawFit* cutoff = nullptr;
};

// All three alternatives, in the order above. InputError for bad masses, too few distinct
// masses above xmin, or discrete data where the midpoint rule is too coarse (above).
std::vector<VuongResult> vuong_tests(std::span<const double> masses, const VuongOptions& options,
                                     std::string_view where = "sample");

}  // namespace shellfrag
