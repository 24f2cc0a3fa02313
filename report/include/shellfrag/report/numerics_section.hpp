#pragma once
// The numerics section of report.html, from the numerics.json that `shellfrag numerics`
// writes (sim/work_precision.hpp): per scene the work-precision plot (error against the wall
// time of the time loop, log-log, one curve per integrator and observable, the seed spread
// as the noise floor), the measured convergence orders and the stability table (omega_max
// and its Gershgorin bound against the observed blow-up step of each integrator).
#include <optional>
#include <string_view>

#include "shellfrag/core/json_value.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"
#include "shellfrag/report/report_section.hpp"

namespace shellfrag::report {

// The work-precision figure of one scene (an element of numerics.json's "scenes", its
// "study" object); nullopt when the study has no completed ladder point (--stability-only).
std::optional<GnuplotFigure> work_precision_figure(const JsonValue& study);

// The section (id "numerics") for a whole numerics.json document; `source` names it in
// errors (InputError for a document of another kind or with missing fields).
ReportSection numerics_section(const JsonValue& numerics, std::string_view source);

}  // namespace shellfrag::report
