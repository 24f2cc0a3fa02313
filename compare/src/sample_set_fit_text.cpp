// The table of `shellfrag fit`: a missing value (NaN) shows as "-", a bootstrap p of 0 as
// "<1/replicates".
#include <cmath>
#include <string>

#include "shellfrag/compare/sample_set_fit.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag {
namespace {

// Table cells: a missing value (NaN) shows as "-".
std::string num(double x, int digits = 5) { return std::isnan(x) ? "-" : significant(x, digits); }

}  // namespace

void write_text(std::FILE* out, const SampleSetFit& fit) {
  const EstimatorOptions& f = fit.options.fit;
  std::fprintf(out, "%s; seed %llu, %zu bootstrap and %zu goodness-of-fit replicates, %g%% intervals\n",
               written_by().c_str(), static_cast<unsigned long long>(f.seed), f.bootstrap, f.gof, 100.0 * f.confidence);
  for (const auto& r : fit.samples) {
    std::fprintf(out, "\nsample: %s (%zu masses, %s%s%s)\n", r.name.c_str(), r.sample.masses.size(),
                 std::string(kind_name(r.table.kind)).c_str(), r.sample.unit.empty() ? "" : ", unit ",
                 r.sample.unit.c_str());
    std::fprintf(out, "  %-12s %8s %8s %8s %19s %10s %10s %8s %6s %10s\n", "method", "n_tail", "tau", "tau_err",
                 "interval", "xmin", "xmax", "ks", "p", "m0");
    for (const auto& row : r.table.rows) {
      const std::string interval =
          std::isnan(row.tau_low) ? "-" : "[" + num(row.tau_low) + ", " + num(row.tau_high) + "]";
      if (!row.error.empty()) {
        std::fprintf(out, "  %-12s no fit: %s\n", row.method.c_str(), row.error.c_str());
        continue;
      }
      // A bootstrap p of 0 only says p < 1/replicates.
      const std::size_t gof_ok = r.table.gof.replicates - r.table.gof.failed;
      const std::string p =
          row.p_value == 0.0 && gof_ok > 0 ? "<" + num(1.0 / static_cast<double>(gof_ok), 1) : num(row.p_value, 2);
      std::fprintf(out, "  %-12s %8zu %8s %8s %19s %10s %10s %8s %6s %10s\n", row.method.c_str(), row.n_tail,
                   num(row.tau).c_str(), num(row.tau_err, 2).c_str(), interval.c_str(), num(row.xmin).c_str(),
                   num(row.xmax).c_str(), num(row.ks, 3).c_str(), p.c_str(), num(row.m0).c_str());
    }
    if (!r.table.vuong_error.empty())
      std::fprintf(out, "  likelihood-ratio tests not run: %s\n", r.table.vuong_error.c_str());
    if (!r.table.vuong.empty())
      std::fprintf(out, "  likelihood ratio vs power law above xmin (R > 0 favours the power law):\n");
    for (const auto& v : r.table.vuong) {
      std::fprintf(out, "    %-17s R = %-10s p = %-9s %s%s\n", v.alternative.c_str(),
                   num(v.log_likelihood_ratio).c_str(), num(v.p_value, 3).c_str(), v.favoured.c_str(),
                   v.nested ? " (nested)" : "");
    }
    const EventMoments& e = r.table.moments;
    std::fprintf(out, "  moments: M2/M1 = %s, Mmax/Mtot = %s, M2nd/Mtot = %s (Mtot = %s)\n",
                 num(e.average_mass).c_str(), num(e.largest_fraction).c_str(), num(e.second_fraction).c_str(),
                 num(e.total_mass).c_str());
  }
  for (const auto& [unit, avg] : fit.averages) {
    std::fprintf(out, "\naverages over the %zu samples (events) in %s, +- standard error:\n", avg.events,
                 unit.empty() ? "no unit" : unit.c_str());
    std::fprintf(out, "  M2/M1 = %s +- %s, Mmax/Mtot = %s +- %s, M2nd/Mtot = %s +- %s\n",
                 num(avg.average_mass.mean).c_str(), num(avg.average_mass.error, 2).c_str(),
                 num(avg.largest_fraction.mean).c_str(), num(avg.largest_fraction.error, 2).c_str(),
                 num(avg.second_fraction.mean).c_str(), num(avg.second_fraction.error, 2).c_str());
  }
  for (const auto& p : fit.pairs) {
    const auto& c = p.comparison;
    std::fprintf(out, "\ncompare %s with %s (masses / %s mass, above %s: %zu and %zu masses):\n",
                 fit.samples[p.a].name.c_str(), fit.samples[p.b].name.c_str(),
                 std::string(normalisation_name(fit.options.normalisation)).c_str(), num(c.cut).c_str(), c.n_a, c.n_b);
    std::fprintf(out, "  KS D = %s (p = %s, asymptotic %s), AD A2 = %s (p = %s), %zu permutations\n",
                 num(c.ks, 4).c_str(), num(c.ks_p, 3).c_str(), num(c.ks_p_asymptotic, 3).c_str(), num(c.ad, 4).c_str(),
                 num(c.ad_p, 3).c_str(), c.permutations);
    std::fprintf(out, "  tau_a - tau_b = %s +- %s, %g%% interval [%s, %s]\n", num(c.tau_difference, 4).c_str(),
                 num(c.tau_difference_err, 2).c_str(), 100.0 * f.confidence, num(c.tau_difference_low, 4).c_str(),
                 num(c.tau_difference_high, 4).c_str());
  }
}

}  // namespace shellfrag
