#include "shellfrag/compare/power_law_bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "shellfrag/compare/random_masses.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check(const BootstrapOptions& b) {
  if (b.replicates < 1) throw InputError("bootstrap: replicates = 0 (at least 1)");
  if (!(b.confidence > 0.0 && b.confidence < 1.0)) {
    throw InputError("bootstrap: confidence = " + shortest_decimal(b.confidence) + " must lie in (0, 1)");
  }
}

unsigned thread_count(unsigned requested, std::size_t work) {
  unsigned t = requested == 0 ? std::max(1U, std::thread::hardware_concurrency()) : requested;
  return static_cast<unsigned>(std::min<std::size_t>(t, work));
}

// Runs body(r) for r in [0, count) on `threads` threads (replicate r on thread r % threads).
// body must not throw Error subclasses it wants to see: failures are its own business; any
// other exception is rethrown after all threads finish.
template <class Body>
void parallel_replicates(std::size_t count, unsigned threads, Body&& body) {
  if (threads <= 1) {
    for (std::size_t r = 0; r < count; ++r) body(r);
    return;
  }
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      try {
        for (std::size_t r = t; r < count; r += threads) body(r);
      } catch (...) {
        errors[t] = std::current_exception();
      }
    });
  }
  for (auto& th : pool) th.join();
  for (auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

// Percentile of sorted values by linear interpolation between order statistics (type 7).
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return nan;
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  if (k + 1 >= sorted.size()) return sorted.back();
  return sorted[k] + (h - static_cast<double>(k)) * (sorted[k + 1] - sorted[k]);
}

double standard_deviation(const std::vector<double>& v) {
  if (v.size() < 2) return nan;
  double mean = 0.0;
  for (const double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (const double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

BootstrapInterval bootstrap_tau(std::span<const double> masses, const PowerLawOptions& options,
                                const BootstrapOptions& bootstrap) {
  check(bootstrap);
  const std::size_t R = bootstrap.replicates;
  std::vector<double> tau(R, nan);
  std::vector<double> xmin(R, nan);
  const std::vector<double> data(masses.begin(), masses.end());
  parallel_replicates(R, thread_count(bootstrap.threads, R), [&](std::size_t r) {
    Rng rng = Rng::stream(bootstrap.seed, r);
    std::vector<double> resample(data.size());
    for (auto& m : resample) m = data[rng.below(data.size())];
    try {
      const PowerLawFit f = fit_power_law(resample, options);
      tau[r] = f.tau;
      xmin[r] = f.xmin;
    } catch (const Error&) {
      // left as NaN: counted as failed
    }
  });
  BootstrapInterval out;
  std::vector<double> ok_tau;
  std::vector<double> ok_xmin;
  for (std::size_t r = 0; r < R; ++r) {
    if (std::isfinite(tau[r])) ok_tau.push_back(tau[r]), ok_xmin.push_back(xmin[r]);
  }
  out.replicates = R;
  out.failed = R - ok_tau.size();
  std::sort(ok_tau.begin(), ok_tau.end());
  const double alpha = 1.0 - bootstrap.confidence;
  out.tau_low = percentile(ok_tau, alpha / 2);
  out.tau_high = percentile(ok_tau, 1.0 - alpha / 2);
  out.tau_sd = standard_deviation(ok_tau);
  out.xmin_sd = standard_deviation(ok_xmin);
  return out;
}

GoodnessOfFit goodness_of_fit(std::span<const double> masses, const PowerLawFit& fit, const PowerLawOptions& options,
                              const BootstrapOptions& bootstrap) {
  check(bootstrap);
  std::vector<double> below;
  for (const double m : masses) {
    if (m < fit.xmin) below.push_back(m);
  }
  const std::size_t n = masses.size();
  const double p_tail = static_cast<double>(fit.n_tail) / static_cast<double>(n);
  const std::size_t R = bootstrap.replicates;
  std::vector<double> ks(R, nan);
  parallel_replicates(R, thread_count(bootstrap.threads, R), [&](std::size_t r) {
    Rng rng = Rng::stream(bootstrap.seed ^ 0x5eed0f600dULL, r);
    std::vector<double> synthetic(n);
    for (auto& m : synthetic) {
      if (below.empty() || rng.uniform() < p_tail) {
        m = fit.kind == MassKind::discrete ? draw_discrete_power_law(rng, fit.tau, fit.xmin)
                                           : draw_power_law(rng, fit.tau, fit.xmin);
      } else {
        m = below[rng.below(below.size())];
      }
    }
    try {
      ks[r] = fit_power_law(synthetic, options).ks;
    } catch (const Error&) {
      // failed replicate
    }
  });
  GoodnessOfFit out;
  out.ks = fit.ks;
  out.replicates = R;
  std::size_t ok = 0;
  std::size_t worse = 0;
  for (const double d : ks) {
    if (!std::isfinite(d)) continue;
    ++ok;
    if (d >= fit.ks) ++worse;
  }
  out.failed = R - ok;
  out.p_value = ok > 0 ? static_cast<double>(worse) / static_cast<double>(ok) : nan;
  return out;
}

}  // namespace shellfrag
