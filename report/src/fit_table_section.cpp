#include <algorithm>
#include <cmath>
#include <sstream>

#include "report_text.hpp"
#include "shellfrag/compare/estimator_json.hpp"
#include "shellfrag/compare/two_sample_json.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

void write_fit(JsonWriter& w, const SampleFit& f) {
  w.begin_object();
  w.key("label").value(f.label);
  w.key("role").value(f.role);
  w.key("unit").value(f.unit);
  w.key("kind").value(kind_name(f.table.kind));
  w.key("n").value(f.n);
  w.key("total_mass").value(f.total_mass);
  w.key("events").value(f.events);
  w.key("resolution_limit").value(f.resolution_limit);
  w.key("mle").begin_object();
  w.key("tau").value(f.table.mle.tau);
  w.key("tau_err").value(f.table.mle.tau_err);
  w.key("tau_low").value(f.table.interval.replicates > 0 ? f.table.interval.tau_low : NAN);
  w.key("tau_high").value(f.table.interval.replicates > 0 ? f.table.interval.tau_high : NAN);
  w.key("bootstrap_replicates").value(f.table.interval.replicates);
  w.key("xmin").value(f.table.mle.xmin);
  w.key("n_tail").value(f.table.mle.n_tail);
  w.key("ks").value(f.table.mle.ks);
  w.key("p_value").value(f.table.gof.replicates > 0 ? f.table.gof.p_value : NAN);
  w.key("gof_replicates").value(f.table.gof.replicates);
  w.end_object();
  w.key("ls_logbin");
  if (f.table.ls) {
    w.begin_object();
    w.key("tau").value(f.table.ls->tau);
    w.key("tau_err").value(f.table.ls->tau_err);
    w.key("xmin").value(f.table.ls->lower_edge);
    w.key("xmax").value(f.table.ls->upper_edge);
    w.key("n_tail").value(f.table.ls->count);
    w.key("bins").value(f.table.ls->bins);
    w.key("intercept").value(f.table.ls->intercept);
    w.end_object();
  } else {
    w.begin_object();
    w.key("error").value(f.table.row("ls_logbin")->error);
    w.end_object();
  }
  // Every estimator's row and the likelihood-ratio tests, as `shellfrag fit --json` writes them.
  w.key("estimators").begin_array();
  for (const EstimatorRow& row : f.table.rows) {
    w.begin_object().key("method").value(row.method);
    write_estimator_row_fields(w, row);
    w.end_object();
  }
  w.end_array();
  w.key("vuong").objects(f.table.vuong, [&](const VuongResult& v) { write_vuong_fields(w, v, f.table.mle.xmin); });
  // Why there are no likelihood-ratio tests (the HTML says it too); null when they ran.
  w.key("vuong_error");
  if (f.table.vuong_error.empty()) {
    w.null();
  } else {
    w.value(f.table.vuong_error);
  }
  w.key("moments");
  if (f.moments) {
    const auto mean = [&](const char* key, const MeanWithError& v) {
      w.key(key).begin_object();
      w.key("mean").value(v.mean);
      w.key("error").value(v.error);
      w.key("events").value(static_cast<std::int64_t>(v.count));
      w.end_object();
    };
    w.begin_object();
    w.key("events").value(static_cast<std::int64_t>(f.moments->events));
    mean("average_mass", f.moments->average_mass);
    mean("largest_fraction", f.moments->largest_fraction);
    mean("second_fraction", f.moments->second_fraction);
    w.end_object();
  } else {
    w.null();
  }
  w.end_object();
}

void write_comparison(JsonWriter& w, const PairComparison& c) {
  w.begin_object();
  w.key("a").value(c.a);
  w.key("b").value(c.b);
  if (!c.result) {
    w.key("error").value(c.error);
    w.end_object();
    return;
  }
  write_two_sample_fields(w, *c.result);
  w.key("common_xmin");
  if (c.common.error_text.empty()) {
    w.begin_object();
    w.key("xmin").value(c.common.xmin);
    w.key("n_tail_a").value(c.common.a.n_tail);
    w.key("n_tail_b").value(c.common.b.n_tail);
    w.key("tau_a").value(c.common.a.tau);
    w.key("tau_a_err").value(c.common.a.tau_err);
    w.key("tau_b").value(c.common.b.tau);
    w.key("tau_b_err").value(c.common.b.tau_err);
    w.key("tau_difference").value(c.common.difference);
    w.key("tau_difference_err").value(c.common.error);
    w.key("tau_difference_low").value(c.common.low);
    w.key("tau_difference_high").value(c.common.high);
    w.end_object();
  } else {
    w.begin_object();
    w.key("error").value(c.common.error_text);
    w.end_object();
  }
  w.key("tau_agree").value(c.tau_agree());
  w.end_object();
}

