#pragma once
// The data collapse of the fragment-mass distributions above the critical point (Wittel et al.,
// PRE 71, 016108, 2005, Figs. 9 and 14): F(m) M^delta plotted against m / M, with M = <M2/M1>
// the average mass at each control value, falls on one curve for the right delta; the curve
// goes as (m/M)^-tau below its cut-off.
//
// F(m) at one control value: the masses m / Mtot of all its events pooled, log-binned
// (log_binning.hpp, `bins_per_decade`), as fragments per event per unit mass:
// F = count / (events * width). Masses below `min_mass` (over Mtot; e.g. a few node masses, where
// the discrete node masses dominate) are not binned. Note that delta depends on this
// normalisation: F per fragment instead of per event shifts delta by the exponent of the
// fragment count.
//
// Only curves in the scaling regime take part: M >= 10^min_decades * min_mass, so that the curve
// has at least min_decades decades of m/M below 1 above the resolution (default 1; with
// min_mass = 0 every curve with M > 0). Curves left out stay in `curves` with used = false.
//
// delta: every pair of used curves (j, k) is compared where their log10(m/M) ranges overlap:
// curve k is interpolated linearly (log-log) at curve j's points, only between two ADJACENT
// bins of k (never across a bin that was empty), and
//   sum over pairs and points of w [log F_j - log F_k + delta (log M_j - log M_k)]^2,
//   w = 1 / (s_j^2 + s_k^2), s = log10(e) / sqrt(count) (the Poisson error of log10 F; s_k
//   interpolated like F_k),
// is minimised; it is quadratic in delta, so delta has a closed form (the pairwise-residual
// collapse of Bhattacharjee and Seno, J. Phys. A 34, 6375, 2001, with one parameter). `quality`
// is the weighted root-mean-square residual at the optimum (decades).
//
// tau: the collapsed points (u = m/M, G = F M^delta) of the used curves with u <= tau_max_u,
// fitted by weighted least squares (w = 1/s^2) to the paper's scaling form
// log10 G = a - tau log10 u - b u (power law times exp(-u / u0)). tau is NaN with `tau_reason`
// when the fit points span fewer than min_tau_decades decades of u below 1 (the fit would
// measure the cut-off, where tau and b are degenerate).
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace shellfrag {

struct CollapseEvent {
  std::vector<double> masses;  // m / Mtot, every fragment of the event
  double average_mass = 0.0;   // (M2/M1) / Mtot of the event (NaN if unbroken: not counted)
  std::uint64_t seed = 0;      // realization: the bootstrap draws whole seeds across curves
};

struct CollapseOptions {
  double bins_per_decade = 5.0;
  double min_mass = 0.0;         // over Mtot; masses below are not binned (0: none)
  double tau_max_u = 3.0;        // fit range of tau on the collapsed curve: u <= tau_max_u
  double min_decades = 1.0;      // a curve is used when M >= 10^min_decades * min_mass
  double min_tau_decades = 1.0;  // tau only from fit points spanning this many decades below u = 1
};

struct CollapseCurve {
  double control = 0.0;
  double average_mass = 0.0;  // M = mean (M2/M1)/Mtot over the curve's events
  std::size_t events = 0;
  std::vector<double> u, density;   // bin centres over M, and F (per event per unit m/Mtot)
  std::vector<std::size_t> counts;  // masses in each bin
  bool used = false;                // in the scaling regime (see above)
};

struct DataCollapse {
  double delta = std::numeric_limits<double>::quiet_NaN();
  double tau = std::numeric_limits<double>::quiet_NaN();
  double cutoff_b = std::numeric_limits<double>::quiet_NaN();  // b of the scaling form
  double quality = std::numeric_limits<double>::quiet_NaN();   // rms residual [decades]
  std::size_t overlaps = 0;                                    // interpolated point pairs used
  std::size_t tau_points = 0;
  double tau_decades = 0.0;  // log10(min(1, largest u) / lower edge of the smallest u's bin), fit points
  std::size_t curves_used = 0;
  std::string delta_reason, tau_reason;  // why delta or tau is NaN (empty when finite)
  std::vector<CollapseCurve> curves;
};

// One curve per control value: `curves[k]` holds the events of control value `controls[k]`.
// InputError for fewer than two curves or a curve without events.
DataCollapse collapse_distributions(std::span<const double> controls,
                                    std::span<const std::vector<CollapseEvent>> curves, const CollapseOptions& options);

struct CollapseBootstrap {
  double delta_sd = std::numeric_limits<double>::quiet_NaN();
  double tau_sd = std::numeric_limits<double>::quiet_NaN();
  std::size_t replicates = 0;      // with finite delta
  std::size_t tau_replicates = 0;  // with finite tau
  std::string no_error_reason;
};

CollapseBootstrap bootstrap_collapse(std::span<const double> controls,
                                     std::span<const std::vector<CollapseEvent>> curves, const CollapseOptions& options,
                                     std::size_t replicates, std::uint64_t seed);

}  // namespace shellfrag
