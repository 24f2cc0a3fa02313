#include "shellfrag/compare/random_masses.hpp"

#include <cmath>

#include "gsl_support.hpp"

namespace shellfrag {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

Rng Rng::stream(std::uint64_t seed, std::uint64_t index) {
  return Rng(splitmix64(splitmix64(seed) ^ splitmix64(~index)));
}

double Rng::uniform() {
  // (k + 0.5) / 2^53: never 0, never 1.
  return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
}

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_normal_ = v * f;
  has_spare_ = true;
  return u * f;
}

double Rng::gamma(double shape) {
  if (shape < 1.0) return gamma(shape + 1.0) * std::pow(uniform(), 1.0 / shape);
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x = 0.0;
    double v = 0.0;
    do {
      x = normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = uniform();
    if (std::log(u) < 0.5 * x * x + d - d * v + d * std::log(v)) return d * v;
  }
}

std::size_t Rng::below(std::size_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t r = 0;
  do r = engine_();
  while (r >= limit);
  return static_cast<std::size_t>(r % n);
}

double draw_power_law(Rng& rng, double tau, double xmin) { return xmin * std::pow(rng.uniform(), -1.0 / (tau - 1.0)); }

double draw_discrete_power_law(Rng& rng, double tau, double xmin) {
  const double u = rng.uniform();                     // the answer is the largest x with S(x) >= u,
  const double z0 = detail::hurwitz_zeta(tau, xmin);  // S(x) = zeta(tau, x) / zeta(tau, xmin)
  // Start from zeta(tau, x) ~ (x - 1/2)^(1-tau) / (tau - 1), relative error O(x^-2).
  double x = std::floor(0.5 + std::pow((tau - 1.0) * z0 * u, -1.0 / (tau - 1.0)));
  if (!(x >= xmin)) x = xmin;
  if (x > 1e7) return x;
  auto survival = [&](double k) { return k <= xmin ? 1.0 : detail::hurwitz_zeta(tau, k) / z0; };
  // Bracket lo (S(lo) >= u) and hi (S(hi) < u) by doubling steps, then bisect over integers.
  double lo = x;
  double hi = x + 1.0;
  for (double step = 1.0; survival(lo) < u; step *= 2.0) hi = lo, lo = std::fmax(xmin, lo - step);
  for (double step = 1.0; survival(hi) >= u; step *= 2.0) lo = hi, hi += step;
  while (hi - lo > 1.0) {
    const double mid = std::floor(0.5 * (lo + hi));
    (survival(mid) >= u ? lo : hi) = mid;
  }
  return lo;
}

double draw_bounded_power_law(Rng& rng, double tau, double xmin, double xmax) {
  const double u = rng.uniform();
  const double b = 1.0 - tau;
  const double r = std::log(xmax / xmin);
  if (std::fabs(b * r) < 1e-12) return xmin * std::exp(u * r);
  // x = xmin * [1 + u (e^{b r} - 1)]^{1/b}, written with expm1/log1p for b r near 0.
  const double x = xmin * std::exp(std::log1p(u * std::expm1(b * r)) / b);
  return std::fmin(std::fmax(x, xmin), xmax);
}

double draw_cutoff_power_law(Rng& rng, double tau, double m0, double xmin) {
  if (tau < 1.0) {
    for (;;) {
      const double x = m0 * rng.gamma(1.0 - tau);
      if (x >= xmin) return x;
    }
  }
  for (;;) {
    const double x = tau == 1.0 ? xmin + m0 * -std::log(rng.uniform()) : draw_power_law(rng, tau, xmin);
    if (tau == 1.0) {
      // m^-1 e^{-m/m0}: exponential proposal, accept with xmin / x.
      if (rng.uniform() < xmin / x) return x;
      continue;
    }
    if (rng.uniform() < std::exp(-(x - xmin) / m0)) return x;
  }
}

double draw_lognormal(Rng& rng, double mu, double sigma, double xmin) {
  for (;;) {
    const double x = std::exp(mu + sigma * rng.normal());
    if (x >= xmin) return x;
  }
}

double draw_exponential(Rng& rng, double rate, double xmin) { return xmin - std::log(rng.uniform()) / rate; }

}  // namespace shellfrag
