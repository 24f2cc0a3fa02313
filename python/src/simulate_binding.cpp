// simulate(): one run of a scene (sim/simulation), the library call behind `shellfrag
// simulate`; the same scene and seed give the same bits as the command's run file, which it
// can also write.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "config_assignments.hpp"
#include "numpy_arrays.hpp"
#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/sim/run_file.hpp"
#include "shellfrag/sim/simulation.hpp"

namespace shellfrag::python {
namespace {

// N x K rows of fixed width as one (N, K) array.
template <typename T, std::size_t K>
py::array_t<T> table(const std::vector<std::array<T, K>>& rows) {
  std::vector<T> flat;
  flat.reserve(rows.size() * K);
  for (const auto& row : rows) flat.insert(flat.end(), row.begin(), row.end());
  return to_numpy(std::move(flat), {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(K)});
}

// The observables under the run file's names (/observables/NAME).
py::dict observables_dict(sim::Observables&& o) {
  py::dict d;
  d["step"] = to_numpy(std::move(o.step));
  d["time"] = to_numpy(std::move(o.time));
  d["kinetic_energy"] = to_numpy(std::move(o.kinetic));
  d["elastic_energy"] = to_numpy(std::move(o.elastic));
  d["pressure_work"] = to_numpy(std::move(o.pressure_work));
  if (!o.bending.empty()) d["bending_energy"] = to_numpy(std::move(o.bending));  // with bending only
  if (!o.angular.empty()) d["angular_energy"] = to_numpy(std::move(o.angular));  // with angular springs only
  if (!o.plate.empty()) d["plate_energy"] = to_numpy(std::move(o.plate));        // plate scenes only
  d["dissipated_energy"] = to_numpy(std::move(o.dissipated));
  d["broken_spring_energy"] = to_numpy(std::move(o.broken));
  d["energy_residual"] = to_numpy(std::move(o.residual));
  d["volume"] = to_numpy(std::move(o.volume));
  d["relative_volume_change"] = to_numpy(std::move(o.dv));
  d["intact_springs"] = to_numpy(std::move(o.intact));
  d["largest_fragment_mass"] = to_numpy(std::move(o.largest_fragment));
  d["max_intact_strain"] = to_numpy(std::move(o.max_strain));
  return d;
}

py::dict run_dict(sim::SimulationResult&& r, const sim::RunInfo& info) {
  py::dict d;
  const auto nodes = static_cast<py::ssize_t>(r.mesh.positions.size());
  d["masses"] = to_numpy(std::move(r.fragments.mass));
  d["node_count"] = to_numpy(std::move(r.fragments.node_count));
  d["node_fragment"] = to_numpy(std::move(r.fragments.node_fragment));
  d["total_mass"] = r.total_mass;
  d["node_mass"] = to_numpy(std::move(r.node_mass));
  d["initial_positions"] = table(r.mesh.positions);
  d["final_positions"] = to_numpy(std::move(r.final_position), {nodes, 3});
  d["triangles"] = table(r.mesh.triangles);
  d["springs"] = table(r.mesh.springs);
  d["intact"] = to_numpy(std::move(r.intact));
  d["stiffness"] = to_numpy(std::move(r.stiffness));
  py::dict breaks;
  breaks["step"] = column<std::int64_t>(r.breaks, [](const sim::SpringBreak& b) { return b.step; });
  breaks["time"] = column<double>(r.breaks, [](const sim::SpringBreak& b) { return b.time; });
  breaks["spring"] = column<std::int32_t>(r.breaks, [](const sim::SpringBreak& b) { return b.spring; });
  breaks["strain"] = column<double>(r.breaks, [](const sim::SpringBreak& b) { return b.strain; });
  d["breaks"] = breaks;
  d["observables"] = observables_dict(std::move(r.observables));
  d["status"] = std::string(sim::status_name(r.status));
  d["failure"] = r.failure;
  d["stop_reason"] = r.stop_reason;
  if (r.gas_escaped_time) d["gas_escaped_time"] = *r.gas_escaped_time;
  d["steps"] = r.steps;
  d["end_time"] = r.end_time;
  d["dt"] = r.dt;
  d["stable_dt"] = r.stable_dt;
  d["wall_seconds"] = r.wall_seconds;
  d["stepping_seconds"] = r.stepping_seconds;
  d["initial_velocity"] = r.initial_velocity;
  d["affine_elastic_constant_C"] = r.affine_c;
  d["breathing_omega"] = r.breathing_omega;
  d["damping_gamma"] = r.damping.gamma;
  d["damping_ratio"] = r.damping.ratio;
  d["damping_rate"] = r.damping.rate;
  d["scene"] = info.resolved_scene;
  d["seed"] = info.seed;
  return d;
}

}  // namespace

void add_simulate(py::module_& m) {
  m.def(
      "simulate_scene",
      [](const std::string& scene_file, const std::optional<std::string>& scene_text,
         const std::vector<std::string>& assignments, int threads, const std::string& output, bool keep_failed,
         const std::string& command) {
        if (threads < 1 || threads > 1024) {
          throw UsageError("threads " + std::to_string(threads) + ": must be in [1, 1024]");
        }
        Config config = scene_text ? Config::from_string(*scene_text, "scene") : Config::from_file(scene_file);
        apply_assignments(config, assignments);
        sim::Scene scene = sim::read_scene(config);
        scene.threads = threads;
        if (!output.empty()) sim::require_run_file_name(output, "output");
        const sim::RunInfo info{config.resolved(), scene_text ? "<string>" : scene_file, command, scene.seed, threads};
        sim::SimulationResult result;
        {
          py::gil_scoped_release unlocked;
          result = sim::simulate(scene, {}, keep_failed ? sim::OnFailure::return_result : sim::OnFailure::throw_error);
          if (!output.empty()) sim::write_run_file(output, result, info);
        }
        return run_dict(std::move(result), info);
      },
      py::arg("scene_file"), py::arg("scene_text"), py::arg("assignments"), py::arg("threads"), py::arg("output"),
      py::arg("keep_failed"), py::arg("command"), "One run of a scene (see shellfrag.simulate).");
}

}  // namespace shellfrag::python
