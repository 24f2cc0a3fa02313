#include "shellfrag/compare/control_averages.hpp"

#include <algorithm>
#include <map>

namespace shellfrag {

EventObservables event_observables(double control, std::uint64_t seed, std::span<const double> masses,
                                   double total_mass) {
  const EventMoments m = event_moments(masses, total_mass);
  EventObservables e;
  e.control = control;
  e.seed = seed;
  e.largest_fraction = m.largest_fraction;
  e.second_fraction = m.second_fraction;
  e.average_mass = m.average_mass / total_mass;
  e.fragments = static_cast<double>(m.fragments);
  return e;
}

std::vector<ControlAverage> control_averages(std::span<const EventObservables> events) {
  std::map<double, std::vector<const EventObservables*>> groups;
  for (const auto& e : events) groups[e.control].push_back(&e);
  std::vector<ControlAverage> out;
  std::vector<double> v;
  for (const auto& entry : groups) {
    // Not a structured binding: Clang 14 (the fuzzing build) cannot capture one in a lambda.
    const auto& group = entry.second;
    ControlAverage a;
    a.control = entry.first;
    a.events = group.size();
    const auto field = [&](double EventObservables::*member) {
      v.clear();
      for (const auto* e : group) v.push_back(e->*member);
      return mean_with_error(v);
    };
    a.largest_fraction = field(&EventObservables::largest_fraction);
    a.second_fraction = field(&EventObservables::second_fraction);
    a.average_mass = field(&EventObservables::average_mass);
    a.fragments = field(&EventObservables::fragments);
    out.push_back(a);
  }
  return out;
}

}  // namespace shellfrag
