// fit(): every estimator of tau on one sample (compare/estimator_table), the numbers of
// `shellfrag fit --json` for the same options and seed.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <span>
#include <string>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "shellfrag/compare/estimator_table.hpp"
#include "shellfrag/compare/log_binning.hpp"
#include "shellfrag/compare/mass_sample.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "without_gil.hpp"

namespace shellfrag::python {
namespace {

using Masses = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The masses as the estimators read them, without a copy; InputError for what a mass sample
// may not hold (MassSample's rules).
std::span<const double> checked_masses(const Masses& masses) {
  if (masses.ndim() != 1) throw InputError("masses: expected a 1-D array, got " + std::to_string(masses.ndim()) + "-D");
  const std::span<const double> m(masses.data(), static_cast<std::size_t>(masses.size()));
  if (m.empty()) throw InputError("masses: the sample is empty");
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (!(std::isfinite(m[i]) && m[i] > 0)) {
      throw InputError("masses[" + std::to_string(i) + "] = " + shortest_decimal(m[i]) + ": must be finite and > 0");
    }
  }
  return m;
}

py::dict row_dict(const EstimatorRow& row) {
  py::dict d;
  d["method"] = row.method;
  d["n"] = row.n;
  d["n_tail"] = row.n_tail;
  d["tau"] = row.tau;
  d["tau_err"] = row.tau_err;
  d["tau_low"] = row.tau_low;
  d["tau_high"] = row.tau_high;
  d["xmin"] = row.xmin;
  d["xmax"] = row.xmax;
  d["ks"] = row.ks;
  d["p_value"] = row.p_value;
  d["m0"] = row.m0;
  d["m0_err"] = row.m0_err;
  d["log_likelihood"] = row.log_likelihood;
  d["error"] = row.error.empty() ? py::object(py::none()) : py::object(py::str(row.error));
  return d;
}

py::dict bins_dict(const std::vector<LogBin>& b) {
  py::dict bins;
  bins["lower"] = column<double>(b, [](const LogBin& x) { return x.lower; });
  bins["upper"] = column<double>(b, [](const LogBin& x) { return x.upper; });
  bins["centre"] = column<double>(b, [](const LogBin& x) { return x.centre; });
  bins["count"] = column<std::int64_t>(b, [](const LogBin& x) { return x.count; });
  bins["F"] = column<double>(b, [](const LogBin& x) { return x.density; });
  bins["error"] = column<double>(b, [](const LogBin& x) { return x.error; });
  return bins;
}

py::dict table_dict(const EstimatorTable& t) {
  py::dict d;
  d["kind"] = std::string(kind_name(t.kind));
  py::list rows;
  for (const auto& row : t.rows) rows.append(row_dict(row));
  d["rows"] = rows;
  d["xmin_scan"] = t.mle.scan.exhaustive ? "exhaustive" : "hierarchical";
  d["bootstrap"] = py::dict(py::arg("replicates") = t.interval.replicates, py::arg("failed") = t.interval.failed,
                            py::arg("tau_sd") = t.interval.tau_sd, py::arg("xmin_sd") = t.interval.xmin_sd);
  d["gof"] = py::dict(py::arg("replicates") = t.gof.replicates, py::arg("failed") = t.gof.failed,
                      py::arg("p_value") = t.gof.p_value, py::arg("ks") = t.gof.ks);
  py::list vuong;
  for (const auto& v : t.vuong) {
    vuong.append(py::dict(py::arg("alternative") = v.alternative, py::arg("nested") = v.nested,
                          py::arg("log_likelihood_ratio") = v.log_likelihood_ratio,
                          py::arg("normalised_ratio") = v.normalised_ratio, py::arg("p_value") = v.p_value,
                          py::arg("p_value_chi2") = v.p_value_chi2, py::arg("favoured") = v.favoured));
  }
  d["vuong"] = vuong;
  d["vuong_error"] = t.vuong_error.empty() ? py::object(py::none()) : py::object(py::str(t.vuong_error));
  const EventMoments& e = t.moments;
  d["moments"] =
      py::dict(py::arg("fragments") = e.fragments, py::arg("total_mass") = e.total_mass, py::arg("M1") = e.m1,
               py::arg("M2") = e.m2, py::arg("average_mass") = e.average_mass,
               py::arg("mmax_over_total") = e.largest_fraction, py::arg("m2nd_over_total") = e.second_fraction);
  d["log_bins"] = bins_dict(t.bins);
  return d;
}

}  // namespace

void add_fit(py::module_& m) {
  m.def(
      "fit_every_estimator",
      [](const Masses& masses, std::optional<double> total_mass, std::optional<std::string> kind, double xmin,
         double xmax, std::size_t min_tail, bool exhaustive_scan, double bins_per_decade, double ls_lower,
         double ls_upper, std::size_t bootstrap, std::size_t gof, double confidence, std::uint64_t seed,
         unsigned threads, double significance, const std::string& where) {
        const std::span<const double> m = checked_masses(masses);
        const double sum = sum_of_masses(m);
        const double total = total_mass.value_or(sum);
        if (!(std::isfinite(total) && total_mass_covers(total, sum))) {
          throw InputError(where + ": total_mass " + shortest_decimal(total) + " is below the sum of the masses " +
                           shortest_decimal(sum));
        }
        EstimatorOptions o;
        if (kind == "discrete") o.kind = MassKind::discrete;
        if (kind == "continuous") o.kind = MassKind::continuous;
        if (kind && !o.kind) throw InputError("kind '" + *kind + "': expected 'discrete' or 'continuous'");
        o.xmin = xmin;
        o.xmax = xmax;
        o.min_tail = min_tail;
        o.exhaustive_scan = exhaustive_scan;
        o.bins_per_decade = bins_per_decade;
        o.ls_lower = ls_lower;
        o.ls_upper = ls_upper;
        o.bootstrap = bootstrap;
        o.gof = gof;
        o.confidence = confidence;
        o.seed = seed;
        o.threads = threads;
        o.significance = significance;
        // The bootstrap runs for seconds on its own threads.
        const EstimatorTable table = without_gil([&] { return fit_every_estimator(m, total, o, where); });
        return table_dict(table);
      },
      py::arg("masses"), py::arg("total_mass"), py::arg("kind"), py::arg("xmin"), py::arg("xmax"), py::arg("min_tail"),
      py::arg("exhaustive_scan"), py::arg("bins_per_decade"), py::arg("ls_lower"), py::arg("ls_upper"),
      py::arg("bootstrap"), py::arg("gof"), py::arg("confidence"), py::arg("seed"), py::arg("threads"),
      py::arg("significance"), py::arg("where"), "Every estimator of tau on one sample (see shellfrag.fit).");

  m.def(
      "log_bins",
      [](const Masses& masses, double bins_per_decade, double lower, bool integer_edges) {
        LogBinOptions o;
        o.bins_per_decade = bins_per_decade;
        o.lower = lower;
        o.integer_edges = integer_edges;
        return bins_dict(log_binned_density(checked_masses(masses), o));
      },
      py::arg("masses"), py::arg("bins_per_decade"), py::arg("lower"), py::arg("integer_edges"),
      "F(m) on log bins (see shellfrag.log_bins).");
}

}  // namespace shellfrag::python
