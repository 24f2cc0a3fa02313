#pragma once
// "Reproducing the paper": one table of the values Wittel et al. report (PRE 71, 016108, 2005:
// transition kinds, alpha, beta, gamma, delta, tau of Figs. 7-14) beside ours, from the
// criticality records of an impact sweep and of a pressure sweep, with each difference in units
// of the combined standard error. Built by `shellfrag report` when it is given criticality
// files of both loadings (the first of each).
#include <string>

#include "shellfrag/report/report_section.hpp"
#include "shellfrag/sweep/criticality_json.hpp"

namespace shellfrag::report {

// One row: a quantity of the paper and ours (NaN where not measured; error NaN when unknown).
struct PaperRow {
  std::string quantity;  // "alpha (impact)", ...
  double paper = 0.0, paper_error = 0.0;
  double ours = 0.0, ours_error = 0.0;
  [[nodiscard]] double sigmas() const;  // (ours - paper) / sqrt(ours_error^2 + paper_error^2)
};

// Rows in the paper's order: transition kinds are text rows of the section, not PaperRows.
std::vector<PaperRow> paper_rows(const sweep::CriticalityRecord& impact, const sweep::CriticalityRecord& pressure);

// id "paper"; InputError naming the file when a record is not of its loading.
ReportSection paper_section(const sweep::CriticalityRecord& impact, const std::string& impact_source,
                            const sweep::CriticalityRecord& pressure, const std::string& pressure_source);

}  // namespace shellfrag::report
