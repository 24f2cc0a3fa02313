// shellfrag report --experiment EXP.h5... --model RUN.h5... -o DIR: experiments beside matched
// simulations in one self-contained page, DIR/report.html (plots inline as SVG drawn by
// gnuplot, images as data: URIs, nothing fetched when it is opened) and DIR/report.json with
// every number shown. Sections appear only when their data exists
// (report/experiment_model_sections.hpp); report_document() assembles them.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "number_checks.hpp"
#include "shellfrag/report/report_assembly.hpp"
#include "shellfrag/report/report_document.hpp"
#include "shellfrag/report/report_request_check.hpp"

namespace shellfrag::app {
namespace {

using namespace shellfrag::report;

struct ReportOptions {
  ReportRequest request;            // the inputs, title and fit options as given
  std::vector<std::string> stages;  // --stage NAME=SECONDS
  std::string output;
};

void run_report(const ReportOptions& o) {
  ReportRequest request = o.request;
  check_report_request(request, o.output);
  for (const auto& s : o.stages) request.stages.push_back(parse_stage(s));
  request.command = command_line();
  const AssembledReport assembled = assemble_report(request);
  write_report(o.output, assembled.document);
  const std::filesystem::path dir(o.output);
  std::cout << "wrote " << (dir / "report.html").string() << " and " << (dir / "report.json").string() << " ("
            << assembled.sections << " sections)\n";
  for (const auto& line : assembled.summary) std::cout << line << '\n';
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  o->request.title = "Fragmentation of shells: experiment and model";
  CLI::App* sub =
      app.add_subcommand("report", "Write a self-contained HTML report (and JSON) of experiments beside model runs");
  CLI::Option* experiment = sub->add_option("--experiment", o->request.experiments,
                                            "Experiment files of shellfrag scan, or any mass samples (one or more)");
  CLI::Option* model = sub->add_option("--model", o->request.models, "Run files of shellfrag simulate (one or more)");
  // `--experiment a.h5 b.h5 --model c.h5`: these two take every file up to the next option
  // (main.cpp limits repeatable options to one value each after the commands are added, so
  // this is set when the subcommand starts parsing; report has no positional argument to lose).
  sub->preparse_callback([experiment, model](std::size_t) {
    experiment->allow_extra_args(true);
    model->allow_extra_args(true);
  });
  sub->add_option("-o,--output", o->output, "Folder for report.html and report.json")->required();
  sub->add_option("--numerics", o->request.numerics,
                  "numerics.json of shellfrag numerics: work-precision section (repeatable)");
  sub->add_option("--criticality", o->request.criticality,
                  "criticality.json of shellfrag criticality: critical point and exponents section (repeatable); "
                  "with one of an impact and one of a pressure sweep also the 'Reproducing the paper' table");
  sub->add_option("--match", o->request.matches,
                  "match.json of shellfrag match: matched load, objective and F(m) section (repeatable)");
  sub->add_option("--overlays", o->request.overlays,
                  "Folder of scan --overlay images to show as thumbnails (repeatable)");
  sub->add_option("--title", o->request.title, "Title of the report");
  sub->add_option("--bootstrap", o->request.fit.bootstrap,
                  "Bootstrap replicates of the tau interval (default 200; 0: none)");
  sub->add_option("--gof", o->request.fit.gof, "Goodness-of-fit replicates (default 200, as fit; 0: none)");
  sub->add_option("--permutations", o->request.fit.permutations, "Permutations of the two-sample tests (default 999)")
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--bins-per-decade", o->request.fit.bins_per_decade, "Log bins per decade (default 5)")
      ->check(finite_in(0.5, 100.0));
  sub->add_option("--seed", o->request.fit.seed, "Seed of every resampling (default 1)")->check(seed_value());
  sub->add_option("--threads", o->request.fit.threads,
                  "Threads of the resampling (default: all cores; results do not depend on it)");
  sub->add_option("--delta", o->request.delta,
                  "Exponent delta of the rescaled plot F(m) M^delta (default 1.6, the paper's)");
  sub->add_option("--stage", o->stages, "Run time of an earlier stage NAME=SECONDS to list (repeatable)");
  sub->callback([o] { run_report(*o); });
}

}  // namespace shellfrag::app
