#include "shellfrag/compare/fragment_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mass_check.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Neumaier sum of m^k over all masses but one occurrence of the largest.
double sum_without_largest(std::span<const double> masses, double k) {
  const auto largest = std::max_element(masses.begin(), masses.end());
  double sum = 0.0;
  double c = 0.0;
  for (auto it = masses.begin(); it != masses.end(); ++it) {
    if (it == largest) continue;
    const double v = k == 0.0 ? 1.0 : (k == 1.0 ? *it : std::pow(*it, k));
    const double t = sum + v;
    c += std::fabs(sum) >= std::fabs(v) ? (sum - t) + v : (v - t) + sum;
    sum = t;
  }
  return sum + c;
}

}  // namespace

double event_moment(std::span<const double> masses, double k) {
  require_masses(masses, "moments");
  return sum_without_largest(masses, k);
}

EventMoments event_moments(std::span<const double> masses, double total_mass) {
  require_masses(masses, "moments");
  if (!(total_mass > 0.0) || !std::isfinite(total_mass)) {
    throw InputError("moments: total mass = " + shortest_decimal(total_mass) + " must be finite and > 0");
  }
  EventMoments e;
  e.fragments = masses.size();
  e.total_mass = total_mass;
  std::vector<double> top(masses.begin(), masses.end());
  std::partial_sort(top.begin(), top.begin() + std::min<std::ptrdiff_t>(2, static_cast<std::ptrdiff_t>(top.size())),
                    top.end(), std::greater<>());
  e.largest = top[0];
  e.second_largest = top.size() > 1 ? top[1] : 0.0;
  e.m0 = static_cast<double>(masses.size() - 1);
  e.m1 = sum_without_largest(masses, 1.0);
  e.m2 = sum_without_largest(masses, 2.0);
  e.average_mass = e.m1 > 0 ? e.m2 / e.m1 : nan;
  if (e.m1 > 0 && !(std::isnormal(e.m2) && std::isfinite(e.m2))) {
    // The sum of squares under- or overflowed (masses near 1e-300 or 1e200): M2/M1 from masses
    // in units of the largest, where the squares are representable.
    std::vector<double> scaled(masses.begin(), masses.end());
    for (double& m : scaled) m /= e.largest;
    e.average_mass = e.largest * (sum_without_largest(scaled, 2.0) / sum_without_largest(scaled, 1.0));
  }
  e.largest_fraction = e.largest / total_mass;
  e.second_fraction = e.second_largest / total_mass;
  return e;
}

MeanWithError mean_with_error(std::span<const double> values) {
  MeanWithError r;
  double sum = 0.0;
  for (const double v : values) {
    if (std::isfinite(v)) sum += v, ++r.count;
  }
  if (r.count == 0) return {nan, nan, 0};
  r.mean = sum / static_cast<double>(r.count);
  if (r.count < 2) {
    r.error = nan;
    return r;
  }
  double ss = 0.0;
  for (const double v : values) {
    if (std::isfinite(v)) ss += (v - r.mean) * (v - r.mean);
  }
  const double c = static_cast<double>(r.count);
  r.error = std::sqrt(ss / (c - 1.0) / c);
  return r;
}

MomentAverages average_moments(std::span<const EventMoments> events) {
  MomentAverages a;
  a.events = events.size();
  std::vector<double> v;
  auto field = [&](auto member) {
    v.clear();
    for (const auto& e : events) v.push_back(e.*member);
    return mean_with_error(v);
  };
  a.average_mass = field(&EventMoments::average_mass);
  a.largest_fraction = field(&EventMoments::largest_fraction);
  a.second_fraction = field(&EventMoments::second_fraction);
  a.m1 = field(&EventMoments::m1);
  a.m2 = field(&EventMoments::m2);
  return a;
}

}  // namespace shellfrag
