#pragma once
// Seeded random numbers and draws from the model mass distributions, for the bootstrap and for
// tests. Deterministic across platforms: a 64-bit Mersenne twister with our own conversion to
// doubles (std:: distributions are implementation-defined), and one stream per bootstrap
// replicate, derived from (seed, replicate), so results do not depend on the thread count.
#include <cstdint>
#include <random>
#include <span>
#include <vector>

namespace shellfrag {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // The independent stream for replicate `index` of a run seeded with `seed`.
  static Rng stream(std::uint64_t seed, std::uint64_t index);

  double uniform();                  // in (0, 1), 53 random bits
  double normal();                   // standard normal (Marsaglia's polar method)
  double gamma(double shape);        // Gamma(shape, 1), shape > 0 (Marsaglia-Tsang)
  std::size_t below(std::size_t n);  // uniform in [0, n), n > 0, without modulo bias

 private:
  std::mt19937_64 engine_;
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

// Continuous power law p(m) = (tau-1)/xmin (m/xmin)^-tau, m >= xmin; tau > 1.
double draw_power_law(Rng& rng, double tau, double xmin);

// Discrete power law P(m) = m^-tau / zeta(tau, xmin), m = xmin, xmin+1, ...; tau > 1, xmin a
// positive integer. Exact inversion of the CDF with the Hurwitz zeta (Clauset et al. 2009,
// appendix D) by bracketing and bisection, from the start
// x0 = floor(1/2 + ((tau - 1) zeta(tau, xmin) u)^(-1/(tau-1))) (zeta(tau, x) ~ (x - 1/2)^(1-tau)
// / (tau - 1) with relative error O(x^-2)); above 1e7, x0 itself is returned.
double draw_discrete_power_law(Rng& rng, double tau, double xmin);

// Bounded power law p(m) ~ m^-tau on [xmin, xmax]; any real tau (tau <= 1 included).
double draw_bounded_power_law(Rng& rng, double tau, double xmin, double xmax);

// Power law with exponential cut-off p(m) ~ m^-tau exp(-m/m0), m >= xmin; any real tau
// (tau < 1 by a truncated gamma draw, tau >= 1 by rejection from the pure power law).
double draw_cutoff_power_law(Rng& rng, double tau, double m0, double xmin);

// Log-normal exp(mu + sigma N(0,1)), truncated to m >= xmin (by rejection).
double draw_lognormal(Rng& rng, double mu, double sigma, double xmin);

// Shifted exponential xmin + Exp(rate).
double draw_exponential(Rng& rng, double rate, double xmin);

// n draws of `draw` collected into a vector.
template <class Draw>
std::vector<double> draw_sample(std::size_t n, Draw&& draw) {
  std::vector<double> out(n);
  for (auto& x : out) x = draw();
  return out;
}

}  // namespace shellfrag
