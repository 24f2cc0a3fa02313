#pragma once
// The critical point of the fragmentation transition and its exponents, by the method of
// Wittel et al. (PRE 71, 016108, 2005, Sec. IV): vary the critical value c until
// log <Mmax/Mtot> against log |x - c| is straightest, then read the exponents off the lines:
//
//   above c (fragmented):        <Mmax/Mtot> ~ (x - c)^-alpha,  M = <M2/M1> ~ (x - c)^-gamma
//   below c (impact, damaged):   <Mmax/Mtot> ~ (c - x)^beta,    M ~ (c - x)^-gamma_below
//
// Straightness = the residual sum of squares of the least-squares line through the points of
// the branch(es) in log10-log10 (unweighted, as the paper's fits), with a fixed set of points:
// the bracket [lo, hi] is two grid values (or given), c is scanned in (lo, hi), the upper
// branch is every control value >= hi, the lower branch every value <= lo whose <Mmax/Mtot> is
// below 1 (a body that never broke is outside the critical region), both optionally limited to
// |x - m| <= window * m (m the bracket's midpoint, so the set does not move with c). With both
// branches the residuals are summed. With a fixed point set the smallest residual is the
// largest R^2; for a pure power law the residual is 0 at the true c.
//
// Transition kind, from the data: with W the largest drop of <Mmax/Mtot> between two control
// values at most max_step apart (relative to their midpoint; default 0.1) and D the largest drop
// between neighbouring values, the transition is "abrupt" when W >= jump (default 0.5: half of
// the body stops being one piece within 10% of the load, also when finite size or the seed
// average rounds the jump over several fine steps), "unresolved" when only D >= jump (a jump
// over a step wider than max_step: refine the grid there to tell), and "continuous" otherwise.
//
// Automatic bracket and branches, from the kind: abrupt or unresolved, the step of the jump and
// the upper branch only (the paper's explosion: below P_c the shell does not fragment);
// continuous, the neighbours of the peak of <M2nd/Mtot> (the paper's marker of E_c) and both
// branches. The peaks of <M2nd/Mtot> and of <M2/M1> are reported as the paper's other estimates.
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "shellfrag/compare/control_averages.hpp"
#include "shellfrag/core/enum_names.hpp"

namespace shellfrag {

enum class TransitionKind { abrupt, continuous, unresolved };
inline constexpr EnumNames<TransitionKind, 3> transition_names{{{"abrupt", TransitionKind::abrupt},
                                                                {"continuous", TransitionKind::continuous},
                                                                {"unresolved", TransitionKind::unresolved}}};
std::string_view transition_name(TransitionKind kind);  // transition_names' name

struct CriticalOptions {
  enum class Branches { automatic, upper, both };
  Branches branches = Branches::automatic;                        // automatic: from the transition kind (above)
  double bracket_low = std::numeric_limits<double>::quiet_NaN();  // NaN: automatic
  double bracket_high = std::numeric_limits<double>::quiet_NaN();
  double window = std::numeric_limits<double>::infinity();  // max |x - m| / m of fit points, > 0
  std::size_t scan_points = 400;                            // grid over (lo, hi) before refining
  std::size_t min_points = 3;                               // per branch line
  double jump = 0.5;                                        // classification, see above
  double max_step = 0.1;
};

struct LineFit {  // log10 y = intercept + slope log10 |x - c|
  double slope = std::numeric_limits<double>::quiet_NaN();
  double slope_err = std::numeric_limits<double>::quiet_NaN();  // regression standard error
  double intercept = std::numeric_limits<double>::quiet_NaN();
  double r2 = std::numeric_limits<double>::quiet_NaN();
  double ssr = std::numeric_limits<double>::quiet_NaN();  // residual sum of squares
  std::size_t points = 0;
  double x_low = 0.0, x_high = 0.0;  // control values of the points used
};

// The largest drop y_i - y_k of a curve between two of its points x_i < x_k at most max_step
// apart relative to their midpoint, x ascending: the window of the transition criterion (W
// above; also each realization's drop, realization_jumps.hpp). drop = -inf when no two points
// are that close.
struct WindowDrop {
  double drop = -std::numeric_limits<double>::infinity();
  double low = 0.0, high = 0.0;  // x_i, x_k of the largest drop
};
WindowDrop largest_window_drop(std::span<const double> x, std::span<const double> y, double max_step);

// The least-squares line through (log10 |x - c|, log10 y) of the points (x, y) with finite y > 0.
LineFit fit_log_line(std::span<const double> x, std::span<const double> y, double c, bool above);

struct CriticalPoint {
  double critical = 0.0;  // c: P_c [Pa] or E_c [J]
  // Abrupt and unresolved transitions: the jump lies somewhere in the bracket's grid step and
  // the straightness of the upper line alone cannot place it there (its bootstrap spread can be
  // 1e-13 of c), so c carries the step's own uncertainty, (hi - lo) / sqrt(12) (uniform in the
  // step); 0 for a continuous transition. The stated error of c combines it with the bootstrap
  // (critical_error in critical_point_bootstrap.hpp).
  double grid_resolution = 0.0;
  double bracket_low = 0.0, bracket_high = 0.0;
  bool at_bracket_edge = false;          // best c in the first or last scan cell: not bracketed
  bool both_branches = false;            // the lower line took part in the straightness
  std::vector<double> scan_c, scan_ssr;  // the straightness scan
  LineFit largest_above;                 // slope = -alpha
  LineFit largest_below;                 // slope = beta (continuous transitions)
  LineFit mass_above;                    // slope = -gamma
  LineFit mass_below;                    // slope = -gamma_below
  double alpha = 0.0, beta = 0.0, gamma = 0.0, gamma_below = 0.0;  // NaN where not fitted
  double peak_second = 0.0;                                        // control value of the largest <M2nd/Mtot>
  double peak_average_mass = 0.0;                                  // control value of the largest <M2/M1>
  TransitionKind transition = TransitionKind::continuous;
  double largest_drop = 0.0;      // D
  double largest_drop_low = 0.0;  // the step [x_j, x_j+1] where it happens
  double largest_drop_high = 0.0;
  double largest_drop_sigma = 0.0;  // D over its standard error
  double window_drop = 0.0;         // W: the largest drop within max_step (see above)
  double window_drop_low = 0.0, window_drop_high = 0.0;
};

// InputError when fewer than min_points control values lie above the bracket, the peak that
// places an automatic impact bracket is at the end of the grid, or a given bracket is not two
// increasing values.
CriticalPoint find_critical_point(std::span<const ControlAverage> averages, const CriticalOptions& options);

}  // namespace shellfrag
