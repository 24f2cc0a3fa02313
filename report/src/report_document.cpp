#include "shellfrag/report/report_document.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/output_files.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {
namespace {

constexpr const char* style = R"(
body { font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: #222; max-width: 1040px;
       margin: 1.5em auto; padding: 0 1em; line-height: 1.45; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.3em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
p.subtitle { color: #555; margin-top: 0; }
nav ol { columns: 2; }
table { border-collapse: collapse; margin: 0.8em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: right; }
th { background: #f2f2f2; }
td.text, th.text { text-align: left; }
code, pre { font-family: "DejaVu Sans Mono", monospace; font-size: 0.85em; }
pre { background: #f7f7f7; padding: 0.5em; overflow-x: auto; white-space: pre-wrap; word-break: break-all; }
figure { margin: 1em 0; }
figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 0.9em; color: #444; }
.thumbs { display: flex; flex-wrap: wrap; gap: 1em; }
.thumbs figure { margin: 0; max-width: 320px; }
.thumbs img { max-width: 100%; border: 1px solid #ccc; }
.agree { color: #1a7f37; font-weight: bold; }
.disagree { color: #b3261e; font-weight: bold; }
.note { color: #555; font-size: 0.9em; }
)";

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  for (const char c : id) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_')) return false;
  }
  return true;
}

}  // namespace

ReportDocument report_document(const ReportHeader& header, const std::vector<ReportSection>& sections) {
  std::set<std::string> ids;
  for (const auto& s : sections) {
    if (!valid_id(s.id)) throw std::invalid_argument("report section id '" + s.id + "' is not [a-z0-9_-]+");
    if (!ids.insert(s.id).second) throw std::invalid_argument("report section id '" + s.id + "' used twice");
  }
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<meta name=\"generator\" content=\"" << html_escape(header.written_by) << "\">\n"
       << "<title>" << html_escape(header.title) << "</title>\n<style>" << style << "</style>\n</head>\n<body>\n"
       << "<header>\n<h1>" << html_escape(header.title) << "</h1>\n";
  if (!header.subtitle.empty()) html << "<p class=\"subtitle\">" << html_escape(header.subtitle) << "</p>\n";
  html << "</header>\n<nav>\n<ol>\n";
  for (const auto& s : sections) {
    html << "<li><a href=\"#" << s.id << "\">" << html_escape(s.title) << "</a></li>\n";
  }
  html << "</ol>\n</nav>\n";
  for (const auto& s : sections) {
    html << "<section id=\"" << s.id << "\">\n<h2>" << html_escape(s.title) << "</h2>\n" << s.html << "\n</section>\n";
  }
  html << "<footer class=\"note\"><p>" << html_escape(header.written_by)
       << "; every number shown is in report.json beside this page.</p></footer>\n</body>\n</html>\n";

  std::ostringstream json;
  JsonWriter w(json);
  w.begin_object();
  w.key("title").value(header.title);
  w.key("written_by").value(header.written_by);
  w.key("command").value(header.command);
  w.key("sections").begin_array();
  for (const auto& s : sections) w.value(s.id);
  w.end_array();
  w.key("numbers").begin_object();
  for (const auto& s : sections) {
    w.key(s.id);
    if (s.write_numbers) {
      s.write_numbers(w);
    } else {
      w.null();
    }
  }
  w.end_object();
  w.end_object();
  json << '\n';
  if (!w.complete()) throw std::logic_error("report.json: a section wrote an incomplete value");
  return {html.str(), json.str()};
}

void write_report(const std::filesystem::path& dir, const ReportDocument& document) {
  OutputFiles files(dir);
  files.add("report.html", document.html);
  files.add("report.json", document.json);
  files.commit();
}

}  // namespace shellfrag::report
