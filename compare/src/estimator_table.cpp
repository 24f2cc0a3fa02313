#include "shellfrag/compare/estimator_table.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "shellfrag/compare/bounded_power_law.hpp"
#include "shellfrag/compare/cutoff_power_law.hpp"
#include "shellfrag/compare/log_binned_line.hpp"
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"

namespace shellfrag {

std::string estimator_option_problem(const EstimatorOptions& o, const EstimatorOptionNames& names) {
  const auto name = [](std::string_view n) { return std::string(n); };
  if (!std::isnan(o.xmin) && !(o.xmin > 0 && std::isfinite(o.xmin))) {
    return name(names.xmin) + " " + shortest_decimal(o.xmin) + ": must be a finite number > 0";
  }
  if (!std::isnan(o.xmax) && !(o.xmax > 0 && std::isfinite(o.xmax))) {
    return name(names.xmax) + " " + shortest_decimal(o.xmax) + ": must be a finite number > 0";
  }
  if (o.xmin > 0 && o.xmax <= o.xmin) {  // both given (each is NaN when not)
    return name(names.xmax) + " " + shortest_decimal(o.xmax) + ": must be above " + name(names.xmin) + " " +
           shortest_decimal(o.xmin);
  }
  if (o.min_tail < 2) return name(names.min_tail) + " " + std::to_string(o.min_tail) + ": must be at least 2";
  if (!(o.confidence > 0 && o.confidence < 1)) {
    return name(names.confidence) + " " + shortest_decimal(o.confidence) + " must lie in (0, 1)";
  }
  if (!(o.bins_per_decade > 0) || !std::isfinite(o.bins_per_decade)) {
    return name(names.bins_per_decade) + " " + shortest_decimal(o.bins_per_decade) + " must be > 0";
  }
  for (const double edge : {o.ls_lower, o.ls_upper}) {
    if (!std::isnan(edge) && !(edge >= 0))
      return name(names.ls_range) + " " + shortest_decimal(edge) + ": must be >= 0";
  }
  if (o.ls_lower >= o.ls_upper) {  // both given (each is NaN when not)
    return name(names.ls_range) + " [" + shortest_decimal(o.ls_lower) + ", " + shortest_decimal(o.ls_upper) +
           "]: the lower end must be below the upper";
  }
  if (!(o.significance >= 0 && o.significance <= 1)) {
    return name(names.significance) + " " + shortest_decimal(o.significance) + " must lie in [0, 1]";
  }
  return {};
}

namespace {

// The columns that every maximum-likelihood tail fit (plain, bounded, with cut-off) fills alike.
template <typename TailFit>
void fill_tail_fit_columns(EstimatorRow& row, const TailFit& fit) {
  row.n_tail = fit.n_tail;
  row.tau = fit.tau;
  row.tau_err = fit.tau_err;
  row.xmin = fit.xmin;
  row.ks = fit.ks;
  row.log_likelihood = fit.log_likelihood;
}

}  // namespace

const EstimatorRow* EstimatorTable::row(std::string_view method) const {
  for (const EstimatorRow& r : rows) {
    if (r.method == method) return &r;
  }
  return nullptr;
}

EstimatorTable fit_every_estimator(std::span<const double> m, double total_mass, const EstimatorOptions& o,
                                   std::string_view where) {
  if (const std::string problem = estimator_option_problem(o); !problem.empty()) throw InputError(problem);
  EstimatorTable r;
  r.kind = o.kind ? *o.kind : (is_integer_valued(m) ? MassKind::discrete : MassKind::continuous);
  PowerLawOptions plo;
  plo.kind = r.kind;
  plo.xmin = o.xmin;
  plo.min_tail = o.min_tail;
  if (o.exhaustive_scan) plo.exhaustive_work = std::numeric_limits<double>::infinity();
  r.mle = fit_power_law(m, plo, where);
  BootstrapOptions bo{o.bootstrap, o.confidence, o.seed, o.threads};
  if (o.bootstrap > 0) r.interval = bootstrap_tau(m, plo, bo);
  bo.replicates = o.gof;
  if (o.gof > 0) r.gof = goodness_of_fit(m, r.mle, plo, bo);

  EstimatorRow mle{"mle", r.mle.n};
  fill_tail_fit_columns(mle, r.mle);
  if (o.bootstrap > 0) {
    mle.tau_low = r.interval.tau_low;
    mle.tau_high = r.interval.tau_high;
  }
  if (o.gof > 0) mle.p_value = r.gof.p_value;
  r.rows.push_back(mle);

  // The secondary methods may fail where the main fit succeeds (e.g. fewer than 3 log bins):
  // their row then says why, and the rest of the table stands.
  const auto attempt = [&](const std::string& method, auto&& fill) {
    EstimatorRow row{method, m.size()};
    try {
      fill(row);
    } catch (const Error& e) {
      row = EstimatorRow{method, m.size()};
      row.error = e.what();
    }
    r.rows.push_back(row);
  };
  attempt("mle_bounded", [&](EstimatorRow& row) {
    const BoundedPowerLawFit b = fit_bounded_power_law(m, {r.kind, r.mle.xmin, o.xmax}, where);
    fill_tail_fit_columns(row, b);
    row.xmax = b.xmax;
  });
  std::optional<CutoffPowerLawFit> cutoff;  // reused by the likelihood-ratio test below
  attempt("mle_cutoff", [&](EstimatorRow& row) {
    const CutoffPowerLawFit& c = cutoff.emplace(fit_cutoff_power_law(m, {r.kind, r.mle.xmin}, where));
    fill_tail_fit_columns(row, c);
    row.m0 = c.m0;
    row.m0_err = c.m0_err;
  });
  LogBinOptions lb;
  lb.bins_per_decade = o.bins_per_decade;
  lb.integer_edges = r.kind == MassKind::discrete;
  r.bins = log_binned_density(m, lb);
  attempt("ls_logbin", [&](EstimatorRow& row) {
    const double lo = std::isnan(o.ls_lower) ? r.mle.xmin : o.ls_lower;
    const double hi = std::isnan(o.ls_upper) ? std::numeric_limits<double>::infinity() : o.ls_upper;
    const LogBinnedLineFit& ls = r.ls.emplace(fit_log_binned_line(r.bins, lo, hi));
    row.n_tail = ls.count;
    row.tau = ls.tau;
    row.tau_err = ls.tau_err;
    // The mass range the line uses (n_tail masses), not the bin centres that chose the bins.
    row.xmin = ls.lower_edge;
    row.xmax = ls.upper_edge;
  });

  try {
    r.vuong = vuong_tests(m, {r.kind, r.mle.xmin, o.significance, cutoff ? &*cutoff : nullptr}, where);
  } catch (const Error& e) {
    r.vuong_error = e.what();
  }
  r.moments = event_moments(m, total_mass);
  return r;
}

}  // namespace shellfrag
