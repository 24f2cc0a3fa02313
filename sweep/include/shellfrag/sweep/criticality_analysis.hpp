#pragma once
// The fragmentation transition of a sweep folder (Wittel et al., PRE 71, 016108, 2005), the
// analysis behind `shellfrag criticality`:
//   per control value <Mmax/Mtot>, <M2nd/Mtot>, <M2/M1>, fragment counts with standard errors;
//   the critical point by straightness and alpha, beta, gamma, with bootstrap errors over seeds;
//   the kind of transition and each realization's own drop within the criterion's step;
//   the data collapse (delta, tau) over the curves above the critical point, and tau by
//   maximum likelihood on the first of them in the scaling regime.
// criticality_json.hpp writes it.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shellfrag/compare/bounded_power_law.hpp"
#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/compare/critical_point.hpp"
#include "shellfrag/compare/critical_point_bootstrap.hpp"
#include "shellfrag/compare/data_collapse.hpp"
#include "shellfrag/compare/realization_jumps.hpp"
#include "shellfrag/sweep/sweep_results.hpp"

namespace shellfrag::sweep {

struct CriticalityOptions {
  CriticalOptions critical;      // bracket, window and the abrupt/continuous criterion
  std::string bracket_text;      // the bracket as the user gave it, for the record ("" automatic)
  std::size_t bootstrap = 200;   // replicates over seeds (the collapse's use seed + 1)
  std::uint64_t seed = 1;        // of the bootstrap
  double bins_per_decade = 5.0;  // log bins of F(m) for the collapse
  double min_nodes = 3.0;        // the collapse and the MLE use masses >= this many mean node masses
  double tau_max_u = 3.0;        // tau on the collapsed curve for m/M up to this
};

// tau by maximum likelihood: the bounded power law on [min_mass, M] of the pooled m/Mtot of
// the first collapse curve in the scaling regime.
struct TauMaximumLikelihood {
  std::optional<BoundedPowerLawFit> fit;
  std::string error;  // why there is no fit
  double control = std::numeric_limits<double>::quiet_NaN();
  std::string warning;  // set when it and the collapse's tau differ by more than 3 standard errors
};

struct CriticalityAnalysis {
  std::vector<ControlAverage> averages;
  CriticalPoint fit;
  CriticalBootstrap bootstrap;
  double critical_error = 0.0;  // the bootstrap's and the grid step's, combined (critical_error)
  RealizationJumps jumps;
  CollapseOptions collapse_options;  // min_mass resolved from min_nodes and N
  DataCollapse collapse;
  CollapseBootstrap collapse_bootstrap;
  TauMaximumLikelihood mle;
};

CriticalityAnalysis analyse_criticality(const SweepResults& results, const CriticalityOptions& options);

// The paper's value of "alpha", "beta", "gamma", "delta" or "tau" for the loading (NaN where
// it gives none: beta under pressure), printed and stored beside ours; never used in the analysis.
double paper_exponent(std::string_view name, sim::Loading loading);

}  // namespace shellfrag::sweep
