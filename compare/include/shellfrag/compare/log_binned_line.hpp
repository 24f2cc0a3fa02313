#pragma once
// The fragmentation papers' estimator: a least-squares straight line through log10 F(m)
// against log10 m of the log-binned distribution (log_binning.hpp), F ~ m^-tau, over a stated
// range of bin centres. Offered beside the maximum-likelihood fits so a user sees the
// difference on their own data: Clauset et al. (SIAM Review 51, 661, 2009, section 3.1 and
// appendix A) show it is biased and its regression error is not a standard error of tau
// (bins are not independent, errors not Gaussian); tau_err here is the ordinary regression
// standard error of the slope, reported as such.
#include <cstddef>
#include <limits>
#include <vector>

#include "shellfrag/compare/log_binning.hpp"

namespace shellfrag {

struct LogBinnedLineFit {
  double tau = 0.0;        // minus the slope
  double tau_err = 0.0;    // regression standard error of the slope
  double intercept = 0.0;  // log10 F at m = 1
  double lower = 0.0;      // range of bin centres used
  double upper = 0.0;
  double lower_edge = 0.0;  // the masses used: [lower edge of the first bin, upper edge of the last)
  double upper_edge = 0.0;
  std::size_t bins = 0;   // bins used
  std::size_t count = 0;  // masses in those bins
};

// Ordinary least squares over the bins with lower <= centre <= upper. InputError when fewer
// than 3 bins fall in the range.
LogBinnedLineFit fit_log_binned_line(const std::vector<LogBin>& bins, double lower = 0.0,
                                     double upper = std::numeric_limits<double>::infinity());

}  // namespace shellfrag
