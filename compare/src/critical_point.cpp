#include "shellfrag/compare/critical_point.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct Branch {
  std::vector<double> x, largest, mass;
};

Branch branch(std::span<const ControlAverage> a, bool upper, double lo, double hi, double window) {
  const double mid = 0.5 * (lo + hi);
  Branch b;
  for (const auto& p : a) {
    const bool side = upper ? p.control >= hi : p.control <= lo && p.largest_fraction.mean < 1.0;
    if (!side || std::abs(p.control - mid) > window * std::abs(mid)) continue;
    b.x.push_back(p.control);
    b.largest.push_back(p.largest_fraction.mean);
    b.mass.push_back(p.average_mass.mean);
  }
  return b;
}

// Straightness objective: residual sum of squares of the Mmax/Mtot line(s) at c.
double objective(const Branch& upper, const Branch& lower, bool use_lower, double c) {
  double s = fit_log_line(upper.x, upper.largest, c, true).ssr;
  if (use_lower) s += fit_log_line(lower.x, lower.largest, c, false).ssr;
  return s;
}

std::size_t finite_positive(std::span<const double> y) {
  return static_cast<std::size_t>(
      std::count_if(y.begin(), y.end(), [](double v) { return std::isfinite(v) && v > 0; }));
}

}  // namespace

WindowDrop largest_window_drop(std::span<const double> x, std::span<const double> y, double max_step) {
  WindowDrop w;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t k = i + 1; k < x.size(); ++k) {
      if (x[k] - x[i] > max_step * std::abs(0.5 * (x[i] + x[k]))) break;
      const double d = y[i] - y[k];
      if (d > w.drop) w.drop = d, w.low = x[i], w.high = x[k];
    }
  }
  return w;
}

std::string_view transition_name(TransitionKind kind) { return name_in(transition_names, kind); }

LineFit fit_log_line(std::span<const double> x, std::span<const double> y, double c, bool above) {
  std::vector<double> lx, ly;
  LineFit f;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = above ? x[i] - c : c - x[i];
    if (!(d > 0) || !(y[i] > 0) || !std::isfinite(y[i])) continue;
    lx.push_back(std::log10(d));
    ly.push_back(std::log10(y[i]));
    f.x_low = f.points == 0 ? x[i] : std::min(f.x_low, x[i]);
    f.x_high = f.points == 0 ? x[i] : std::max(f.x_high, x[i]);
    ++f.points;
  }
  if (f.points < 2) return f;
  const double n = static_cast<double>(f.points);
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i], my += ly[i];
  mx /= n, my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) {
    sxx += (lx[i] - mx) * (lx[i] - mx);
    sxy += (lx[i] - mx) * (ly[i] - my);
    syy += (ly[i] - my) * (ly[i] - my);
  }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.ssr = std::max(0.0, syy - f.slope * sxy);
  f.r2 = syy > 0 ? 1.0 - f.ssr / syy : 1.0;
  f.slope_err = f.points > 2 ? std::sqrt(f.ssr / (n - 2.0) / sxx) : nan;
  return f;
}

namespace {

// The drops of <Mmax/Mtot> (between neighbours and within max_step), the peaks of
// <M2nd/Mtot> and <M2/M1>, and from them the kind of transition. Returns the index of the
// neighbours' largest drop and of the M2nd peak (the automatic brackets).
std::pair<std::size_t, std::size_t> classify(const std::vector<ControlAverage>& a, const CriticalOptions& options,
                                             CriticalPoint& r) {
  // The largest drop of <Mmax/Mtot> between neighbours (classification, pressure bracket).
  std::size_t jump = 0;
  r.largest_drop = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j + 1 < a.size(); ++j) {
    const double d = a[j].largest_fraction.mean - a[j + 1].largest_fraction.mean;
    if (d > r.largest_drop) r.largest_drop = d, jump = j;
  }
  r.largest_drop_low = a[jump].control;
  r.largest_drop_high = a[jump + 1].control;
  r.largest_drop_sigma =
      r.largest_drop / std::hypot(a[jump].largest_fraction.error, a[jump + 1].largest_fraction.error);

  std::size_t peak2 = 0, peak_m = 0;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (a[j].second_fraction.mean > a[peak2].second_fraction.mean) peak2 = j;
    const double m = a[j].average_mass.mean;
    if (std::isfinite(m) && (!std::isfinite(a[peak_m].average_mass.mean) || m > a[peak_m].average_mass.mean)) {
      peak_m = j;
    }
  }
  r.peak_second = a[peak2].control;
  r.peak_average_mass = a[peak_m].control;

  // The largest drop between any two control values at most max_step apart (relative to their
  // midpoint): a jump that finite size or the seed average rounds over several fine steps.
  std::vector<double> xs, ys;
  for (const auto& average : a) {
    xs.push_back(average.control);
    ys.push_back(average.largest_fraction.mean);
  }
  const WindowDrop window = largest_window_drop(xs, ys, options.max_step);
  r.window_drop = window.drop;
  r.window_drop_low = window.low;
  r.window_drop_high = window.high;
  if (r.window_drop >= options.jump) {
    r.transition = TransitionKind::abrupt;
  } else {
    r.transition = r.largest_drop >= options.jump ? TransitionKind::unresolved : TransitionKind::continuous;
  }
  return {jump, peak2};
}

