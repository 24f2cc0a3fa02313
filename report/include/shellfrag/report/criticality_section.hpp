#pragma once
// The criticality section of the report, from the record of `shellfrag criticality DIR`
// (criticality.json read through sweep::read_criticality_record, or the analysis just made): the analogues of Figs.
// 7-14 of Wittel et al. (PRE 71, 016108, 2005) drawn by gnuplot, and the table of the critical point and exponents
// beside the paper's values.
//
// Figures (criticality_figures, in this order, each with a file-name stem):
//   order-parameter   <Mmax/Mtot> and <M2nd/Mtot> against the control value (Figs. 7, 10)
//   average-mass      <M2/M1>/Mtot against the control value (Fig. 11)
//   fragments         the mean fragment count against the control value
//   largest-loglog    <Mmax/Mtot> against |X0 - Xc| with the fitted lines (alpha, beta; Fig. 12)
//   mass-loglog       <M2/M1>/Mtot against |X0 - Xc| with the lines (gamma; Fig. 13)
//   straightness      residual of the lines against the trial Xc (the paper's method)
//   collapse          F(m) M^delta against m/M above the critical point (Figs. 9, 14)
#include <string>
#include <vector>

#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/report_section.hpp"
#include "shellfrag/sweep/criticality_json.hpp"

namespace shellfrag::report {

struct NamedFigure {
  std::string stem;  // "order-parameter", ... (criticality-<stem>.svg)
  GnuplotFigure figure;
};

std::vector<NamedFigure> criticality_figures(const sweep::CriticalityRecord& criticality);

// id "criticality"; html = summary paragraph, results table, the figures inline.
ReportSection criticality_section(const sweep::CriticalityRecord& criticality);

// Each realization's drop, "0.92 &plusmn; 0.03" (HTML), and the seeds it is the mean over; ""
// and 0 when the record has none (older files) or no seed had two loads within the criterion's step.
struct RealizationDropText {
  std::string value;
  double seeds = 0.0;
};
RealizationDropText realization_drop_text(const sweep::CriticalityRecord& criticality);

}  // namespace shellfrag::report
