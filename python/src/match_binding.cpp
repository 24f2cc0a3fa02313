// match(): the load of a scene that matches an experiment (match/load_match), the library call
// behind `shellfrag match`: the same runs (DIR/runs, resumed), the same match.json.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/match/load_match.hpp"
#include "shellfrag/match/match_json.hpp"

namespace shellfrag::python {

namespace py = pybind11;

namespace {

py::dict value_dict(const match::ObjectiveValue& v) {
  py::dict d;
  d["misfit"] = v.misfit;
  d["error"] = v.error;
  d["model"] = v.model;
  d["experiment"] = v.experiment;
  return d;
}

py::dict match_dict(const match::LoadMatch& m, const match::MatchOptions& o, const std::string& record) {
  py::dict d;
  d["parameter"] = std::string(sweep::parameter_name(m.parameter));
  d["unit"] = m.unit;
  d["value"] = m.matched.value;
  d["low"] = m.matched.low;
  d["high"] = m.matched.high;
  d["low_bounded"] = m.matched.low_bounded;
  d["high_bounded"] = m.matched.high_bounded;
  d["best_evaluated"] = m.evaluations[m.matched.best].load;
  d["objective"] = std::string(match::objective_name(o.objective));
  d["cut"] = m.cut;
  d["experiment_shells"] = m.experiment_shells;
  d["runs"] = m.runs;
  d["runs_now"] = m.runs_now;
  d["wall_seconds"] = m.wall_seconds;
  d["record"] = record;
  py::list evaluations;
  for (const auto& e : m.evaluations) {
    py::dict row;
    row["load"] = e.load;
    row["round"] = e.round;
    row["runs"] = e.runs;
    row["model_fragments"] = e.comparison.model_fragments;
    row["experiment_fragments"] = e.comparison.experiment_fragments;
    py::dict objectives;
    for (const match::Objective objective : match::all_objectives) {
      objectives[py::str(std::string(match::objective_name(objective)))] = value_dict(e.comparison[objective]);
    }
    row["objectives"] = objectives;
    evaluations.append(row);
  }
  d["evaluations"] = evaluations;
  return d;
}

}  // namespace

void add_match(py::module_& m) {
  m.def(
      "match_load",
      [](const std::string& experiment, const std::string& scene, const std::string& output,
         const std::vector<std::string>& assignments, double low, double high, std::int64_t points, std::int64_t refine,
         std::int64_t seeds, std::uint64_t first_seed, const std::string& objective, double sigmas, int jobs,
         const std::string& command) {
        match::MatchOptions o;
        o.objective = match::parse_objective(objective, "objective");
        o.experiment = experiment;
        o.scene = scene;
        o.output_dir = output;
        o.scene_set = assignments;
        o.low = low;
        o.high = high;
        o.points = points;
        o.refine = refine;
        o.seeds = seeds;
        o.first_seed = first_seed;
        o.k = sigmas;
        o.jobs = jobs;
        o.command = command;
        o.names = {"points", "refine", "seeds", "sigmas", "load_range"};
        match::LoadMatch result;
        std::string record;
        {
          py::gil_scoped_release unlocked;
          result = match::match_load(o);
          record = match::write_match_json(result, o).string();
        }
        return match_dict(result, o, record);
      },
      py::arg("experiment"), py::arg("scene"), py::arg("output"), py::arg("assignments"), py::arg("low"),
      py::arg("high"), py::arg("points"), py::arg("refine"), py::arg("seeds"), py::arg("first_seed"),
      py::arg("objective"), py::arg("sigmas"), py::arg("jobs"), py::arg("command"));
}

}  // namespace shellfrag::python
