#include "shellfrag/report/report_assembly.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>

#include "shellfrag/core/version.hpp"
#include "shellfrag/report/criticality_section.hpp"
#include "shellfrag/report/match_section.hpp"
#include "shellfrag/report/numerics_section.hpp"
#include "shellfrag/report/paper_section.hpp"
#include "shellfrag/report/report_inputs.hpp"

namespace shellfrag::report {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Inputs {
  std::vector<ExperimentInput> experiments;
  std::vector<ModelInput> models;
  std::vector<JsonInput> numerics, criticality;
  std::vector<std::pair<JsonInput, match::MatchRecord>> matches;
};

Inputs read_inputs(const ReportRequest& request) {
  Inputs in;
  for (const auto& path : request.experiments) in.experiments.push_back(read_experiment(path));
  for (const auto& path : request.models) in.models.push_back(read_model(path));
  for (const auto& path : request.numerics) in.numerics.push_back(read_json_input(path, "numerics"));
  for (const auto& path : request.criticality) in.criticality.push_back(read_json_input(path, "criticality"));
  for (const auto& path : request.matches) {
    in.matches.emplace_back(read_json_input(path, "match"), match::read_match_json(path));
  }
  return in;
}

// What the provenance lists besides the stages: every input file and each run's seed.
struct Provenance {
  std::vector<Stage> stages;
  std::vector<InputFile> files;
  std::vector<std::pair<std::string, std::int64_t>> seeds;
};

// Each experiment and run as a sample to fit: an experiment counts one event per image (its
// per-image tables give per-event moments; a pooled file of several images without them has
// none), a run one event.
std::vector<LabelledSample> labelled_samples(const Inputs& in, Provenance& provenance) {
  std::vector<LabelledSample> samples;
  for (const auto& e : in.experiments) {
    LabelledSample s{e.label,     "experiment", e.sample, std::max<std::size_t>(1, e.images.size()),
                     e.synthetic, e.file.path,  {}};
    if (std::all_of(e.images.begin(), e.images.end(), [](const auto& i) { return i.total_px > 0; })) {
      for (const auto& i : e.images) s.per_event.emplace_back(i.masses, i.total_px);
    }
    if (e.images.empty()) s.per_event.emplace_back(e.sample.masses, e.sample.total_mass);
    samples.push_back(std::move(s));
    provenance.files.push_back(e.file);
  }
  for (const auto& m : in.models) {
    samples.push_back({m.label, "model", m.sample, 1, false, m.file.path, {{m.sample.masses, m.sample.total_mass}}});
    provenance.files.push_back(m.file);
    provenance.seeds.emplace_back(m.label, m.seed);
    provenance.stages.push_back({"simulate " + m.label, m.wall_time_s, m.file.path + ": /run/@wall_time_s"});
  }
  return samples;
}

// One section per study file, its id numbered and its title naming the file when a kind
// appears more than once.
template <class Build>
void add_studies(std::size_t count, const auto& file_of, Build build, std::vector<ReportSection>& sections,
                 Provenance& provenance) {
  for (std::size_t k = 0; k < count; ++k) {
    ReportSection s = build(k);
    const InputFile& file = file_of(k);
    if (count > 1) {
      s.id += "-" + std::to_string(k + 1);
      s.title += " (" + file.path + ")";
    }
    sections.push_back(std::move(s));
    provenance.files.push_back(file);
  }
}

// The study sections (matches, numerics, criticality) and, with an impact and a pressure
// criticality study, the paper's numbers beside ours (the first of each).
void add_study_sections(const Inputs& in, const ReportRequest& request, std::vector<ReportSection>& sections,
                        Provenance& provenance) {
  add_studies(
      in.matches.size(), [&](std::size_t k) -> const InputFile& { return in.matches[k].first.file; },
      [&](std::size_t k) { return match_section(in.matches[k].second, request.fit.bins_per_decade); }, sections,
      provenance);
  add_studies(
      in.numerics.size(), [&](std::size_t k) -> const InputFile& { return in.numerics[k].file; },
      [&](std::size_t k) {
        return numerics_section(sim::read_numerics_record(in.numerics[k].document, in.numerics[k].file.path));
      },
      sections, provenance);
  std::vector<sweep::CriticalityRecord> records;
  for (const auto& c : in.criticality) records.push_back(sweep::read_criticality_record(c.document, c.file.path));
  add_studies(
      in.criticality.size(), [&](std::size_t k) -> const InputFile& { return in.criticality[k].file; },
      [&](std::size_t k) { return criticality_section(records[k]); }, sections, provenance);
  const auto first_of = [&](sim::Loading loading) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < records.size(); ++k) {
      if (records[k].loading == loading) return k;
    }
    return std::nullopt;
  };
  if (const auto impact = first_of(sim::Loading::impact), pressure = first_of(sim::Loading::pressure);
      impact && pressure) {
    sections.push_back(paper_section(records[*impact], in.criticality[*impact].file.path, records[*pressure],
                                     in.criticality[*pressure].file.path));
  }
}

}  // namespace

AssembledReport assemble_report(const ReportRequest& request) {
  AssembledReport assembled;
  Provenance provenance;
  provenance.stages = request.stages;
  const auto t_total = std::chrono::steady_clock::now();
  auto t0 = t_total;
  const Inputs in = read_inputs(request);
  provenance.stages.push_back({"read inputs", since(t0), "this report"});

  const std::vector<LabelledSample> samples = labelled_samples(in, provenance);
  const FitResults fits = fit_samples(samples, request.fit);
  provenance.stages.push_back({"fits (ML, bootstrap, goodness of fit, LS)", fits.fit_seconds, "this report"});
  provenance.stages.push_back(
      {"comparisons (KS, AD permutations, tau difference)", fits.comparison_seconds, "this report"});

  t0 = std::chrono::steady_clock::now();
  std::vector<ReportSection> sections;
  const auto add = [&](std::optional<ReportSection> s) {
    if (s) sections.push_back(std::move(*s));
  };
  add(summary_section(fits, &assembled.summary));
  add(mass_distribution_section(fits));
  add(fit_table_section(fits));
  add(rescaled_section(in.models, fits, request.delta));
  add(diagnostics_section(in.models));
  add(scan_overlays_section(in.experiments, request.overlays));
  add_study_sections(in, request, sections, provenance);
  provenance.stages.push_back({"figures and sections (gnuplot)", since(t0), "this report"});
  provenance.stages.push_back({"report total", since(t_total), "this report, before writing"});
  sections.push_back(
      provenance_section(request.command, request.fit, provenance.files, provenance.seeds, provenance.stages));

  const ReportHeader header{request.title,
                            std::to_string(in.experiments.size()) + " experiment(s), " +
                                std::to_string(in.models.size()) + " model run(s); " + written_by(),
                            written_by(), request.command};
  assembled.document = report_document(header, sections);
  assembled.sections = sections.size();
  return assembled;
}

}  // namespace shellfrag::report
