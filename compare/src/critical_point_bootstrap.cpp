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

RealizationResampler::RealizationResampler(const std::vector<std::vector<std::uint64_t>>& group_seeds) {
  for (const auto& g : group_seeds) seeds_.insert(seeds_.end(), g.begin(), g.end());
  std::sort(seeds_.begin(), seeds_.end());
  seeds_.erase(std::unique(seeds_.begin(), seeds_.end()), seeds_.end());
  for (const auto& g : group_seeds) {
    sizes_.push_back(g.size());
    std::vector<std::size_t> at(seeds_.size(), g.size());
    bool complete = g.size() == seeds_.size();
    for (std::size_t i = 0; i < g.size() && complete; ++i) {
      const auto k = static_cast<std::size_t>(std::lower_bound(seeds_.begin(), seeds_.end(), g[i]) - seeds_.begin());
      if (at[k] != g.size()) complete = false;  // a seed twice
      at[k] = i;
    }
    index_.push_back(complete ? std::move(at) : std::vector<std::size_t>{});
  }
}

void RealizationResampler::draw(Rng& rng, std::vector<std::vector<std::size_t>>& picks) const {
  std::vector<std::size_t> drawn(seeds_.size());
  for (auto& d : drawn) d = seeds_.empty() ? 0 : rng.below(seeds_.size());
  picks.resize(sizes_.size());
  for (std::size_t g = 0; g < sizes_.size(); ++g) {
    picks[g].clear();
    if (!index_[g].empty()) {
      for (std::size_t d : drawn) picks[g].push_back(index_[g][d]);
    } else {
      for (std::size_t i = 0; i < sizes_[g]; ++i) picks[g].push_back(rng.below(sizes_[g]));
    }
  }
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
  std::vector<std::vector<std::uint64_t>> seeds;
  std::vector<const std::vector<EventObservables>*> members;
  const auto in_fit = [&](double x) {
    const auto in = [x](const LineFit& l) { return l.points > 0 && x >= l.x_low && x <= l.x_high; };
    return in(fit.largest_above) || in(fit.mass_above) ||
           (fit.both_branches && (in(fit.largest_below) || in(fit.mass_below)));
  };
  for (const auto& [control, group] : groups) {
    if (group.size() < 2 && in_fit(control)) out.no_error_reason = kOneSeedReason;
    seeds.emplace_back();
    for (const auto& e : group) seeds.back().push_back(e.seed);
    members.push_back(&group);
  }
  if (!out.no_error_reason.empty()) {
    out.replicates = 0;
    return out;
  }
  const RealizationResampler resampler(seeds);
  std::vector<std::vector<std::size_t>> picks;
  std::vector<EventObservables> drawn;
  for (std::size_t r = 0; r < replicates; ++r) {
    Rng rng = Rng::stream(seed, r);
    resampler.draw(rng, picks);
    drawn.clear();
    for (std::size_t g = 0; g < members.size(); ++g) {
      for (std::size_t i : picks[g]) drawn.push_back((*members[g])[i]);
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

double critical_error(const CriticalPoint& fit, const CriticalBootstrap& boot) {
  const double sd = boot.critical.sd;
  if (!std::isfinite(sd)) return fit.grid_resolution > 0.0 ? fit.grid_resolution : sd;
  return std::hypot(sd, fit.grid_resolution);
}

}  // namespace shellfrag
