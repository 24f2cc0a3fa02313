#pragma once
// One section of report.html and its numbers in report.json. Whoever has the data builds the
// section (fits, diagnostics, numerics, criticality); the report only assembles them, in order,
// and leaves out a section nobody built.
#include <functional>
#include <string>

#include "shellfrag/core/json_writer.hpp"

namespace shellfrag::report {

struct ReportSection {
  std::string id;     // HTML anchor and report.json key: lower case, digits, '-' or '_'
  std::string title;  // heading text (plain text; escaped when written)
  std::string html;   // body markup: paragraphs, tables, inline SVG from render_svg
  // Writes every number the section shows as ONE JSON value (usually an object) into the
  // report's JSON, under key `id`.
  std::function<void(JsonWriter&)> write_numbers;
};

}  // namespace shellfrag::report
