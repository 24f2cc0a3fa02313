#pragma once
// The files of `shellfrag criticality` in one folder: criticality.json, its two CSV tables
// (sweep/criticality_json.hpp) and the report section's figures as SVG, renamed into place
// together at the end, all or none (a full disk once left criticality.json without its tables).
#include <cstddef>
#include <filesystem>
#include <string>

#include "shellfrag/sweep/criticality_analysis.hpp"
#include "shellfrag/sweep/criticality_json.hpp"
#include "shellfrag/sweep/sweep_results.hpp"

namespace shellfrag::report {

struct CriticalityFiles {
  std::size_t figures = 0;  // criticality-*.svg written
  std::string figure_note;  // a line to print when figures were asked for but gnuplot is missing
};

// `plots`: draw the figures (with gnuplot, when it is installed).
CriticalityFiles write_criticality_files(const std::filesystem::path& dir, const sweep::SweepResults& results,
                                         const sweep::CriticalityAnalysis& analysis,
                                         const sweep::CriticalityOptions& options,
                                         const sweep::CriticalityRecordSource& source, bool plots);

}  // namespace shellfrag::report
