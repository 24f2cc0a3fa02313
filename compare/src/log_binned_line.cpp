#include "shellfrag/compare/log_binned_line.hpp"

#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

LogBinnedLineFit fit_log_binned_line(const std::vector<LogBin>& bins, double lower, double upper) {
  std::vector<double> x;
  std::vector<double> y;
  LogBinnedLineFit f;
  for (const LogBin& b : bins) {
    if (b.centre < lower || b.centre > upper || !(b.density > 0)) continue;
    x.push_back(std::log10(b.centre));
    y.push_back(std::log10(b.density));
    f.count += b.count;
    if (x.size() == 1) f.lower_edge = b.lower;
    f.upper_edge = b.upper;
  }
  if (x.size() < 3) {
    throw InputError("least-squares line: " + std::to_string(x.size()) + " non-empty bins with centres in [" +
                     shortest_decimal(lower) + ", " + shortest_decimal(upper) + "] (at least 3 needed)");
  }
  const double k = static_cast<double>(x.size());
  double mx = 0.0;
  double my = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx /= k;
  my /= k;
  double sxx = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  const double slope = sxy / sxx;
  double rss = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (my + slope * (x[i] - mx));
    rss += r * r;
  }
  f.tau = -slope;
  f.tau_err = std::sqrt(rss / (k - 2.0) / sxx);
  f.intercept = my - slope * mx;
  f.lower = std::pow(10.0, x.front());
  f.upper = std::pow(10.0, x.back());
  f.bins = x.size();
  return f;
}

}  // namespace shellfrag
