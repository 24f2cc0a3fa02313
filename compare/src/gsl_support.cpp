#include "gsl_support.hpp"

#include <gsl/gsl_min.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_sf_expint.h>
#include <gsl/gsl_sf_gamma.h>

#include <memory>

namespace shellfrag::detail {
namespace {

double call_1d(double x, void* params) { return (*static_cast<const std::function<double(double)>*>(params))(x); }

double call_2d(const gsl_vector* v, void* params) {
  const auto& f = *static_cast<const std::function<double(double, double)>*>(params);
  const double r = f(gsl_vector_get(v, 0), gsl_vector_get(v, 1));
  return std::isfinite(r) ? r : std::numeric_limits<double>::max();
}

}  // namespace

double upper_gamma(double s, double x) {
  gsl_quiet();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  gsl_sf_result r;
  if (s > 0.0) return gsl_sf_gamma_inc_e(s, x, &r) == GSL_SUCCESS ? r.val : nan;
  const double n = std::ceil(-s);
  double t = s + n;  // in [0, 1)
  double g = 0.0;
  if (t == 0.0) {
    if (gsl_sf_expint_E1_e(x, &r) != GSL_SUCCESS) return nan;
    g = r.val;
  } else {
    if (gsl_sf_gamma_inc_e(t, x, &r) != GSL_SUCCESS) return nan;
    g = r.val;
  }
  const double e = std::exp(-x);
  for (double a = t - 1.0; a >= s - 0.5; a -= 1.0) g = (g - std::pow(x, a) * e) / a;
  return g;
}

double minimize_unimodal(const std::function<double(double)>& f, double guess, double step, double lo_limit,
                         double hi_limit, double tol) {
  gsl_quiet();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto clamp = [&](double x) { return std::fmin(std::fmax(x, lo_limit), hi_limit); };
  double m = clamp(guess);
  double fm = f(m);
  double lo = clamp(m - step);
  double hi = clamp(m + step);
  double flo = f(lo);
  double fhi = f(hi);
  // Walk downhill, doubling the step, until the middle point is below both ends.
  for (int i = 0; i < 200 && !(fm < flo && fm < fhi); ++i) {
    if (!std::isfinite(fm)) return nan;
    if (flo <= fhi) {
      if (lo == lo_limit) return nan;
      hi = m, fhi = fm;
      m = lo, fm = flo;
      step *= 2;
      lo = clamp(m - step);
      flo = f(lo);
    } else {
      if (hi == hi_limit) return nan;
      lo = m, flo = fm;
      m = hi, fm = fhi;
      step *= 2;
      hi = clamp(m + step);
      fhi = f(hi);
    }
    if (!std::isfinite(flo)) flo = std::numeric_limits<double>::infinity();
    if (!std::isfinite(fhi)) fhi = std::numeric_limits<double>::infinity();
  }
  if (!(fm < flo && fm < fhi)) return nan;
  // GSL's Brent needs finite end values.
  std::function<double(double)> g = [&](double x) {
    const double r = f(x);
    return std::isfinite(r) ? r : std::numeric_limits<double>::max();
  };
  gsl_function F{&call_1d, &g};
  std::unique_ptr<gsl_min_fminimizer, decltype(&gsl_min_fminimizer_free)> s(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent), &gsl_min_fminimizer_free);
  if (gsl_min_fminimizer_set_with_values(s.get(), &F, m, fm, lo, g(lo), hi, g(hi)) != GSL_SUCCESS) return nan;
  for (int i = 0; i < 100; ++i) {
    if (gsl_min_fminimizer_iterate(s.get()) != GSL_SUCCESS) break;
    const double a = gsl_min_fminimizer_x_lower(s.get());
    const double b = gsl_min_fminimizer_x_upper(s.get());
    if (gsl_min_test_interval(a, b, tol, 0.0) == GSL_SUCCESS) break;
  }
  return gsl_min_fminimizer_x_minimum(s.get());
}

Point2 minimize_2d(const std::function<double(double, double)>& f, Point2 start, Point2 step, double* fmin,
                   double tol) {
  gsl_quiet();
  std::function<double(double, double)> g = f;
  gsl_multimin_function F{&call_2d, 2, &g};
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> x(gsl_vector_alloc(2), &gsl_vector_free);
  std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)> ss(gsl_vector_alloc(2), &gsl_vector_free);
  Point2 best = start;
  double fbest = std::numeric_limits<double>::infinity();
  // Restart from the best point: Nelder-Mead can stall on a collapsed simplex.
  for (int restart = 0; restart < 4; ++restart) {
    gsl_vector_set(x.get(), 0, best.x);
    gsl_vector_set(x.get(), 1, best.y);
    gsl_vector_set(ss.get(), 0, step.x);
    gsl_vector_set(ss.get(), 1, step.y);
    std::unique_ptr<gsl_multimin_fminimizer, decltype(&gsl_multimin_fminimizer_free)> s(
        gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 2), &gsl_multimin_fminimizer_free);
    gsl_multimin_fminimizer_set(s.get(), &F, x.get(), ss.get());
    for (int i = 0; i < 2000; ++i) {
      if (gsl_multimin_fminimizer_iterate(s.get()) != GSL_SUCCESS) break;
      if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(s.get()), tol) == GSL_SUCCESS) break;
    }
    const double fv = gsl_multimin_fminimizer_minimum(s.get());
    const Point2 p{gsl_vector_get(s.get()->x, 0), gsl_vector_get(s.get()->x, 1)};
    const bool improved = fv < fbest - 1e-12 * (1.0 + std::fabs(fbest));
    if (fv < fbest) fbest = fv, best = p;
    if (!improved && restart > 0) break;
    step = {step.x * 0.1, step.y * 0.1};
  }
  *fmin = fbest;
  return best;
}

}  // namespace shellfrag::detail
