#include "shellfrag/compare/data_collapse.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "shellfrag/compare/critical_point_bootstrap.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

CollapseCurve make_curve(double control, const std::vector<CollapseEvent>& events, const CollapseOptions& options) {
  CollapseCurve curve;
  curve.control = control;
  curve.events = events.size();
  std::vector<double> masses;
  double sum = 0;
  std::size_t broke = 0;
  for (const auto& e : events) {
    if (std::isfinite(e.average_mass) && e.average_mass > 0) sum += e.average_mass, ++broke;
    for (double m : e.masses) {
      if (m >= options.min_mass) masses.push_back(m);
    }
  }
  curve.average_mass = broke > 0 ? sum / static_cast<double>(broke) : std::numeric_limits<double>::quiet_NaN();
  if (masses.empty() || !(curve.average_mass > 0)) return curve;
  LogBinOptions bins;
  bins.bins_per_decade = options.bins_per_decade;
  bins.lower = options.min_mass;
  for (const auto& b : log_binned_density(masses, bins)) {
    curve.u.push_back(b.centre / curve.average_mass);
    curve.density.push_back(b.density * static_cast<double>(masses.size()) / static_cast<double>(curve.events));
    curve.counts.push_back(b.count);
  }
  curve.used = curve.u.size() >= 2 && curve.average_mass >= std::pow(10.0, options.min_decades) * options.min_mass;
  return curve;
}

constexpr double kLog10e = 0.43429448190325176;

// Squared Poisson error of log10 F for a bin of `count` masses.
double log_variance(std::size_t count) { return kLog10e * kLog10e / static_cast<double>(count); }

// Weighted least squares of y on the basis {1, x1, x2} (3 x 3 normal equations, Gaussian elimination).
std::array<double, 3> least_squares3(const std::vector<std::array<double, 3>>& rows, const std::vector<double>& y,
                                     const std::vector<double>& w) {
  double a[3][4] = {};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] += w[k] * rows[k][i] * rows[k][j];
      a[i][3] += w[k] * rows[k][i] * y[k];
    }
  }
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int i = col + 1; i < 3; ++i) {
      if (std::abs(a[i][col]) > std::abs(a[pivot][col])) pivot = i;
    }
    for (int j = 0; j < 4; ++j) std::swap(a[col][j], a[pivot][j]);
    if (a[col][col] == 0.0) return {NAN, NAN, NAN};
    for (int i = 0; i < 3; ++i) {
      if (i == col) continue;
      const double f = a[i][col] / a[col][col];
      for (int j = col; j < 4; ++j) a[i][j] -= f * a[col][j];
    }
  }
  return {a[0][3] / a[0][0], a[1][3] / a[1][1], a[2][3] / a[2][2]};
}

}  // namespace

