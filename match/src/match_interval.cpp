#include "shellfrag/match/match_interval.hpp"

#include <algorithm>
#include <cmath>

namespace shellfrag::match {

LocatedMatch locate_match(std::span<const LoadPoint> p, double k) {
  LocatedMatch r;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (p[i].misfit < p[r.best].misfit) r.best = i;
  }
  const std::size_t b = r.best;
  r.value = p[b].load;
  if (b > 0 && b + 1 < p.size()) {
    // Parabola through (x, y) of the three points, x = ln(load); its vertex when it opens upwards.
    const double x0 = std::log(p[b - 1].load), x1 = std::log(p[b].load), x2 = std::log(p[b + 1].load);
    const double y0 = p[b - 1].misfit, y1 = p[b].misfit, y2 = p[b + 1].misfit;
    const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
    const double curvature = (d12 - d01) / (x2 - x0);  // half the second derivative
    if (curvature > 0) {
      const double vertex = 0.5 * (x0 + x1) - d01 / (2.0 * curvature);
      r.value = std::exp(std::clamp(vertex, x0, x2));
    }
  }
  // excess(i) <= 0: consistent with the best.
  const auto excess = [&](std::size_t i) { return p[i].misfit - p[b].misfit - k * std::hypot(p[i].error, p[b].error); };
  // The end between the last consistent point `in` and the first inconsistent `out`.
  const auto crossing = [&](std::size_t in, std::size_t out) {
    const double ei = excess(in), eo = excess(out);
    const double t = ei < 0 ? ei / (ei - eo) : 0.0;  // the best itself has excess <= 0
    const double xi = std::log(p[in].load), xo = std::log(p[out].load);
    return std::exp(xi + t * (xo - xi));
  };
  std::size_t lo = b;
  while (lo > 0 && excess(lo - 1) <= 0) --lo;
  r.low_bounded = lo > 0;
  r.low = r.low_bounded ? crossing(lo, lo - 1) : p[0].load;
  std::size_t hi = b;
  while (hi + 1 < p.size() && excess(hi + 1) <= 0) ++hi;
  r.high_bounded = hi + 1 < p.size();
  r.high = r.high_bounded ? crossing(hi, hi + 1) : p.back().load;
  r.low = std::min(r.low, r.value);
  r.high = std::max(r.high, r.value);
  return r;
}

}  // namespace shellfrag::match
