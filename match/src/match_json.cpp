#include "shellfrag/match/match_json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/compare/two_sample_test.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_value.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/sha256.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/imaging/experiment_file.hpp"
#include "shellfrag/match/shell_fractions.hpp"

namespace shellfrag::match {

std::string match_json(const LoadMatch& m, const MatchOptions& o) {
  std::ostringstream out;
  JsonWriter j(out);
  j.begin_object();
  j.key("matched").begin_object();
  j.key("parameter").value(sweep::parameter_name(m.parameter));
  j.key("value").value(m.matched.value);
  j.key("low").value(m.matched.low);
  j.key("high").value(m.matched.high);
  j.key("unit").value(m.unit);
  j.key("low_bounded").value(m.matched.low_bounded);
  j.key("high_bounded").value(m.matched.high_bounded);
  j.key("identifiable").value(m.matched.low_bounded && m.matched.high_bounded);
  j.key("best_evaluated").value(m.evaluations[m.matched.best].load);
  j.end_object();
  j.key("written_by").value(written_by());
  j.key("command").value(o.command);
  j.key("experiment").value(o.experiment.string());
  j.key("experiment_sha256").value(sha256_file(o.experiment));
  j.key("experiment_loading").value(m.experiment_loading);
  j.key("experiment_shells").value(m.experiment_shells);
  j.key("scene").value(o.scene.string());
  j.key("scene_sha256").value(sha256_file(o.scene));
  j.key("scene_set").begin_array();
  for (const auto& a : o.scene_set) j.value(a);
  j.end_array();
  j.key("scene_load").value(m.scene_load);
  j.key("objective").value(objective_name(o.objective));
  j.key("sigmas").value(o.k);
  j.key("range").begin_array().value(m.low).value(m.high).end_array();
  j.key("points").value(static_cast<std::int64_t>(o.points));
  j.key("refine").value(static_cast<std::int64_t>(o.refine));
  j.key("seeds").begin_object();
  j.key("first").value(static_cast<std::int64_t>(o.first_seed));
  j.key("count").value(static_cast<std::int64_t>(o.seeds));
  j.end_object();
  j.key("cut").value(m.cut);
  j.key("runs").value(m.runs);
  j.key("runs_now").value(m.runs_now);
  j.key("wall_seconds").value(m.wall_seconds);
  j.key("runs_folder").value((o.output_dir / "runs").string());
  j.key("evaluations").objects(m.evaluations, [&](const auto& e) {
    j.key("load").value(e.load);
    j.key("round").value(e.round);
    j.key("model_fragments").value(e.comparison.model_fragments);
    j.key("experiment_fragments").value(e.comparison.experiment_fragments);
    j.key("objectives").begin_object();
    for (const Objective objective : all_objectives) {
      const ObjectiveValue& v = e.comparison[objective];
      j.key(objective_name(objective)).begin_object();
      j.key("misfit").value(v.misfit);
      j.key("error").value(v.error);
      if (objective == Objective::average_mass || objective == Objective::fragment_count) {
        j.key("model").value(v.model);
        j.key("experiment").value(v.experiment);
      }
      j.end_object();
    }
    j.end_object();
    j.key("runs").begin_array();
    for (const auto& r : e.runs) j.value(r);
    j.end_array();
  });
  j.end_object();
  out << "\n";
  return out.str();
}

std::filesystem::path write_match_json(const LoadMatch& match, const MatchOptions& options) {
  const std::filesystem::path path = options.output_dir / "match.json";
  write_text_atomically(path, match_json(match, options));
  return path;
}

MatchRecord read_match_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the match record");
  std::stringstream text;
  text << in.rdbuf();
  const JsonValue doc = parse_json(text.str(), path.string());
  MatchRecord r;
  r.file = path;
  const JsonValue& m = doc["matched"];
  const std::string parameter = m["parameter"].string();
  const auto named = value_in(sweep::control_parameter_names, parameter);
  if (!named) throw InputError(path.string() + ": matched.parameter '" + parameter + "': must be energy or pressure");
  r.parameter = *named;
  r.unit = m["unit"].string();
  r.matched.value = m["value"].number();
  r.matched.low = m["low"].number();
  r.matched.high = m["high"].number();
  r.matched.low_bounded = m["low_bounded"].boolean();
  r.matched.high_bounded = m["high_bounded"].boolean();
  r.objective = doc["objective"].string();
  const std::optional<Objective> objective = objective_named(r.objective);
  if (!objective) throw InputError(path.string() + ": unknown objective '" + r.objective + "'");
  r.experiment = doc["experiment"].string();
  r.runs_folder = path.parent_path() / "runs";
  r.experiment_loading = doc["experiment_loading"].string();
  r.command = doc["command"].string();
  r.written_by = doc["written_by"].string();
  r.cut = doc["cut"].number();
  r.sigmas = doc["sigmas"].number();
  r.seeds = static_cast<std::int64_t>(doc["seeds"]["count"].number());
  r.experiment_shells = static_cast<std::size_t>(doc["experiment_shells"].number());
  r.runs = static_cast<std::size_t>(doc["runs"].number());
  const double best = m["best_evaluated"].number();
  for (const JsonValue& e : doc["evaluations"].array()) {
    MatchRecord::Evaluation v;
    v.load = e["load"].number();
    v.round = static_cast<int>(e["round"].number());
    v.model_fragments = static_cast<std::size_t>(e["model_fragments"].number());
    const JsonValue& o = e["objectives"][r.objective];
    v.value.misfit = o["misfit"].number_or_nan();
    v.value.error = o["error"].number_or_nan();
    if (o.has("model")) v.value.model = o["model"].number_or_nan();
    if (o.has("experiment")) v.value.experiment = o["experiment"].number_or_nan();
    for (const JsonValue& run : e["runs"].array()) v.runs.push_back(run.string());
    if (v.load == best) r.matched.best = r.evaluations.size();
    r.evaluations.push_back(std::move(v));
  }
  if (r.evaluations.empty()) throw InputError(path.string() + ": no evaluations");
  return r;
}

MatchedDistributions matched_distributions(const MatchRecord& r) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(r.experiment, ec)) {
    throw InputError(r.file.string() + ": its experiment " + r.experiment.string() +
                     " is not there (paths are as match was given them)");
  }
  MatchedDistributions d;
  const auto above = [&](const ShellFractions& s, std::vector<double>& out) {
    for (const double f : s.fractions) {
      if (f >= r.cut) out.push_back(f);
    }
  };
  for (const auto& s : experiment_shells(imaging::read_experiment_file(r.experiment.string()), r.experiment.string())) {
    above(s, d.experiment);
  }
  for (const std::string& run : r.evaluations[r.matched.best].runs) {
    const std::filesystem::path file = r.runs_folder / run;
    above(shell_fractions(read_mass_sample(file).sample, file.string()), d.model);
  }
  if (d.experiment.size() < 2 || d.model.size() < 2) {
    throw InputError(r.file.string() + ": fewer than 2 fragments above the cut-off on one side");
  }
  d.ks = ks_two_sample(d.experiment, d.model);
  const double na = static_cast<double>(d.experiment.size()), nb = static_cast<double>(d.model.size());
  const double ne = std::sqrt(na * nb / (na + nb));
  d.ks_p = kolmogorov_tail((ne + 0.12 + 0.11 / ne) * d.ks);
  return d;
}

}  // namespace shellfrag::match
