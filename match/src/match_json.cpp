#include "shellfrag/match/match_json.hpp"

#include <sstream>

#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/sha256.hpp"
#include "shellfrag/core/version.hpp"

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
  j.key("evaluations").begin_array();
  for (const auto& e : m.evaluations) {
    j.begin_object();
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
    j.end_object();
  }
  j.end_array();
  j.end_object();
  out << "\n";
  return out.str();
}

}  // namespace shellfrag::match