DataCollapse collapse_distributions(std::span<const double> controls,
                                    std::span<const std::vector<CollapseEvent>> curves,
                                    const CollapseOptions& options) {
  if (controls.size() != curves.size() || curves.size() < 2) {
    throw InputError("data collapse: " + std::to_string(curves.size()) + " curves; at least 2 needed");
  }
  DataCollapse out;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    if (curves[k].empty()) throw InputError("data collapse: a control value without events");
    out.curves.push_back(make_curve(controls[k], curves[k], options));
  }
  for (const auto& c : out.curves) out.curves_used += c.used ? 1 : 0;
  if (out.curves_used < 2) {
    out.delta_reason = std::to_string(out.curves_used) +
                       " curve(s) in the scaling regime (M >= 10^min_decades x the resolution); at least 2 needed";
    out.tau_reason = out.delta_reason;
    return out;
  }
  // Pairwise residuals a + delta b, a = log F_j - log F_k(interpolated), b = log M_j - log M_k,
  // weighted by w = 1 / (s_j^2 + s_k^2).
  const double adjacent = 1.0 / options.bins_per_decade;  // log10 distance of neighbouring bins
  double sab = 0, sbb = 0, saa = 0, sw = 0;
  for (std::size_t j = 0; j < out.curves.size(); ++j) {
    const auto& cj = out.curves[j];
    for (std::size_t k = 0; k < out.curves.size(); ++k) {
      const auto& ck = out.curves[k];
      if (j == k || !cj.used || !ck.used) continue;
      const double b = std::log10(cj.average_mass) - std::log10(ck.average_mass);
      for (std::size_t i = 0; i < cj.u.size(); ++i) {
        const double x = std::log10(cj.u[i]);
        const auto it = std::lower_bound(ck.u.begin(), ck.u.end(), cj.u[i]);
        if (it == ck.u.begin() || it == ck.u.end()) continue;  // outside curve k's range
        const auto hi = static_cast<std::size_t>(it - ck.u.begin());
        const double x0 = std::log10(ck.u[hi - 1]), x1 = std::log10(ck.u[hi]);
        if (x1 - x0 > 1.5 * adjacent) continue;  // an empty bin between: no interpolation across it
        const double f = (x - x0) / (x1 - x0);
        const double y0 = std::log10(ck.density[hi - 1]), y1 = std::log10(ck.density[hi]);
        const double yk = y0 + (y1 - y0) * f;
        const double vk = log_variance(ck.counts[hi - 1]) * (1 - f) + log_variance(ck.counts[hi]) * f;
        const double w = 1.0 / (log_variance(cj.counts[i]) + vk);
        const double a = std::log10(cj.density[i]) - yk;
        sab += w * a * b, sbb += w * b * b, saa += w * a * a, sw += w;
        ++out.overlaps;
      }
    }
  }
  if (out.overlaps == 0 || !(sbb > 0)) {
    out.delta_reason = "the used curves do not overlap in m/M";
    out.tau_reason = out.delta_reason;
    return out;
  }
  out.delta = -sab / sbb;
  out.quality = std::sqrt(std::max(0.0, saa + 2 * out.delta * sab + out.delta * out.delta * sbb) / sw);

  std::vector<std::array<double, 3>> rows;
  std::vector<double> y, w;
  double u_low = std::numeric_limits<double>::infinity(), u_high = 0;  // lower edge of the first bin, last centre
  const double half_bin = std::pow(10.0, -0.5 / options.bins_per_decade);
  for (const auto& c : out.curves) {
    if (!c.used) continue;
    for (std::size_t i = 0; i < c.u.size(); ++i) {
      if (c.u[i] > options.tau_max_u) continue;
      rows.push_back({1.0, std::log10(c.u[i]), c.u[i]});
      y.push_back(std::log10(c.density[i]) + out.delta * std::log10(c.average_mass));
      w.push_back(1.0 / log_variance(c.counts[i]));
      u_low = std::min(u_low, c.u[i] * half_bin), u_high = std::max(u_high, c.u[i]);
    }
  }
  out.tau_points = rows.size();
  out.tau_decades = rows.empty() ? 0.0 : std::max(0.0, std::log10(std::min(1.0, u_high) / u_low));
  if (rows.size() < 4) {
    out.tau_reason = std::to_string(rows.size()) + " collapsed points with m/M <= tau_max_u; at least 4 needed";
  } else if (out.tau_decades < options.min_tau_decades) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "fit range %.2g decades of m/M below 1 (< %.2g): the fit would see the cut-off",
                  out.tau_decades, options.min_tau_decades);
    out.tau_reason = buf;
  } else {
    const auto coef = least_squares3(rows, y, w);
    out.tau = -coef[1];
    out.cutoff_b = -coef[2];
  }
  return out;
}

CollapseBootstrap bootstrap_collapse(std::span<const double> controls,
                                     std::span<const std::vector<CollapseEvent>> curves, const CollapseOptions& options,
                                     std::size_t replicates, std::uint64_t seed) {
  CollapseBootstrap out;
  std::vector<std::vector<std::uint64_t>> seeds;
  for (const auto& c : curves) {
    if (c.size() < 2) out.no_error_reason = kOneSeedReason;
    seeds.emplace_back();
    for (const auto& e : c) seeds.back().push_back(e.seed);
  }
  if (!out.no_error_reason.empty()) return out;
  const RealizationResampler resampler(seeds);
  std::vector<std::vector<std::size_t>> picks;
  std::vector<double> delta, tau;
  std::vector<std::vector<CollapseEvent>> drawn(curves.size());
  for (std::size_t r = 0; r < replicates; ++r) {
    Rng rng = Rng::stream(seed, r);
    resampler.draw(rng, picks);
    for (std::size_t k = 0; k < curves.size(); ++k) {
      drawn[k].clear();
      for (std::size_t i : picks[k]) drawn[k].push_back(curves[k][i]);
    }
    try {
      const DataCollapse d = collapse_distributions(controls, drawn, options);
      if (std::isfinite(d.delta)) delta.push_back(d.delta);
      if (std::isfinite(d.tau)) tau.push_back(d.tau);
    } catch (const Error&) {
    }
  }
  out.replicates = delta.size();
  out.tau_replicates = tau.size();
  out.delta_sd = spread(delta).sd;
  out.tau_sd = spread(tau).sd;
  return out;
}

}  // namespace shellfrag
