#include <sstream>

#include "report_text.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {

std::optional<ReportSection> summary_section(const FitResults& fits, std::vector<std::string>* lines) {
  if (fits.samples.empty() && fits.failed.empty()) return std::nullopt;
  std::vector<std::string> text;
  std::ostringstream h;
  h << "<ul>\n";
  for (const SampleFit& f : fits.samples) {
    std::string line = f.role + " " + f.label + (f.synthetic ? " (synthetic scans)" : "") +
                       ": tau = " + num(f.table.mle.tau, 4) + " +- " + num(f.table.mle.tau_err, 2);
    if (f.table.interval.replicates > 0) {
      line += " (bootstrap " + num(f.table.interval.tau_low) + " .. " + num(f.table.interval.tau_high) + ")";
    }
    line += ", " + std::to_string(f.table.mle.n_tail) + " of " + std::to_string(f.n) +
            " fragments above xmin = " + num(f.table.mle.xmin) + " " + f.unit;
    text.push_back(line);
    h << "<li>" << html_escape(line) << "</li>\n";
  }
  for (const FailedFit& f : fits.failed) {
    const std::string line = f.role + " " + f.label + ": no fit (" + f.error + ")";
    text.push_back(line);
    h << "<li>" << html_escape(line) << "</li>\n";
  }
  h << "</ul>\n";
  const PairComparison* first = nullptr;
  for (const auto& c : fits.comparisons) {
    if (c.result) {
      first = &c;
      break;
    }
  }
  bool agree = false;
  if (first) {
    const auto& r = *first->result;
    agree = first->tau_agree();
    const CommonRangeTau& t = first->common;
    std::string line = first->a + " vs " + first->b + " (masses above " + num(r.cut) + " of one shell): ";
    if (t.error_text.empty()) {
      line += "above the common xmin " + num(t.xmin) + ": tau " + num(t.a.tau) + " +- " + num(t.a.tau_err, 2) + " vs " +
              num(t.b.tau) + " +- " + num(t.b.tau_err, 2) + ", difference " + num(t.difference) + " +- " +
              num(t.error, 2) + " (" + std::to_string(static_cast<int>(fits.options.confidence * 100)) +
              "% interval [" + num(t.low) + ", " + num(t.high) + "]) -> " + (agree ? "tau agree" : "tau differ");
    } else {
      line += "no common-range fit (" + t.error_text + ")";
    }
    line += "; each from its own xmin (" + num(r.fit_a.xmin) + ", " + num(r.fit_b.xmin) + "): " + num(r.fit_a.tau) +
            " vs " + num(r.fit_b.tau) + "; KS p = " + num(r.ks_p, 3) + ", AD p = " + num(r.ad_p, 3) + " (" +
            (r.ks_p >= 0.05 && r.ad_p >= 0.05 ? "same distribution not rejected at 5%" : "distributions differ at 5%") +
            ")";
    text.push_back(line);
    h << "<p><span class=\"" << (agree ? "agree" : "disagree") << "\">" << (agree ? "Agree" : "Differ")
      << "</span>: " << html_escape(line) << "</p>\n";
  }
  if (lines) *lines = text;
  ReportSection section{"summary", "Summary", h.str(), nullptr};
  const std::vector<std::string> copy = text;
  section.write_numbers = [copy, agree, has = first != nullptr](JsonWriter& w) {
    w.begin_object();
    w.key("lines").begin_array();
    for (const auto& l : copy) w.value(l);
    w.end_array();
    w.key("tau_agree");
    if (has) {
      w.value(agree);
    } else {
      w.null();
    }
    w.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
