#include "shellfrag/report/criticality_files.hpp"

#include "shellfrag/core/output_files.hpp"
#include "shellfrag/report/criticality_section.hpp"
#include "shellfrag/report/gnuplot_figure.hpp"

namespace shellfrag::report {

CriticalityFiles write_criticality_files(const std::filesystem::path& dir, const sweep::SweepResults& results,
                                         const sweep::CriticalityAnalysis& analysis,
                                         const sweep::CriticalityOptions& options,
                                         const sweep::CriticalityRecordSource& source, bool plots) {
  CriticalityFiles written;
  OutputFiles outputs(dir);
  outputs.add("criticality.json", sweep::criticality_json(results, analysis, options, source));
  outputs.add("criticality-controls.csv", sweep::criticality_controls_csv(analysis, source.command));
  outputs.add("criticality-collapse.csv", sweep::criticality_collapse_csv(analysis, source.command));
  if (plots && gnuplot_available()) {
    const sweep::CriticalityRecord record = sweep::criticality_record(results, analysis, options, source.folder);
    for (const auto& f : criticality_figures(record)) {
      outputs.add("criticality-" + f.stem + ".svg", svg_file_text(f.figure));
      ++written.figures;
    }
  } else if (plots) {
    written.figure_note = "note: gnuplot not found (Debian: gnuplot-nox): no figures drawn\n";
  }
  outputs.commit();
  return written;
}

}  // namespace shellfrag::report
