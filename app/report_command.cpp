// shellfrag report --experiment EXP.h5... --model RUN.h5... -o DIR: experiments beside matched
// simulations in one self-contained page, DIR/report.html (plots inline as SVG drawn by
// gnuplot, images as data: URIs, nothing fetched when it is opened) and DIR/report.json with
// every number shown. Sections appear only when their data exists
// (report/experiment_model_sections.hpp); report_document() assembles them.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/report/criticality_section.hpp"
#include "shellfrag/report/experiment_model_sections.hpp"
#include "shellfrag/report/match_section.hpp"
#include "shellfrag/report/numerics_section.hpp"
#include "shellfrag/report/paper_section.hpp"
#include "shellfrag/report/report_document.hpp"
#include "shellfrag/report/report_inputs.hpp"
#include "shellfrag/report/sample_fits.hpp"

namespace shellfrag::app {
namespace {

using namespace shellfrag::report;

struct ReportOptions {
  std::vector<std::string> experiments, models, overlays, stages;
  std::vector<std::string> numerics, criticality;  // numerics.json / criticality.json files
  std::vector<std::string> matches;                // match.json files
  std::string output, title = "Fragmentation of shells: experiment and model";
  report::FitOptions fit;
  double delta = 1.6;
};

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// "scan=1.25" -> {"scan", 1.25}
Stage parse_stage(const std::string& text) {
  const auto eq = text.find('=');
  std::size_t used = 0;
  double seconds = -1;
  if (eq != std::string::npos && eq > 0) {
    try {
      seconds = std::stod(text.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
  }
  if (eq == std::string::npos || eq == 0 || used == 0 || used != text.size() - eq - 1 || !(seconds >= 0)) {
    throw UsageError("--stage '" + text + "': expected NAME=SECONDS with SECONDS >= 0");
  }
  return {text.substr(0, eq), seconds, "given on the command line (--stage)"};
}

void run_report(const ReportOptions& o) {
  if (o.experiments.empty() && o.models.empty() && o.numerics.empty() && o.criticality.empty() && o.matches.empty()) {
    throw UsageError("report: give at least one --experiment, --model, --numerics, --criticality or --match file");
  }
  require_output_folder(o.output);
  // The rescaled plot's exponent: finite and in (0, 5] (the paper's delta is about 1.6).
  if (!(std::isfinite(o.delta) && o.delta > 0 && o.delta <= 5)) {
    throw UsageError("--delta " + shortest_decimal(o.delta) + ": out of range, allowed (0, 5]");
  }
  for (const auto& dir : o.overlays) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw InputError("--overlays " + dir + ": no such folder");
  }
  std::vector<Stage> stages;
  for (const auto& s : o.stages) stages.push_back(parse_stage(s));
  const auto t_total = std::chrono::steady_clock::now();

  auto t0 = std::chrono::steady_clock::now();
  std::vector<ExperimentInput> experiments;
  std::vector<ModelInput> models;
  for (const auto& path : o.experiments) experiments.push_back(read_experiment(path));
  for (const auto& path : o.models) models.push_back(read_model(path));
  std::vector<JsonInput> numerics, criticality;
  for (const auto& path : o.numerics) numerics.push_back(read_json_input(path, "numerics"));
  for (const auto& path : o.criticality) criticality.push_back(read_json_input(path, "criticality"));
  std::vector<std::pair<JsonInput, match::MatchRecord>> matches;
  for (const auto& path : o.matches) matches.emplace_back(read_json_input(path, "match"), match::read_match_json(path));
  stages.push_back({"read inputs", since(t0), "this report"});

  std::vector<LabelledSample> samples;
  std::vector<InputFile> inputs;
  std::vector<std::pair<std::string, std::int64_t>> seeds;
  for (const auto& e : experiments) {
    LabelledSample s{e.label,     "experiment", e.sample, std::max<std::size_t>(1, e.images.size()),
                     e.synthetic, e.file.path,  {}};
    // Per-image tables give per-event moments; a pooled file of several images without them has none.
    if (std::all_of(e.images.begin(), e.images.end(), [](const auto& i) { return i.total_px > 0; })) {
      for (const auto& i : e.images) s.per_event.emplace_back(i.masses, i.total_px);
    }
    if (e.images.empty()) s.per_event.emplace_back(e.sample.masses, e.sample.total_mass);
    samples.push_back(std::move(s));
    inputs.push_back(e.file);
  }
  for (const auto& m : models) {
    samples.push_back({m.label, "model", m.sample, 1, false, m.file.path, {{m.sample.masses, m.sample.total_mass}}});
    inputs.push_back(m.file);
    seeds.emplace_back(m.label, m.seed);
    stages.push_back({"simulate " + m.label, m.wall_time_s, m.file.path + ": /run/@wall_time_s"});
  }
  const FitResults fits = fit_samples(samples, o.fit);
  stages.push_back({"fits (ML, bootstrap, goodness of fit, LS)", fits.fit_seconds, "this report"});
  stages.push_back({"comparisons (KS, AD permutations, tau difference)", fits.comparison_seconds, "this report"});

  t0 = std::chrono::steady_clock::now();
  std::vector<std::string> summary;
  std::vector<ReportSection> sections;
  const auto add = [&](std::optional<ReportSection> s) {
    if (s) sections.push_back(std::move(*s));
  };
  add(summary_section(fits, &summary));
  add(mass_distribution_section(fits));
  add(fit_table_section(fits));
  add(rescaled_section(models, fits, o.delta));
  add(diagnostics_section(models));
  add(scan_overlays_section(experiments, o.overlays));
  for (std::size_t k = 0; k < matches.size(); ++k) {
    ReportSection s = match_section(matches[k].second, o.fit.bins_per_decade);
    if (matches.size() > 1) {
      s.id += "-" + std::to_string(k + 1);
      s.title += " (" + matches[k].first.file.path + ")";
    }
    sections.push_back(std::move(s));
    inputs.push_back(matches[k].first.file);
  }
  // The studies: one section per file; ids numbered when a kind appears more than once.
  const auto add_study = [&](const std::vector<JsonInput>& files, auto build) {
    for (std::size_t k = 0; k < files.size(); ++k) {
      ReportSection s = build(k);
      if (files.size() > 1) {
        s.id += "-" + std::to_string(k + 1);
        s.title += " (" + files[k].file.path + ")";
      }
      sections.push_back(std::move(s));
      inputs.push_back(files[k].file);
    }
  };
  add_study(numerics, [&](std::size_t k) {
    return numerics_section(sim::read_numerics_record(numerics[k].document, numerics[k].file.path));
  });
  std::vector<sweep::CriticalityRecord> records;
  for (const auto& c : criticality) records.push_back(sweep::read_criticality_record(c.document, c.file.path));
  add_study(criticality, [&](std::size_t k) { return criticality_section(records[k]); });
  // With an impact and a pressure study: the paper's numbers beside ours (the first of each).
  const auto first_of = [&](sim::Loading loading) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < records.size(); ++k) {
      if (records[k].loading == loading) return k;
    }
    return std::nullopt;
  };
  if (const auto impact = first_of(sim::Loading::impact), pressure = first_of(sim::Loading::pressure);
      impact && pressure) {
    sections.push_back(paper_section(records[*impact], criticality[*impact].file.path, records[*pressure],
                                     criticality[*pressure].file.path));
  }
  stages.push_back({"figures and sections (gnuplot)", since(t0), "this report"});
  stages.push_back({"report total", since(t_total), "this report, before writing"});
  sections.push_back(provenance_section(command_line(), o.fit, inputs, seeds, stages));

