#include "shellfrag/sim/scene.hpp"

#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "shellfrag/core/config.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/sim/integrator.hpp"

namespace shellfrag::sim {

std::string_view loading_name(Loading loading) { return name_in(loading_names, loading); }
std::string_view load_symbol(Loading loading) { return loading == Loading::pressure ? "P0" : "E0"; }
std::string_view load_unit(Loading loading) { return loading == Loading::pressure ? "Pa" : "J"; }

namespace {

constexpr EnumNames<PointProcess, 2> point_process_names{
    {{"uniform", PointProcess::uniform}, {"hard_core", PointProcess::hard_core}}};
constexpr EnumNames<Venting, 3> venting_names{
    {{"broken_edge", Venting::broken_edge}, {"open_crack", Venting::open_crack}, {"open_shell", Venting::open_shell}}};
constexpr EnumNames<ImpactMotion, 2> impact_names{{{"radial", ImpactMotion::radial}, {"plate", ImpactMotion::plate}}};
constexpr EnumNames<DampingKind, 2> damping_kind_names{{{"spring", DampingKind::spring}, {"node", DampingKind::node}}};
constexpr EnumNames<StopRule, 2> stop_rule_names{{{"final", StopRule::final_state}, {"quiet", StopRule::quiet}}};

// The sections of a scene file, read in this order (the resolved scene lists them so).

void read_mesh_and_material(Config& config, Scene& s) {
  const auto positive = NumberRange::positive();
  s.nodes = config.integer("mesh.nodes", s.nodes, 8, 50'000'000);
  // A micrometre to a kilometre: beyond, products such as k = E h and the node masses leave
  // the range of doubles ("mesh.radius = 1e300" failed as a degenerate triangle).
  s.radius = config.number("mesh.radius", s.radius, NumberRange::closed(1e-6, 1e3));
  s.points = config.choose("mesh.points", point_process_names, PointProcess::uniform);
  if (s.points == PointProcess::hard_core) {
    s.min_distance = config.number("mesh.min_distance", s.min_distance, {0.0, 0.8, true, false});
  }

  s.youngs_modulus = config.number("material.youngs_modulus", s.youngs_modulus, positive);
  s.thickness = config.number("material.thickness", s.thickness, positive);
  s.density = config.number("material.density", s.density, positive);
  s.breaking_strain = config.number("material.breaking_strain", s.breaking_strain, positive);
  // The optional terms enter the resolved scene only when the scene names them: a scene stores
  // only what it uses, and the scenes (and sweep folders) from before these terms resolve as
  // they did.
  if (config.contains("material.bending_rigidity")) {
    s.bending_rigidity = config.required_number("material.bending_rigidity", NumberRange::non_negative());
  }
  if (config.contains("material.angular_stiffness")) {
    // Stiffer than 100 times the springs' own scale the corners set dt alone.
    s.angular_stiffness = config.required_number("material.angular_stiffness", NumberRange::closed(0.0, 100.0));
  }
}

void read_load(Config& config, Scene& s) {
  s.loading = config.choose("load.kind", loading_names, Loading::pressure);
  if (s.loading == Loading::pressure) {
    s.pressure = config.required_number("load.pressure", NumberRange::non_negative());
    s.venting = config.choose("load.venting", venting_names, Venting::broken_edge);
  } else {
    if (config.contains("load.energy")) {
      s.energy = config.required_number("load.energy", NumberRange::non_negative());
      if (config.contains("load.velocity")) {
        throw InputError(config.source() + ": load.velocity and load.energy both given; give one");
      }
    } else {
      s.velocity = config.required_number("load.velocity", NumberRange::any());
    }
    if (config.contains("load.impact")) {  // (radial when absent, and then not in the resolved scene)
      s.impact = config.choose("load.impact", impact_names, ImpactMotion::radial);
    }
    if (s.impact == ImpactMotion::plate) {
      if (s.velocity < 0.0) {
        throw InputError(config.source() + ": load.velocity = " + shortest_decimal(s.velocity) +
                         " m/s: a shell moving away from the plate never meets it; give v0 >= 0 (towards it)");
      }
      // Softer than a hundredth of the shell lets it sink through the plate by more than a
      // spring length at the energies of interest; harder than 100 times it only shrinks dt.
      s.plate_stiffness = config.number("load.plate_stiffness", s.plate_stiffness, NumberRange::closed(0.01, 100.0));
    }
  }
}

void read_damping(Config& config, Scene& s) {
  // One of damping.gamma, damping.ratio, damping.rate (damping_law.hpp); none: gamma = 0.1.
  const std::array<std::pair<const char*, DampingMeasure>, 3> measures{{{"damping.gamma", DampingMeasure::gamma},
                                                                        {"damping.ratio", DampingMeasure::ratio},
                                                                        {"damping.rate", DampingMeasure::rate}}};
  // A --set of one measure replaces the scene file's other one.
  for (const auto& [key, measure] : measures) {
    if (!config.is_overridden(key)) continue;
    for (const auto& alternative : measures) {
      if (alternative.first != key && !config.is_overridden(alternative.first)) config.erase(alternative.first);
    }
  }
  const char* given = nullptr;
  for (const auto& [key, measure] : measures) {
    if (!config.contains(key)) continue;
    if (given != nullptr) {
      throw InputError(config.source() + ": " + given + " and " + key + " both given; give one");
    }
    given = key;
    s.damping_measure = measure;
    s.damping = config.required_number(key, NumberRange::non_negative());
  }
  if (given == nullptr) s.damping = config.number("damping.gamma", s.damping, NumberRange::non_negative());
  if (s.damping > 0.0) {
    s.damping_kind = config.choose("damping.kind", damping_kind_names, DampingKind::spring);
  }
}

void read_time_and_output(Config& config, Scene& s) {
  const auto positive = NumberRange::positive();
  std::vector<std::string> names;
  for (const auto& entry : integrator_table) names.emplace_back(entry.name);
  s.integrator = config.choice("time.integrator", s.integrator, names);
  // time.dt: seconds, or "auto" (also when absent): 0 here, chosen from the stability limit.
  const std::array<std::string, 1> automatic{"auto"};
  if (config.contains("time.dt") && !config.is_text("time.dt")) {
    s.dt = config.required_number("time.dt", positive);
    if (config.contains("time.auto_fraction")) {
      throw InputError(config.source() + ": time.auto_fraction applies to time.dt = \"auto\" only, and time.dt = " +
                       shortest_decimal(s.dt) + " s is given; give one");
    }
  } else {
    config.choice("time.dt", "auto", automatic);
    s.dt = 0.0;
    // (Optional: the scenes and sweep folders from before it resolve as they did.)
    if (config.contains("time.auto_fraction")) {
      s.auto_fraction = config.required_number("time.auto_fraction", {0.0, 1.0, true, false});
    }
  }
  s.allow_unstable_dt = config.boolean("time.allow_unstable_dt", false);
  s.max_time = config.number("time.max_time", s.max_time, positive);
  // A step count that no machine finishes is a wrong dt or max_time, not an instability
  // ("time.dt = 1e-300" failed as a non-finite position with the advice to lower dt).
  constexpr double max_steps = 1e10;
  if (s.dt > 0.0 && s.max_time / s.dt > max_steps) {
    throw InputError(config.source() + ": time.max_time / time.dt = " + shortest_decimal(s.max_time) + " / " +
                     shortest_decimal(s.dt) + " s is more than 1e10 steps; raise time.dt or lower time.max_time");
  }
  s.quiet_time = config.number("time.quiet_time", s.quiet_time, positive);
  s.stop_rule = config.choose("time.stop", stop_rule_names, StopRule::final_state);

  s.energy_tolerance =
      config.number("monitor.energy_tolerance", s.energy_tolerance, NumberRange::positive_or_infinite());
  s.observe_every = config.integer("output.observe_every", s.observe_every, 1, 1'000'000'000);
  s.snapshot_every = config.integer("output.snapshot_every", s.snapshot_every, 0, 1'000'000'000);
}

}  // namespace

Scene read_scene(Config& config) {
  Scene s;
  s.seed = static_cast<std::uint64_t>(config.integer("seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  read_mesh_and_material(config, s);
  read_load(config, s);
  read_damping(config, s);
  read_time_and_output(config, s);
  config.finish();
  return s;
}

}  // namespace shellfrag::sim
