// Speed targets of the statistics (issue 5), printed as figures, plus error against run time
// of the hierarchical xmin scan.
//   build/bench/bench_power_law_fit [DIR]
//   1. the xmin scan on 10^6 masses, one thread (target <= 5 s), continuous and discrete;
//   2. 1000 bootstrap replicates of 10^4 masses on 2 threads (target <= 10 s);
//   3. hierarchical against exhaustive scan: time and the difference in xmin and tau;
//   4. with DIR (a folder of Clauset et al.'s data sets as *.txt, one value per line): the fits
//      of each, to set beside their Table 6.1.
// Plain main, not Google Benchmark: each figure is one long run, not a micro-benchmark.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "shellfrag/compare/power_law_bootstrap.hpp"
#include "shellfrag/compare/power_law_fit.hpp"
#include "shellfrag/compare/random_masses.hpp"

namespace {

using namespace shellfrag;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class F>
double timed(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return seconds_since(t0);
}

// Power law above `xmin` on top of a log-uniform body below it, so that the scan has a real
// xmin to find.
std::vector<double> body_and_tail(std::size_t n, double tau, double xmin, bool discrete, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> x(n);
  for (auto& m : x) {
    if (rng.uniform() < 0.3) {
      m = std::exp(std::log(xmin) * rng.uniform());
      if (discrete) m = std::fmax(1.0, std::floor(m));
    } else {
      m = discrete ? draw_discrete_power_law(rng, tau, xmin) : draw_power_law(rng, tau, xmin);
    }
  }
  return x;
}

void scan_timing() {
  std::printf("1. xmin scan on 10^6 masses, 1 thread (target <= 5 s)\n");
  for (const bool discrete : {false, true}) {
    for (const double tau : {1.35, 2.5}) {
      const auto x = body_and_tail(1000000, tau, 10.0, discrete, 1);
      PowerLawOptions o;
      o.kind = discrete ? MassKind::discrete : MassKind::continuous;
      PowerLawFit f;
      const double t = timed([&] { f = fit_power_law(x, o); });
      std::printf("   %-10s tau %.2f: %.2f s  (tau %.4f +- %.4f, xmin %g, n_tail %zu, %zu of %zu candidates, %s)\n",
                  discrete ? "discrete" : "continuous", tau, t, f.tau, f.tau_err, f.xmin, f.n_tail,
                  f.scan.ks_evaluations, f.scan.candidates, f.scan.exhaustive ? "exhaustive" : "hierarchical");
    }
  }
}

void bootstrap_timing() {
  std::printf("2. 1000 bootstrap replicates of 10^4 masses, 2 threads (target <= 10 s)\n");
  for (const bool discrete : {false, true}) {
    const auto x = body_and_tail(10000, 1.35, 10.0, discrete, 2);
    PowerLawOptions o;
    o.kind = discrete ? MassKind::discrete : MassKind::continuous;
    BootstrapInterval b;
    const double t = timed([&] { b = bootstrap_tau(x, o, {1000, 0.95, 1, 2}); });
    std::printf("   %-10s: %.2f s  (tau in [%.4f, %.4f], sd %.4f, %zu failed)\n", discrete ? "discrete" : "continuous",
                t, b.tau_low, b.tau_high, b.tau_sd, b.failed);
    PowerLawFit f = fit_power_law(x, o);
    GoodnessOfFit g;
    const double tg = timed([&] { g = goodness_of_fit(x, f, o, {1000, 0.95, 1, 2}); });
    std::printf("   %-10s goodness of fit, 1000 replicates: %.2f s (p = %.3f)\n", "", tg, g.p_value);
  }
}

void scan_accuracy() {
  std::printf("3. default (hierarchical + polish) vs exhaustive xmin scan (continuous, 10 samples each)\n");
  std::printf("   %7s %5s  %9s %9s  %8s  %12s %12s\n", "n", "tau", "t_dflt/s", "t_exh/s", "same", "max|dxmin|",
              "max|dtau|/err");
  for (const std::size_t n : {5000, 10000, 30000}) {
    for (const double tau : {1.35, 2.5}) {
      double th = 0;
      double te = 0;
      int same = 0;
      double dx = 0;
      double dt = 0;
      for (int s = 0; s < 10; ++s) {
        const auto x = body_and_tail(n, tau, 10.0, false, 100 + s);
        const PowerLawOptions h;  // the default: hierarchical beyond ~2000 distinct masses
        PowerLawOptions e;
        e.exhaustive_work = std::numeric_limits<double>::infinity();
        PowerLawFit fh;
        PowerLawFit fe;
        th += timed([&] { fh = fit_power_law(x, h); });
        te += timed([&] { fe = fit_power_law(x, e); });
        same += fh.xmin == fe.xmin;
        dx = std::fmax(dx, std::fabs(fh.xmin - fe.xmin));
        dt = std::fmax(dt, std::fabs(fh.tau - fe.tau) / fe.tau_err);
      }
      std::printf("   %7zu %5.2f  %9.4f %9.4f  %5d/10  %12.4g %12.3g\n", n, tau, th / 10, te / 10, same, dx, dt);
    }
  }
}

void reference_sets(const std::filesystem::path& dir) {
  std::printf("4. data sets in %s (discrete when all values are integers)\n", dir.c_str());
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".txt") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& p : files) {
    std::ifstream in(p);
    std::vector<double> x;
    for (double v = 0; in >> v;) {
      if (v > 0) x.push_back(v);
    }
    bool integers = true;
    for (const double v : x) integers = integers && v == std::floor(v);
    PowerLawOptions o;
    o.kind = integers ? MassKind::discrete : MassKind::continuous;
    o.min_tail = 2;
    o.exhaustive_work = std::numeric_limits<double>::infinity();
    PowerLawFit f;
    const double t = timed([&] { f = fit_power_law(x, o); });
    GoodnessOfFit g;
    const double tg = timed([&] { g = goodness_of_fit(x, f, o, {250, 0.95, 1, 2}); });
    std::printf("   %-14s n %6zu  xmin %-9g alpha %.3f +- %.3f  n_tail %5zu  p %.2f (250 reps)  %.2f s + %.1f s\n",
                p.filename().c_str(), x.size(), f.xmin, f.tau, f.tau_err, f.n_tail, g.p_value, t, tg);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // figures appear as they are measured
  scan_timing();
  bootstrap_timing();
  scan_accuracy();
  if (argc > 1) reference_sets(argv[1]);
  return 0;
}
