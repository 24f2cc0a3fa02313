// The JSON of `shellfrag fit --json`: one object per estimator row, likelihood-ratio test,
// event, pair and sample's log bins.
#include <cstdint>

#include "shellfrag/compare/estimator_json.hpp"
#include "shellfrag/compare/sample_set_fit.hpp"
#include "shellfrag/compare/two_sample_json.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag {
namespace {

// "fits": one object per estimator row of every sample.
void write_fits(JsonWriter& j, const std::vector<FittedSample>& results) {
  j.key("fits").begin_array();
  for (const auto& r : results) {
    for (const auto& row : r.table.rows) {
      j.begin_object();
      j.key("sample").value(r.name);
      j.key("method").value(row.method);
      j.key("kind").value(kind_name(r.table.kind));
      j.key("unit").value(r.sample.unit);
      write_estimator_row_fields(j, row);
      if (row.method == "mle") {
        j.key("xmin_scan").value(r.table.mle.scan.exhaustive ? "exhaustive" : "hierarchical");
        j.key("bootstrap_failed").value(r.table.interval.failed);
        j.key("gof_failed").value(r.table.gof.failed);
      }
      j.end_object();
    }
  }
  j.end_array();
}

// "vuong": the likelihood-ratio tests of each sample's power law against the alternatives.
void write_vuong(JsonWriter& j, const std::vector<FittedSample>& results) {
  j.key("vuong").begin_array();
  for (const auto& r : results) {
    if (!r.table.vuong_error.empty()) {
      j.begin_object().key("sample").value(r.name).key("error").value(r.table.vuong_error).end_object();
    }
    for (const auto& v : r.table.vuong) {
      j.begin_object();
      j.key("sample").value(r.name);
      write_vuong_fields(j, v, r.table.mle.xmin);
      j.end_object();
    }
  }
  j.end_array();
}

// "moments": the paper's single-event moments, and their averages per unit.
void write_moments(JsonWriter& j, const std::vector<FittedSample>& results, const std::vector<UnitAverage>& averages) {
  j.key("moments").begin_object();
  j.key("events").objects(results, [&](const auto& r) {
    const EventMoments& e = r.table.moments;
    j.key("sample").value(r.name);
    j.key("fragments").value(e.fragments);
    j.key("total_mass").value(e.total_mass);
    j.key("M1").value(e.m1);
    j.key("M2").value(e.m2);
    j.key("average_mass").value(e.average_mass);
    j.key("mmax_over_total").value(e.largest_fraction);
    j.key("m2nd_over_total").value(e.second_fraction);
  });
  const auto mean_err = [&](const char* name, const MeanWithError& v) {
    j.key(name).begin_object().key("mean").value(v.mean).key("error").value(v.error).end_object();
  };
  j.key("averages").begin_array();  // one entry per unit with two or more events
  for (const auto& [unit, avg] : averages) {
    j.begin_object();
    j.key("unit").value(unit);
    j.key("events").value(avg.events);
    mean_err("average_mass", avg.average_mass);
    mean_err("mmax_over_total", avg.largest_fraction);
    mean_err("m2nd_over_total", avg.second_fraction);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

// "comparisons": each pair of samples.
void write_comparisons(JsonWriter& j, const SampleSetFit& fit) {
  const auto& results = fit.samples;
  j.key("comparisons").objects(fit.pairs, [&](const auto& p) {
    const auto& c = p.comparison;
    j.key("a").value(results[p.a].name);
    j.key("b").value(results[p.b].name);
    j.key("normalisation").value(normalisation_name(fit.options.normalisation));
    write_two_sample_fields(j, c);
  });
}

// "log_bins": each sample's log-binned F(m).
void write_log_bins(JsonWriter& j, const SampleSetFit& fit) {
  const auto& results = fit.samples;
  j.key("log_bins").objects(results, [&](const auto& r) {
    j.key("sample").value(r.name);
    j.key("bins_per_decade").value(fit.options.fit.bins_per_decade);
    j.key("bins").objects(r.table.bins, [&](const auto& b) {
      j.key("lower").value(b.lower).key("upper").value(b.upper).key("centre").value(b.centre);
      j.key("count").value(b.count).key("F").value(b.density).key("error").value(b.error);
    });
  });
}

}  // namespace

void write_json(JsonWriter& j, const SampleSetFit& fit, std::string_view command) {
  const EstimatorOptions& o = fit.options.fit;
  j.begin_object();
  j.key("written_by").value(written_by());
  j.key("command").value(command);
  j.key("seed").value(static_cast<std::int64_t>(o.seed));
  j.key("bootstrap_replicates").value(o.bootstrap);
  j.key("gof_replicates").value(o.gof);
  j.key("confidence").value(o.confidence);
  write_fits(j, fit.samples);
  write_vuong(j, fit.samples);
  write_moments(j, fit.samples, fit.averages);
  write_comparisons(j, fit);
  write_log_bins(j, fit);
  j.end_object();
}

}  // namespace shellfrag
