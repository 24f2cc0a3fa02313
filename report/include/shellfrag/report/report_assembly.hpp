#pragma once
// The whole of `shellfrag report` between its options and its files: read every input, fit
// the samples, build each section that has data (in the order the page shows them), time the
// stages and assemble report.html and report.json (report_document.hpp).
#include <cstddef>
#include <string>
#include <vector>

#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/report_document.hpp"
#include "shellfrag/report/sample_fits.hpp"

namespace shellfrag::report {

struct ReportRequest {
  std::vector<std::string> experiments;  // experiment files of scan, or any mass samples
  std::vector<std::string> models;       // run files of simulate
  std::vector<std::string> numerics;     // numerics.json files
  std::vector<std::string> criticality;  // criticality.json files
  std::vector<std::string> matches;      // match.json files
  std::vector<std::string> overlays;     // folders of scan --overlay images (existing)
  std::string title;
  FitOptions fit;
  double delta = 1.6;         // exponent of the rescaled plot F(m) M^delta
  std::vector<Stage> stages;  // earlier stages' run times to list in the provenance
  std::string command;        // the command line, stored in both files
};

struct AssembledReport {
  ReportDocument document;
  std::size_t sections = 0;
  std::vector<std::string> summary;  // the summary section's lines, for the terminal
};

// Throws InputError naming the file for a missing, empty or invalid input.
AssembledReport assemble_report(const ReportRequest& request);

}  // namespace shellfrag::report