// A bootstrap p of 0 means below 1 / replicates, not zero.
std::string p_text(const GoodnessOfFit& g) {
  if (g.replicates == 0) return "–";
  if (g.p_value == 0) return "&lt;" + num(1.0 / static_cast<double>(g.replicates), 2);
  return num(g.p_value, 2);
}

// One estimator's row of the table: its numbers, or why the method gave none.
void write_estimator_row(std::ostringstream& h, const std::string& name, const SampleFit& f, const EstimatorRow& row) {
  const std::string method = row.method == "mle" ? "mle (" + std::string(kind_name(f.table.kind)) + ")" : row.method;
  h << "<tr><td class=\"text\">" << name << "</td><td class=\"text\">" << method << "</td><td>" << row.n << "</td>";
  if (!row.error.empty()) {
    h << "<td colspan=\"9\" class=\"text\">no fit: " << html_escape(row.error) << "</td>";
  } else {
    h << "<td>" << row.n_tail << "</td><td>" << num(row.tau, 5) << "</td><td>" << num(row.tau_err, 2) << "</td><td>";
    if (std::isfinite(row.tau_low)) {
      h << "[" << num(row.tau_low) << ", " << num(row.tau_high) << "]";
    } else {
      h << "–";
    }
    h << "</td><td>" << num(row.xmin) << "</td><td>" << num(row.xmax) << "</td><td>" << num(row.m0) << "</td><td>"
      << num(row.ks, 3) << "</td><td>" << (row.method == "mle" ? p_text(f.table.gof) : "–") << "</td>";
  }
  h << "<td class=\"text\">" << html_escape(f.unit) << "</td></tr>\n";
}

// The likelihood-ratio tests of one sample's power law, as one line.
void write_vuong_line(std::ostringstream& h, const SampleFit& f) {
  if (f.table.vuong.empty() && f.table.vuong_error.empty()) return;
  h << "<li>" << html_escape(f.label) << ", above x<sub>min</sub> = " << num(f.table.mle.xmin) << ": ";
  if (!f.table.vuong_error.empty()) h << "not tested: " << html_escape(f.table.vuong_error);
  for (std::size_t k = 0; k < f.table.vuong.size(); ++k) {
    const VuongResult& v = f.table.vuong[k];
    h << (k ? "; " : "") << "against " << v.alternative << " R = " << num(v.log_likelihood_ratio, 3)
      << ", p = " << num(v.p_value, 2) << " (" << (v.favoured == "neither" ? "undecided" : v.favoured + " favoured")
      << ")";
  }
  h << "</li>\n";
}

// The estimators' table (compare's, as `shellfrag fit` prints it) per sample, the failed fits
// first, then the likelihood-ratio tests.
void write_estimator_table(std::ostringstream& h, const FitResults& fits, int pct) {
  h << "<table>\n<tr><th class=\"text\">sample</th><th class=\"text\">method</th><th>n</th><th>n<sub>tail</sub></th>"
       "<th>&tau;</th><th>error</th><th>"
    << pct << "% interval</th><th>x<sub>min</sub></th><th>x<sub>max</sub></th><th>m<sub>0</sub></th><th>KS</th>"
    << "<th>p</th><th class=\"text\">unit</th></tr>\n";
  for (const FailedFit& f : fits.failed) {
    h << "<tr><td class=\"text\">" << html_escape(f.label) << " <span class=\"note\">(" << f.role
      << ")</span></td><td colspan=\"12\" class=\"text\">no fit: " << html_escape(f.error) << "</td></tr>\n";
  }
  for (const SampleFit& f : fits.samples) {
    const std::string name = html_escape(f.label) + " <span class=\"note\">(" + f.role + ")</span>";
    for (const EstimatorRow& row : f.table.rows) write_estimator_row(h, name, f, row);
  }
  h << "</table>\n<p class=\"note\">mle: maximum likelihood above x<sub>min</sub> chosen by the smallest "
       "Kolmogorov-Smirnov distance (Clauset, Shalizi, Newman 2009), exact discrete likelihood for integer masses; "
       "error: analytic; interval: bootstrap percentile over "
    << (fits.samples.empty() ? 0 : fits.samples.front().table.interval.replicates)
    << " replicates (x<sub>min</sub> re-estimated); p: "
    << "goodness of fit by " << (fits.samples.empty() ? 0 : fits.samples.front().table.gof.replicates)
    << " semi-parametric bootstrap replicates (p &lt; 0.1 rules the power law out). mle_bounded: the power law "
       "truncated at the largest mass; mle_cutoff: m<sup>&minus;&tau;</sup> exp(&minus;m/m<sub>0</sub>), both "
       "above the same x<sub>min</sub>. ls_logbin: least-squares line through the log-binned F(m) from "
       "x<sub>min</sub> up; its error is the regression error, not a standard error of &tau;. x<sub>min</sub>, "
       "x<sub>max</sub>, m<sub>0</sub> in the sample's unit.</p>\n";
  if (std::any_of(fits.samples.begin(), fits.samples.end(),
                  [](const SampleFit& f) { return !f.table.vuong.empty(); })) {
    h << "<p>Likelihood-ratio tests of the power law against other tails (Vuong; R &gt; 0 favours the power "
         "law, decided at p &lt; "
      << num(fits.options.significance, 2) << "):</p>\n<ul>\n";
    for (const SampleFit& f : fits.samples) write_vuong_line(h, f);
    h << "</ul>\n";
  }
}

