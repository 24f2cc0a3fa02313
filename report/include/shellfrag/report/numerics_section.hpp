#pragma once
// The numerics section of report.html, from the record of `shellfrag numerics`
// (sim/numerics_record.hpp; sim/work_precision.hpp): per scene the work-precision plot (error against the wall
// time of the time loop, log-log, one curve per integrator and observable, the seed spread
// as the noise floor), the measured convergence orders and the stability table (omega_max
// and its Gershgorin bound against the observed blow-up step of each integrator).
#include <optional>

#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/report_section.hpp"
#include "shellfrag/sim/numerics_record.hpp"
#include "shellfrag/sim/work_precision.hpp"

namespace shellfrag::report {

// The work-precision figure of one scene's study; nullopt when the study has no completed
// ladder point (--stability-only).
std::optional<GnuplotFigure> work_precision_figure(const sim::WorkPrecisionStudy& study);

// The section (id "numerics") for a whole numerics record.
ReportSection numerics_section(const sim::NumericsRecord& numerics);

}  // namespace shellfrag::report
