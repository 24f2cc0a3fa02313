#include "shellfrag/match/match_objective.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "shellfrag/compare/fragment_moments.hpp"
#include "shellfrag/compare/two_sample_test.hpp"
#include "shellfrag/core/enum_names.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag::match {
namespace {

// The fractions >= cut of every shell but `left_out` (none when it is past the end).
std::vector<double> pooled(std::span<const ShellFractions> shells, double cut, std::size_t left_out = SIZE_MAX) {
  std::vector<double> out;
  for (std::size_t i = 0; i < shells.size(); ++i) {
    if (i == left_out) continue;
    for (const double f : shells[i].fractions) {
      if (f >= cut) out.push_back(f);
    }
  }
  return out;
}

// Jackknife variance of a statistic of the pooled shells, leaving out one shell at a time:
// (n - 1) / n * sum (theta_i - mean theta)^2; 0 for a single shell.
template <class Statistic>
double jackknife_variance(std::span<const ShellFractions> shells, double cut, Statistic&& statistic) {
  const std::size_t n = shells.size();
  if (n < 2) return 0.0;
  std::vector<double> theta;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double> rest = pooled(shells, cut, i);
    if (rest.size() < 2) return 0.0;  // one shell holds nearly everything: no honest spread from the others
    theta.push_back(statistic(rest));
  }
  double mean = 0.0;
  for (const double t : theta) mean += t / static_cast<double>(n);
  double ss = 0.0;
  for (const double t : theta) ss += (t - mean) * (t - mean);
  return static_cast<double>(n - 1) / static_cast<double>(n) * ss;
}

template <class Distance>
ObjectiveValue distance(std::span<const ShellFractions> experiment, std::span<const ShellFractions> model,
                        const std::vector<double>& e, const std::vector<double>& m, double cut, Distance&& d) {
  ObjectiveValue v;
  v.misfit = d(e, m);
  const double var_model = jackknife_variance(model, cut, [&](const std::vector<double>& rest) { return d(e, rest); });
  const double var_experiment =
      jackknife_variance(experiment, cut, [&](const std::vector<double>& rest) { return d(rest, m); });
  v.error = std::sqrt(var_model + var_experiment);
  return v;
}

// Per-shell value of a moment, mean and standard error over the shells of one side.
template <class Moment>
MeanWithError per_shell(std::span<const ShellFractions> shells, double cut, Moment&& moment) {
  std::vector<double> values;
  for (const auto& s : shells) {
    std::vector<double> above;
    for (const double f : s.fractions) {
      if (f >= cut) above.push_back(f);
    }
    values.push_back(moment(above));
  }
  return mean_with_error(values);
}

template <class Moment>
ObjectiveValue moment_difference(std::span<const ShellFractions> experiment, std::span<const ShellFractions> model,
                                 double cut, Moment&& moment) {
  const MeanWithError e = per_shell(experiment, cut, moment), m = per_shell(model, cut, moment);
  const auto error_or_zero = [](double x) { return std::isfinite(x) ? x : 0.0; };
  ObjectiveValue v;
  v.model = m.mean;
  v.experiment = e.mean;
  v.misfit = std::fabs(m.mean - e.mean);
  v.error = std::hypot(error_or_zero(m.error), error_or_zero(e.error));
  return v;
}

// In the order of all_objectives.
constexpr EnumNames<Objective, 4> objective_names{{{"ks", Objective::ks},
                                                   {"ad", Objective::ad},
                                                   {"average_mass", Objective::average_mass},
                                                   {"fragment_count", Objective::fragment_count}}};

}  // namespace

std::string_view objective_name(Objective objective) { return name_in(objective_names, objective); }

std::optional<Objective> objective_named(std::string_view name) { return value_in(objective_names, name); }

Objective parse_objective(std::string_view name, std::string_view option) {
  if (const auto o = objective_named(name)) return *o;
  throw UsageError(std::string(option) + " " + std::string(name) + ": must be one of " + joined_names(objective_names));
}

ShellComparison compare_shells(std::span<const ShellFractions> experiment, std::span<const ShellFractions> model,
                               double cut) {
  ShellComparison c;
  c.cut = cut;
  const std::vector<double> e = pooled(experiment, cut), m = pooled(model, cut);
  c.experiment_fragments = e.size();
  c.model_fragments = m.size();
  if (e.size() < 2 || m.size() < 2) {
    throw InputError("fewer than 2 fragments above the common cut-off " + significant(cut, 4) + " of the shell (" +
                     std::to_string(e.size()) + " of the experiment, " + std::to_string(m.size()) + " of the model)");
  }
  const auto ks = [](const std::vector<double>& a, const std::vector<double>& b) { return ks_two_sample(a, b); };
  // A^2_akN grows with the samples (about n_a n_b / N times the weighted squared distance of the
  // two distributions), so at a load with few fragments it is small whatever their shape:
  // divided by n_a n_b / N it is the Anderson-Darling distance, comparable from load to load.
  const auto ad = [](const std::vector<double>& a, const std::vector<double>& b) {
    const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
    return ad_two_sample(a, b) * (na + nb) / (na * nb);
  };
  // M2/M1 of a shell's resolved fractions; a shell with none above the cut has no average (NaN,
  // left out of the mean).
  const auto average_mass = [](const std::vector<double>& f) {
    double m1 = 0.0, m2 = 0.0;
    for (const double x : f) m1 += x, m2 += x * x;
    return m1 > 0 ? m2 / m1 : std::numeric_limits<double>::quiet_NaN();
  };
  const auto count = [](const std::vector<double>& f) { return static_cast<double>(f.size()); };
  c.values[0] = distance(experiment, model, e, m, cut, ks);
  c.values[1] = distance(experiment, model, e, m, cut, ad);
  c.values[2] = moment_difference(experiment, model, cut, average_mass);
  c.values[3] = moment_difference(experiment, model, cut, count);
  return c;
}

}  // namespace shellfrag::match
