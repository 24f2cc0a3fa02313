#pragma once
// Where an objective, evaluated at a few loads, says the match is, and how sure it is.
//
//   best      the evaluated load of the smallest misfit;
//   value     the vertex of the parabola in ln(load) through the best load and its two
//             neighbours when it opens upwards (kept between the neighbours), else the best load;
//   interval  the loads whose misfit is consistent with the best's: misfit(L) - misfit(best)
//             <= k sqrt(error(L)^2 + error(best)^2) (k = 2: about 95% for normal errors).
//             From the best load outwards to the first load on each side that is not
//             consistent, the end placed where the excess crosses that bound (linear in
//             ln(load)). A side without such a load reaches the end of the evaluated range and
//             is unbounded there: the data do not identify the load beyond it.
#include <cstddef>
#include <span>

namespace shellfrag::match {

struct LoadPoint {
  double load = 0.0;    // > 0
  double misfit = 0.0;  // >= 0
  double error = 0.0;   // >= 0
};

struct LocatedMatch {
  std::size_t best = 0;  // index into the points
  double value = 0.0;
  double low = 0.0, high = 0.0;
  bool low_bounded = false, high_bounded = false;
};

// points: ascending load, at least one. k > 0.
LocatedMatch locate_match(std::span<const LoadPoint> points, double k = 2.0);

}  // namespace shellfrag::match