// The interval scanned for c: the given bracket, else the step of the largest drop (abrupt or
// unresolved), else the neighbours of the M2nd peak (continuous).
void choose_bracket(const std::vector<ControlAverage>& a, const CriticalOptions& options, std::size_t jump,
                    std::size_t peak2, bool continuous, CriticalPoint& r) {
  const bool given = std::isfinite(options.bracket_low) || std::isfinite(options.bracket_high);
  if (given) {
    if (!(options.bracket_low < options.bracket_high)) {
      throw InputError("criticality: bracket " + shortest_decimal(options.bracket_low) + ":" +
                       shortest_decimal(options.bracket_high) + " must be two increasing values");
    }
    r.bracket_low = options.bracket_low;
    r.bracket_high = options.bracket_high;
  } else if (!continuous) {
    r.bracket_low = a[jump].control;
    r.bracket_high = a[jump + 1].control;
  } else {
    if (peak2 == 0 || peak2 + 1 == a.size()) {
      throw InputError("criticality: the peak of <M2nd/Mtot> is at the end of the grid (" +
                       shortest_decimal(a[peak2].control) + "): extend the sweep past it, or give the bracket");
    }
    r.bracket_low = a[peak2 - 1].control;
    r.bracket_high = a[peak2 + 1].control;
  }
}

// c by the straightness objective: a scan of the bracket, then golden-section refinement
// inside the best cell's neighbours (the scan's best when the refinement is no better).
void locate_critical(const Branch& upper, const Branch& lower, bool use_lower, const CriticalOptions& options,
                     bool continuous, CriticalPoint& r) {
  const double lo = r.bracket_low, hi = r.bracket_high;
  const std::size_t n = std::max<std::size_t>(options.scan_points, 3);
  std::size_t best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = lo + (hi - lo) * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    r.scan_c.push_back(c);
    r.scan_ssr.push_back(objective(upper, lower, use_lower, c));
    if (r.scan_ssr[i] < r.scan_ssr[best]) best = i;
  }
  r.at_bracket_edge = best == 0 || best + 1 == n;
  double left = r.scan_c[best == 0 ? 0 : best - 1], right = r.scan_c[best + 1 == n ? best : best + 1];
  if (best == 0) left = lo + 1e-9 * (hi - lo);
  if (best + 1 == n) right = hi - 1e-9 * (hi - lo);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c1 = right - g * (right - left), c2 = left + g * (right - left);
  double f1 = objective(upper, lower, use_lower, c1), f2 = objective(upper, lower, use_lower, c2);
  for (int it = 0; it < 60; ++it) {
    if (f1 < f2) {
      right = c2, c2 = c1, f2 = f1;
      c1 = right - g * (right - left);
      f1 = objective(upper, lower, use_lower, c1);
    } else {
      left = c1, c1 = c2, f1 = f2;
      c2 = left + g * (right - left);
      f2 = objective(upper, lower, use_lower, c2);
    }
  }
  r.critical = f1 < f2 ? c1 : c2;
  // A jump is located only to the grid step that holds it: c anywhere in it, uniformly.
  if (!continuous) r.grid_resolution = (hi - lo) / std::sqrt(12.0);
  if (objective(upper, lower, use_lower, r.critical) > r.scan_ssr[best]) r.critical = r.scan_c[best];
}

}  // namespace

CriticalPoint find_critical_point(std::span<const ControlAverage> averages, const CriticalOptions& options) {
  std::vector<ControlAverage> a(averages.begin(), averages.end());
  std::sort(a.begin(), a.end(), [](const auto& p, const auto& q) { return p.control < q.control; });
  if (a.size() < options.min_points + 1) {
    throw InputError("criticality: " + std::to_string(a.size()) + " control values; at least " +
                     std::to_string(options.min_points + 1) + " needed");
  }
  if (!(options.window > 0)) throw InputError("criticality: window must be > 0");
  CriticalPoint r;

  const auto [jump, peak2] = classify(a, options, r);
  const bool continuous = r.transition == TransitionKind::continuous;

  choose_bracket(a, options, jump, peak2, continuous, r);
  const Branch upper = branch(a, true, r.bracket_low, r.bracket_high, options.window);
  const Branch lower = branch(a, false, r.bracket_low, r.bracket_high, options.window);
  if (finite_positive(upper.largest) < options.min_points) {
    throw InputError("criticality: " + std::to_string(upper.x.size()) + " control values at or above " +
                     shortest_decimal(r.bracket_high) + " (the bracket's upper end); at least " +
                     std::to_string(options.min_points) + " needed for the line above the critical point");
  }
  const bool want_lower = options.branches == CriticalOptions::Branches::both ||
                          (options.branches == CriticalOptions::Branches::automatic && continuous);
  const bool use_lower = want_lower && finite_positive(lower.largest) >= options.min_points;
  r.both_branches = use_lower;

  locate_critical(upper, lower, use_lower, options, continuous, r);

  const double c = r.critical;
  r.largest_above = fit_log_line(upper.x, upper.largest, c, true);
  r.mass_above = fit_log_line(upper.x, upper.mass, c, true);
  r.alpha = -r.largest_above.slope;
  r.gamma = r.mass_above.points >= options.min_points ? -r.mass_above.slope : nan;
  r.beta = r.gamma_below = nan;
  if (want_lower) {
    r.largest_below = fit_log_line(lower.x, lower.largest, c, false);
    r.mass_below = fit_log_line(lower.x, lower.mass, c, false);
    if (r.largest_below.points >= options.min_points) r.beta = r.largest_below.slope;
    if (r.mass_below.points >= options.min_points) r.gamma_below = -r.mass_below.slope;
  }

  return r;
}

}  // namespace shellfrag
