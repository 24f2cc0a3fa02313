#pragma once
// The sections of the experiment-versus-model report (`shellfrag report`), one builder per
// section, each in its own file (src/<name>_section.cpp). Each returns nullopt when its data
// is absent, so a section appears only when there is something to show. The coordinator adds
// further builders (numerics, criticality) beside these; report_document() assembles them.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shellfrag/report/report_inputs.hpp"
#include "shellfrag/report/report_section.hpp"
#include "shellfrag/report/sample_fits.hpp"

namespace shellfrag::report {

// tau of every experiment and model and whether the first experiment and model agree. Also
// the lines `shellfrag report` prints. nullopt without samples.
std::optional<ReportSection> summary_section(const FitResults& fits, std::vector<std::string>* lines = nullptr);

// F(m / M_tot) of every sample on common log bins, log-log with Poisson error bars, the ML
// and least-squares lines over their fit ranges (xmin marked), resolution limits shaded.
std::optional<ReportSection> mass_distribution_section(const FitResults& fits);

// Fit table (tau, error, interval, xmin, xmax, n_tail, p, method) and the pair comparisons.
std::optional<ReportSection> fit_table_section(const FitResults& fits);

// F(m) M^delta against m / M (M = M2/M1 of each run, in kg), only with model runs at two or
// more loads. delta = 1.6 (Wittel et al. 2005, the collapse of their Fig. 9).
std::optional<ReportSection> rescaled_section(const std::vector<ModelInput>& models, const FitResults& fits,
                                              double delta = 1.6);

// Per model run: energies against relative volume change (the paper's Fig. 4), broken springs
// against time, and the crack map (fragments at their initial positions, both hemispheres in
// Lambert's equal-area projection). nullopt without models.
std::optional<ReportSection> diagnostics_section(const std::vector<ModelInput>& models);

// Thumbnails of the scans' QC overlays (`scan --overlay DIR`), found as DIR/NAME.overlay.png
// for every image NAME of every experiment in the folders given; embedded as data: URIs.
// nullopt when no overlay is found.
std::optional<ReportSection> scan_overlays_section(const std::vector<ExperimentInput>& experiments,
                                                   const std::vector<std::string>& overlay_dirs);

// Version, commit, command, seeds, inputs with their SHA-256, run time of each stage.
struct Stage {
  std::string name;
  double seconds = 0;
  std::string note;  // where the figure comes from
};
ReportSection provenance_section(const std::string& command, const FitOptions& options,
                                 const std::vector<InputFile>& inputs,
                                 const std::vector<std::pair<std::string, std::int64_t>>& seeds,
                                 const std::vector<Stage>& stages);

}  // namespace shellfrag::report
