#include <sstream>

#include "report_text.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/html.hpp"

namespace shellfrag::report {

ReportSection provenance_section(const std::string& command, const FitOptions& options,
                                 const std::vector<InputFile>& inputs,
                                 const std::vector<std::pair<std::string, std::int64_t>>& seeds,
                                 const std::vector<Stage>& stages) {
  std::ostringstream h;
  h << "<p>" << html_escape(written_by()) << " (version " << html_escape(std::string(version())) << ", commit "
    << html_escape(std::string(git_commit())) << ").</p>\n<p>Command:</p>\n<pre>" << html_escape(command) << "</pre>\n";
  h << "<p>Seed of the report's resampling: " << options.seed << " (" << options.bootstrap << " bootstrap, "
    << options.gof << " goodness-of-fit replicates, " << options.permutations << " permutations).</p>\n";
  h << "<h3>Inputs</h3>\n<table>\n<tr><th class=\"text\">role</th><th class=\"text\">file</th><th>bytes</th>"
       "<th class=\"text\">SHA-256</th><th class=\"text\">written by</th></tr>\n";
  for (const InputFile& f : inputs) {
    h << "<tr><td class=\"text\">" << f.role << "</td><td class=\"text\">" << html_escape(f.path) << "</td><td>"
      << f.bytes << "</td><td class=\"text\"><code>" << f.sha256 << "</code></td><td class=\"text\">"
      << html_escape(f.written_by.empty() ? "(another tool)" : f.written_by) << "</td></tr>\n";
  }
  h << "</table>\n";
  bool any_command = false;
  for (const InputFile& f : inputs) any_command = any_command || !f.command.empty();
  if (any_command) {
    h << "<p>Commands that wrote the inputs:</p>\n<pre>";
    for (const InputFile& f : inputs) {
      if (!f.command.empty()) h << html_escape(f.command) << '\n';
    }
    h << "</pre>\n";
  }
  if (!seeds.empty()) {
    h << "<p>Seeds of the inputs: ";
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      h << (i ? ", " : "") << html_escape(seeds[i].first) << " " << seeds[i].second;
    }
    h << ".</p>\n";
  }
  h << "<h3>Run time of each stage</h3>\n<table>\n<tr><th class=\"text\">stage</th><th>seconds</th>"
       "<th class=\"text\">source</th></tr>\n";
  for (const Stage& s : stages) {
    h << "<tr><td class=\"text\">" << html_escape(s.name) << "</td><td>" << num(s.seconds, 3)
      << "</td><td class=\"text\">" << html_escape(s.note) << "</td></tr>\n";
  }
  h << "</table>\n";
  ReportSection section{"provenance", "Provenance", h.str(), nullptr};
  section.write_numbers = [command, options, inputs, seeds, stages](JsonWriter& w) {
    w.begin_object();
    w.key("written_by").value(written_by());
    w.key("version").value(version());
    w.key("commit").value(git_commit());
    w.key("command").value(command);
    w.key("seed").value(static_cast<std::int64_t>(options.seed));
    w.key("bootstrap").value(options.bootstrap);
    w.key("gof").value(options.gof);
    w.key("permutations").value(options.permutations);
    w.key("inputs").objects(inputs, [&](const InputFile& f) {
      w.key("role").value(f.role);
      w.key("path").value(f.path);
      w.key("bytes").value(static_cast<std::int64_t>(f.bytes));
      w.key("sha256").value(f.sha256);
      w.key("written_by").value(f.written_by);
      w.key("command").value(f.command);
    });
    w.key("seeds").begin_object();
    for (const auto& [name, seed] : seeds) w.key(name).value(seed);
    w.end_object();
    w.key("stages").objects(stages, [&](const Stage& s) {
      w.key("name").value(s.name);
      w.key("seconds").value(s.seconds);
      w.key("source").value(s.note);
    });
    w.end_object();
  };
  return section;
}

}  // namespace shellfrag::report