// The paper's moments per sample, averaged over its events.
void write_moment_table(std::ostringstream& h, const FitResults& fits) {
  h << "<table>\n<tr><th "
       "class=\"text\">moments</th><th>M<sub>2</sub>/M<sub>1</sub></th><th>M<sub>max</sub>/M<sub>tot</sub>"
       "</th><th>M<sub>2nd</sub>/M<sub>tot</sub></th><th class=\"text\">unit</th></tr>\n";
  const auto pm = [](const MeanWithError& v) {
    return num(v.mean) + (std::isfinite(v.error) ? " &plusmn; " + num(v.error, 2) : std::string());
  };
  for (const SampleFit& f : fits.samples) {
    h << "<tr><td class=\"text\">" << html_escape(f.label) << "</td>";
    if (f.moments) {
      h << "<td>" << pm(f.moments->average_mass) << "</td><td>" << pm(f.moments->largest_fraction) << "</td><td>"
        << pm(f.moments->second_fraction) << "</td><td class=\"text\">" << html_escape(f.unit) << ", "
        << f.moments->events << (f.moments->events == 1 ? " event" : " events") << "</td></tr>\n";
    } else {
      h << "<td colspan=\"4\" class=\"text\">no per-event tables: moments of a pooled sample left out</td></tr>\n";
    }
  }
  h << "</table>\n<p class=\"note\">Moments per event (each image, each run: M<sub>k</sub> = &sum; m<sup>k</sup> "
       "- M<sub>max</sub><sup>k</sup>), averaged over the events &plusmn; standard error.</p>\n";
}

