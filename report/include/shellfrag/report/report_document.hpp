#pragma once
// report.html and report.json assembled from sections (report_section.hpp), in the order
// given: whoever has the data builds a section (this module's fits and diagnostics, the
// numerics and criticality studies), the document only strings them together. A section
// nobody built is simply not in the vector.
//
// report.html is self-contained: the style is inline, every plot is inline SVG, every image a
// data: URI; nothing is fetched when it is opened (no script, no external CSS or fonts).
// report.json is one object:
//   { "title", "written_by", "command", "sections": [ids in order],
//     "numbers": { id: the value the section's write_numbers wrote, ... } }
#include <filesystem>
#include <string>
#include <vector>

#include "shellfrag/report/report_section.hpp"

namespace shellfrag::report {

struct ReportHeader {
  std::string title;
  std::string subtitle;    // one line under the title (escaped)
  std::string written_by;  // version stamp
  std::string command;     // the command line that made the report
};

struct ReportDocument {
  std::string html;
  std::string json;
};

// std::invalid_argument for a section id that is empty, not [a-z0-9_-]+, or used twice.
ReportDocument report_document(const ReportHeader& header, const std::vector<ReportSection>& sections);

// Writes DIR/report.html and DIR/report.json, each through a temporary name, and renames both
// only when both are written: an error leaves neither (and removes DIR if it created it).
void write_report(const std::filesystem::path& dir, const ReportDocument& document);

}  // namespace shellfrag::report