  ReportHeader header{o.title,
                      std::to_string(experiments.size()) + " experiment(s), " + std::to_string(models.size()) +
                          " model run(s); " + written_by(),
                      written_by(), command_line()};
  write_report(o.output, report_document(header, sections));
  const std::filesystem::path dir(o.output);
  std::cout << "wrote " << (dir / "report.html").string() << " and " << (dir / "report.json").string() << " ("
            << sections.size() << " sections)\n";
  for (const auto& line : summary) std::cout << line << '\n';
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub =
      app.add_subcommand("report", "Write a self-contained HTML report (and JSON) of experiments beside model runs");
  CLI::Option* experiment = sub->add_option("--experiment", o->experiments,
                                            "Experiment files of shellfrag scan, or any mass samples (one or more)");
  CLI::Option* model = sub->add_option("--model", o->models, "Run files of shellfrag simulate (one or more)");
  // `--experiment a.h5 b.h5 --model c.h5`: these two take every file up to the next option
  // (main.cpp limits repeatable options to one value each after the commands are added, so
  // this is set when the subcommand starts parsing; report has no positional argument to lose).
  sub->preparse_callback([experiment, model](std::size_t) {
    experiment->allow_extra_args(true);
    model->allow_extra_args(true);
  });
  sub->add_option("-o,--output", o->output, "Folder for report.html and report.json")->required();
  sub->add_option("--numerics", o->numerics,
                  "numerics.json of shellfrag numerics: work-precision section (repeatable)");
  sub->add_option("--criticality", o->criticality,
                  "criticality.json of shellfrag criticality: critical point and exponents section (repeatable); "
                  "with one of an impact and one of a pressure sweep also the 'Reproducing the paper' table");
  sub->add_option("--match", o->matches,
                  "match.json of shellfrag match: matched load, objective and F(m) section (repeatable)");
  sub->add_option("--overlays", o->overlays, "Folder of scan --overlay images to show as thumbnails (repeatable)");
  sub->add_option("--title", o->title, "Title of the report");
  sub->add_option("--bootstrap", o->fit.bootstrap, "Bootstrap replicates of the tau interval (default 200; 0: none)");
  sub->add_option("--gof", o->fit.gof, "Goodness-of-fit replicates (default 200, as fit; 0: none)");
  sub->add_option("--permutations", o->fit.permutations, "Permutations of the two-sample tests (default 999)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--bins-per-decade", o->fit.bins_per_decade, "Log bins per decade (default 5)")
      ->check(finite_in(0.5, 100.0));
  sub->add_option("--seed", o->fit.seed, "Seed of every resampling (default 1)")->check(seed_value());
  sub->add_option("--threads", o->fit.threads,
                  "Threads of the resampling (default: all cores; results do not depend on it)");
  sub->add_option("--delta", o->delta, "Exponent delta of the rescaled plot F(m) M^delta (default 1.6, the paper's)");
  sub->add_option("--stage", o->stages, "Run time of an earlier stage NAME=SECONDS to list (repeatable)");
  sub->callback([o] { run_report(*o); });
}

}  // namespace shellfrag::app
