#pragma once
// How far a model's broken shells are from an experiment's, above their common cut-off, by
// four measures that `shellfrag match` evaluates at every load (the search follows one):
//   ks              two-sample Kolmogorov-Smirnov distance D between the pooled fractions
//                   m / M_shell of the experiment's shells and the model's runs;
//   ad              the Anderson-Darling distance of the same pooled samples, A^2_akN N / (n_a n_b)
//                   (the statistic without its growth with the sample sizes; more weight on
//                   the tails than KS);
//   average_mass    |<M2/M1>_model - <M2/M1>_experiment|, M2/M1 = sum f^2 / sum f per shell
//                   over fractions f >= cut (the paper's average fragment mass, in shell units),
//                   averaged over shells;
//   fragment_count  |<n>_model - <n>_experiment|, n = fragments >= cut per shell.
// Each with its standard error from the shell-to-shell spread: for the moments the two
// standard errors of the mean in quadrature; for the distances the leave-one-shell-out
// jackknife over the model's runs and over the experiment's shells, in quadrature. A side
// with one shell contributes no spread (its error is 0), so a single egg understates it.
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string_view>

#include "shellfrag/match/shell_fractions.hpp"

namespace shellfrag::match {

enum class Objective { ks, ad, average_mass, fragment_count };
inline constexpr std::array<Objective, 4> all_objectives{Objective::ks, Objective::ad, Objective::average_mass,
                                                         Objective::fragment_count};
std::string_view objective_name(Objective objective);  // "ks", "ad", "average_mass", "fragment_count"
std::optional<Objective> objective_named(std::string_view name);
// The objective named `name`; UsageError "<option> <name>: must be one of ks, ad, ..." otherwise
// (`option` as the caller spells it: "--objective" on the command line, "objective" in Python).
Objective parse_objective(std::string_view name, std::string_view option);

struct ObjectiveValue {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double misfit = nan;      // >= 0; smaller is the better match
  double error = nan;       // standard error of misfit
  double model = nan;       // the moment's mean over the runs (moment objectives; NaN for distances)
  double experiment = nan;  // the same over the experiment's shells
};

struct ShellComparison {
  double cut = 0.0;                      // fractions >= cut are compared
  std::size_t model_fragments = 0;       // pooled, >= cut
  std::size_t experiment_fragments = 0;  // pooled, >= cut
  std::array<ObjectiveValue, 4> values;  // in the order of all_objectives
  [[nodiscard]] const ObjectiveValue& operator[](Objective o) const { return values[static_cast<std::size_t>(o)]; }
};

// InputError when either side has fewer than 2 fractions >= cut in all.
ShellComparison compare_shells(std::span<const ShellFractions> experiment, std::span<const ShellFractions> model,
                               double cut);

}  // namespace shellfrag::match
