#include "shellfrag/compare/critical_point_bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {

BootstrapSpread spread(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  BootstrapSpread s;
  s.replicates = values.size();
  if (values.size() < 2) return s;
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double ss = 0;
  for (double v : values) ss += (v - mean) * (v - mean);
  s.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
  std::sort(values.begin(), values.end());
  const auto quantile = [&](double q) {
    const double pos = q * static_cast<double>(values.size() - 1);
    const auto i = static_cast<std::size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < values.size() ? values[i] * (1 - f) + values[i + 1] * f : values[i];
  };
  s.low = quantile(0.16);
  s.high = quantile(0.84);
  return s;
}

CriticalBootstrap bootstrap_critical_point(std::span<const EventObservables> events, const CriticalPoint& fit,
                                           const CriticalOptions& options, std::size_t replicates, std::uint64_t seed) {
  std::map<double, std::vector<EventObservables>> groups;
  for (const auto& e : events) groups[e.control].push_back(e);
  CriticalOptions fixed = options;
  fixed.bracket_low = fit.bracket_low;
  fixed.bracket_high = fit.bracket_high;
  if (options.branches == CriticalOptions::Branches::automatic) {
    fixed.branches = fit.both_branches ? CriticalOptions::Branches::both : CriticalOptions::Branches::upper;
  }
  std::vector<double> c, alpha, beta, gamma, gamma_below;
  CriticalBootstrap out;
  out.replicates = replicates;
  std::vector<EventObservables> drawn;
  for (std::size_t r = 0; r < replicates; ++r) {
    Rng rng = Rng::stream(seed, r);
    drawn.clear();
    for (const auto& [control, group] : groups) {
      for (std::size_t i = 0; i < group.size(); ++i) drawn.push_back(group[rng.below(group.size())]);
    }
    try {
      const auto averages = control_averages(drawn);
      const CriticalPoint p = find_critical_point(averages, fixed);
      c.push_back(p.critical);
      alpha.push_back(p.alpha);
      beta.push_back(p.beta);
      gamma.push_back(p.gamma);
      gamma_below.push_back(p.gamma_below);
    } catch (const Error&) {
      ++out.failed;
    }
  }
  out.critical = spread(c);
  out.alpha = spread(alpha);
  out.beta = spread(beta);
  out.gamma = spread(gamma);
  out.gamma_below = spread(gamma_below);
  return out;
}

}  // namespace shellfrag
