#pragma once
// Private helpers around GSL for compare/src: GSL's default error handler aborts the process,
// so every call goes through the *_e variants after switching it off once.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_zeta.h>

#include <cmath>
#include <functional>
#include <limits>
#include <mutex>

namespace shellfrag::detail {

inline void gsl_quiet() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

// Hurwitz zeta sum_{k>=0} (k+q)^-s for s > 1, q > 0; NaN when GSL fails (overflow, domain).
// For q >= 50 the Euler-Maclaurin expansion
//   zeta(s, q) = q^(1-s)/(s-1) + q^-s/2 + sum_{j=1..4} B_2j/(2j)! s(s+1)...(s+2j-2) q^(-s-2j+1)
// (next term below 1e-16 of the sum for s <= 10; checked against GSL in the tests) replaces
// the library call: the discrete KS distance needs one zeta per distinct large mass.
inline double hurwitz_zeta(double s, double q) {
  if (q >= 50.0 && s > 1.0 && s <= 10.0) {
    const double lq = std::log(q);
    const double base = std::exp((1.0 - s) * lq);  // q^(1-s)
    const double inv = 1.0 / q;
    const double inv2 = inv * inv;
    // Rising products s(s+1)...(s+2j-2) times B_2j/(2j)!: 1/12, -1/720, 1/30240, -1/1209600.
    double rising = s;
    double power = inv;  // q^(1-2j)
    double corr = 0.0;
    const double coeff[4] = {1.0 / 12.0, -1.0 / 720.0, 1.0 / 30240.0, -1.0 / 1209600.0};
    for (int j = 0; j < 4; ++j) {
      corr += coeff[j] * rising * power;
      rising *= (s + 2.0 * j + 1.0) * (s + 2.0 * j + 2.0);
      power *= inv2;
    }
    // base * inv = q^-s multiplies the terms after the first.
    return base * (1.0 / (s - 1.0) + 0.5 * inv + corr * inv);
  }
  gsl_quiet();
  gsl_sf_result r;
  if (gsl_sf_hzeta_e(s, q, &r) != GSL_SUCCESS) return std::numeric_limits<double>::quiet_NaN();
  return r.val;
}

// GSL's Hurwitz zeta, always (for tests of the expansion above).
inline double hurwitz_zeta_gsl(double s, double q) {
  gsl_quiet();
  gsl_sf_result r;
  if (gsl_sf_hzeta_e(s, q, &r) != GSL_SUCCESS) return std::numeric_limits<double>::quiet_NaN();
  return r.val;
}

// Upper incomplete gamma Gamma(s, x) = int_x^inf t^(s-1) e^-t dt for any real s, x > 0.
// GSL's gsl_sf_gamma_inc is used only for s > 0: for s < 0 away from half-integers and small
// x it is wrong (GSL 2.7: Gamma(-0.45, 2e-9) = 14589 instead of 18249), exactly the range of
// fragment exponents 1 < tau < 2 with a far cut-off. For s <= 0 we recur downwards,
// Gamma(a, x) = (Gamma(a + 1, x) - x^a e^-x) / a, from Gamma(s + n, x) with s + n in (0, 1]
// (or E1(x) = Gamma(0, x) when s is an integer); the subtraction loses about log10(x) digits,
// harmless for the x <= 50 the fits use. NaN on failure.
double upper_gamma(double s, double x);

// Minimum of a function that is convex (or at least unimodal) on (lo_limit, hi_limit), from a
// starting guess: expands a bracket from `guess` by `step`, then Brent's method (GSL) to an
// absolute tolerance `tol` in x. A smooth minimum is flat below about sqrt(machine epsilon)
// |x| ~ 1.5e-8 |x| and GSL's Brent steps no finer, so `tol` must stay above that (1e-7 for
// exponents ~ 1-10: far below any standard error). Returns NaN if no interior minimum was bracketed (the
// minimum lies on a limit).
double minimize_unimodal(const std::function<double(double)>& f, double guess, double step, double lo_limit,
                         double hi_limit, double tol = 1e-7);

// Nelder-Mead (GSL nmsimplex2) minimum of f over R^2 from `start` with initial steps `step`;
// returns the arg-min and writes the minimum to *fmin. Converges to a simplex size `tol`.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};
Point2 minimize_2d(const std::function<double(double, double)>& f, Point2 start, Point2 step, double* fmin,
                   double tol = 1e-9);

}  // namespace shellfrag::detail