// The two-sample tests and tau of each pair, from their own and from one common xmin.
void write_comparison_tables(std::ostringstream& h, const FitResults& fits, int pct) {
  h << "<h3>Comparisons</h3>\n<table>\n<tr><th class=\"text\">a</th><th class=\"text\">b</th><th>cut</th>"
       "<th>n<sub>a</sub></th><th>n<sub>b</sub></th><th>KS D</th><th>p</th><th>AD A&sup2;</th><th>p</th>"
       "<th class=\"text\">distributions</th></tr>\n";
  for (const PairComparison& c : fits.comparisons) {
    h << "<tr><td class=\"text\">" << html_escape(c.a) << "</td><td class=\"text\">" << html_escape(c.b) << "</td>";
    if (!c.result) {
      h << "<td colspan=\"8\" class=\"text\">not compared: " << html_escape(c.error) << "</td></tr>\n";
      continue;
    }
    const auto& r = *c.result;
    const bool same = r.ks_p >= 0.05 && r.ad_p >= 0.05;
    h << "<td>" << num(r.cut) << "</td><td>" << r.n_a << "</td><td>" << r.n_b << "</td><td>" << num(r.ks, 3)
      << "</td><td>" << num(r.ks_p, 3) << "</td><td>" << num(r.ad, 4) << "</td><td>" << num(r.ad_p, 3)
      << "</td><td class=\"text " << (same ? "agree\">not told apart" : "disagree\">differ") << "</td></tr>\n";
  }
  h << "</table>\n<table>\n<tr><th class=\"text\">a</th><th class=\"text\">b</th><th>x<sub>min</sub> a, b</th>"
       "<th>&tau;<sub>a</sub></th><th>&tau;<sub>b</sub></th><th>&tau;<sub>a</sub> &minus; &tau;<sub>b</sub></th>"
       "<th>common x<sub>min</sub></th><th>&tau;<sub>a</sub></th><th>&tau;<sub>b</sub></th>"
       "<th>&tau;<sub>a</sub> &minus; &tau;<sub>b</sub></th><th>"
    << pct << "% interval</th><th class=\"text\">&tau;</th></tr>\n";
  for (const PairComparison& c : fits.comparisons) {
    if (!c.result) continue;
    const auto& r = *c.result;
    h << "<tr><td class=\"text\">" << html_escape(c.a) << "</td><td class=\"text\">" << html_escape(c.b) << "</td><td>"
      << num(r.fit_a.xmin, 3) << ", " << num(r.fit_b.xmin, 3) << "</td><td>" << num(r.fit_a.tau) << " &plusmn; "
      << num(r.fit_a.tau_err, 2) << "</td><td>" << num(r.fit_b.tau) << " &plusmn; " << num(r.fit_b.tau_err, 2)
      << "</td><td>" << num(r.tau_difference) << " &plusmn; " << num(r.tau_difference_err, 2) << "</td>";
    if (c.common.error_text.empty()) {
      h << "<td>" << num(c.common.xmin, 3) << "</td><td>" << num(c.common.a.tau) << " &plusmn; "
        << num(c.common.a.tau_err, 2) << "</td><td>" << num(c.common.b.tau) << " &plusmn; "
        << num(c.common.b.tau_err, 2) << "</td><td>" << num(c.common.difference) << " &plusmn; "
        << num(c.common.error, 2) << "</td><td>[" << num(c.common.low) << ", " << num(c.common.high) << "]</td>";
    } else {
      h << "<td colspan=\"5\" class=\"text\">" << html_escape(c.common.error_text) << "</td>";
    }
    h << "<td class=\"text " << (c.tau_agree() ? "agree\">agree" : "disagree\">differ") << "</td></tr>\n";
  }
  h << "</table>\n<p class=\"note\">Masses divided by one shell's mass (an experiment's total over its images) "
       "and compared above the larger of the two normalised resolution limits (cut). KS: two-sample "
       "Kolmogorov-Smirnov, AD: Anderson-Darling (Scholz-Stephens); p-values by "
    << fits.options.permutations
    << " label permutations; &ldquo;not told apart&rdquo; when both p &ge; 0.05. &tau;<sub>a</sub>, "
       "&tau;<sub>b</sub>: maximum likelihood on the compared range, first each from its own x<sub>min</sub> "
       "(scanned above the cut), then both above one common x<sub>min</sub> (the larger of the two, in "
       "m/M<sub>tot</sub>): the ML &tau; of a distribution that is not one power law depends on where the fit "
       "starts, so only the second pair compares like with like. Intervals are normal with the two analytic "
       "errors; &tau; agree when the common-range interval holds 0.</p>\n";
}

}  // namespace

std::optional<ReportSection> fit_table_section(const FitResults& fits) {
  if (fits.samples.empty() && fits.failed.empty()) return std::nullopt;
  const int pct = static_cast<int>(std::lround(fits.options.confidence * 100));
  std::ostringstream h;
  write_estimator_table(h, fits, pct);
  write_moment_table(h, fits);
  if (!fits.comparisons.empty()) write_comparison_tables(h, fits, pct);
  ReportSection section{"fits", "Fits of tau and comparisons", h.str(), nullptr};
  const FitResults copy = fits;
  section.write_numbers = [copy](JsonWriter& w) {
    w.begin_object();
    w.key("confidence").value(copy.options.confidence);
    w.key("fits").begin_array();
    for (const SampleFit& f : copy.samples) write_fit(w, f);
    w.end_array();
    w.key("no_fit").objects(copy.failed, [&](const FailedFit& f) {
      w.key("label").value(f.label);
      w.key("role").value(f.role);
      w.key("error").value(f.error);
    });
    w.key("comparisons").begin_array();
    for (const PairComparison& c : copy.comparisons) write_comparison(w, c);
    w.end_array();
    w.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
