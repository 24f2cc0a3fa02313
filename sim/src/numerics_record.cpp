#include "shellfrag/sim/numerics_record.hpp"

#include <cmath>
#include <sstream>

#include "shellfrag/core/csv_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag::sim {

void write_study_json(JsonWriter& j, const WorkPrecisionStudy& s) {
  j.begin_object();
  j.key("scene").value(s.scene_name);
  j.key("nodes").value(s.nodes);
  j.key("springs").value(s.springs);
  j.key("omega_max_power_iteration").value(s.omega_power);
  j.key("omega_max_gershgorin_bound").value(s.omega_gershgorin);
  j.key("breathing_omega").value(s.breathing_omega);
  j.key("dt0").value(s.dt0);
  j.key("position_time").value(s.position_time);
  j.key("first_break_time").value(s.first_break_time);
  j.key("reference_dt").value(s.reference_dt);
  j.key("fracture_reference_dt").value(s.fracture_reference_dt);
  j.key("reference_position_error").value(s.reference_position_error);
  j.key("ladder").objects(s.ladder, [&](const auto& p) {
    j.key("integrator").value(p.integrator);
    j.key("level").value(p.level);
    j.key("dt").value(p.dt);
    j.key("omega_dt").value(p.omega_dt);
    j.key("observable").value(p.observable);
    j.key("status").value(p.status);
    j.key("error").value(p.error);
    j.key("noise_floor").value(p.noise_floor);
    j.key("wall_seconds").value(p.wall_seconds);
    j.key("steps").value(p.steps);
  });
  j.key("orders").objects(s.orders, [&](const auto& o) {
    j.key("integrator").value(o.integrator);
    j.key("observable").value(o.observable);
    j.key("order").value(o.order);
    j.key("points").value(o.points);
    j.key("at_floor").value(o.at_floor);
    j.key("curved").value(o.curved);
    j.key("local_slopes").values(o.local_slopes);
  });
  j.key("reference_spread").objects(s.reference_spread, [&](const auto& r) {
    j.key("observable").value(r.observable);
    j.key("mean").value(r.mean);
    j.key("sd").value(r.sd);
  });
  j.key("stability").objects(s.stability, [&](const auto& r) {
    j.key("integrator").value(r.integrator);
    j.key("theory_omega_dt").value(r.theory_omega_dt);
    j.key("accepted_dt").value(r.accepted_dt);
    j.key("auto_dt").value(r.auto_dt);
    j.key("stable_dt").value(r.stable_dt);
    j.key("blowup_dt").value(r.blowup_dt);
    j.key("blowup_omega_dt").value(r.blowup_omega_dt);
    j.key("blowup_gershgorin_omega_dt").value(s.omega_gershgorin * r.blowup_dt);
    j.key("blowup_reason").value(r.blowup_reason);
    j.key("auto_status").value(r.auto_status);
    j.key("auto_energy_error").value(r.auto_energy_error);
    j.key("auto_broken_fraction").value(r.auto_broken_fraction);
    j.key("auto_fragments").value(r.auto_fragments);
    j.key("auto_wall_seconds").value(r.auto_wall_seconds);
    j.key("auto_steps").value(r.auto_steps);
  });
  j.end_object();
}

namespace {

// --- reading back

std::string text_at(const JsonValue& v, std::string_view key) { return v[key].string(); }
double number_at(const JsonValue& v, std::string_view key) { return v[key].number_or_nan(); }
std::int64_t integer_at(const JsonValue& v, std::string_view key) { return static_cast<std::int64_t>(v[key].number()); }

WorkPrecisionStudy read_study(const JsonValue& j) {
  WorkPrecisionStudy s;
  s.scene_name = text_at(j, "scene");
  s.nodes = integer_at(j, "nodes");
  s.springs = integer_at(j, "springs");
  s.omega_power = number_at(j, "omega_max_power_iteration");
  s.omega_gershgorin = number_at(j, "omega_max_gershgorin_bound");
  s.breathing_omega = number_at(j, "breathing_omega");
  s.dt0 = number_at(j, "dt0");
  s.position_time = number_at(j, "position_time");
  s.first_break_time = number_at(j, "first_break_time");
  s.reference_dt = number_at(j, "reference_dt");
  s.fracture_reference_dt = number_at(j, "fracture_reference_dt");
  s.reference_position_error = number_at(j, "reference_position_error");
  for (const JsonValue& p : j["ladder"].array()) {
    LadderPoint l;
    l.integrator = text_at(p, "integrator");
    l.level = static_cast<int>(integer_at(p, "level"));
    l.dt = number_at(p, "dt");
    l.omega_dt = number_at(p, "omega_dt");
    l.observable = text_at(p, "observable");
    l.status = text_at(p, "status");
    l.error = number_at(p, "error");
    l.noise_floor = number_at(p, "noise_floor");
    l.wall_seconds = number_at(p, "wall_seconds");
    l.steps = integer_at(p, "steps");
    s.ladder.push_back(std::move(l));
  }
  for (const JsonValue& o : j["orders"].array()) {
    ConvergenceOrder c;
    c.integrator = text_at(o, "integrator");
    c.observable = text_at(o, "observable");
    c.order = number_at(o, "order");
    c.points = static_cast<int>(integer_at(o, "points"));
    c.at_floor = o.has("at_floor") && o["at_floor"].boolean();  // older files lack it
    if (o.has("curved")) c.curved = o["curved"].boolean();
    if (o.has("local_slopes")) {
      for (const JsonValue& x : o["local_slopes"].array()) c.local_slopes.push_back(x.number_or_nan());
    }
    s.orders.push_back(std::move(c));
  }
  for (const JsonValue& r : j["reference_spread"].array()) {
    s.reference_spread.push_back({text_at(r, "observable"), number_at(r, "mean"), number_at(r, "sd")});
  }
  for (const JsonValue& r : j["stability"].array()) {
    StabilityRow row;
    row.integrator = text_at(r, "integrator");
    row.theory_omega_dt = number_at(r, "theory_omega_dt");
    row.accepted_dt = number_at(r, "accepted_dt");
    row.auto_dt = number_at(r, "auto_dt");
    row.stable_dt = number_at(r, "stable_dt");
    row.blowup_dt = number_at(r, "blowup_dt");
    row.blowup_omega_dt = number_at(r, "blowup_omega_dt");
    row.blowup_reason = text_at(r, "blowup_reason");
    row.auto_status = text_at(r, "auto_status");
    row.auto_energy_error = number_at(r, "auto_energy_error");
    row.auto_broken_fraction = number_at(r, "auto_broken_fraction");
    row.auto_fragments = integer_at(r, "auto_fragments");
    row.auto_wall_seconds = number_at(r, "auto_wall_seconds");
    row.auto_steps = integer_at(r, "auto_steps");
    s.stability.push_back(std::move(row));
  }
  return s;
}

}  // namespace

std::string numerics_json(const NumericsRecord& record) {
  const WorkPrecisionOptions& options = record.options;
  std::ostringstream json_text;
  JsonWriter j(json_text);
  j.begin_object();
  j.key("kind").value("shellfrag numerics");
  j.key("written_by").value(written_by());
  j.key("command").value(record.command);
  j.key("options").begin_object();
  j.key("levels").value(options.levels);
  j.key("reference_levels").value(options.reference_levels);
  j.key("reference_integrator").value(options.reference_integrator);
  j.key("seeds").value(options.seeds);
  j.key("threads").value(options.threads);
  j.key("bisections").value(options.bisections);
  j.key("stability_steps").value(options.stability_steps);
  j.key("ladder").value(options.ladder);
  j.key("fracture").value(options.fracture);
  j.end_object();
  j.key("scenes").objects(record.scenes, [&](const NumericsScene& scene) {
    j.key("file").value(scene.file);
    j.key("resolved_scene").value(scene.resolved_scene);
    j.key("study");
    write_study_json(j, scene.study);
  });
  j.end_object();
  json_text << '\n';
  return json_text.str();
}

std::string numerics_ladder_csv(const NumericsRecord& record) {
  std::ostringstream ladder;
  ladder << "scene,integrator,level,dt,omega_dt,observable,status,error,noise_floor,wall_seconds,steps\n";
  for (const NumericsScene& scene : record.scenes) {
    const WorkPrecisionStudy& s = scene.study;
    for (const auto& p : s.ladder) {
      ladder << csv_field(s.scene_name) << ',' << p.integrator << ',' << p.level << ',' << csv_number(p.dt) << ','
             << csv_number(p.omega_dt) << ',' << p.observable << ',' << p.status << ',' << csv_number(p.error) << ','
             << csv_number(p.noise_floor) << ',' << csv_number(p.wall_seconds) << ',' << p.steps << '\n';
    }
  }
  return ladder.str();
}

std::string numerics_orders_csv(const NumericsRecord& record) {
  std::ostringstream orders;
  orders << "scene,integrator,observable,order,points,at_floor,local_slopes\n";
  for (const NumericsScene& scene : record.scenes) {
    const WorkPrecisionStudy& s = scene.study;
    for (const auto& r : s.orders) {
      orders << csv_field(s.scene_name) << ',' << r.integrator << ',' << r.observable << ',' << csv_number(r.order)
             << ',' << r.points << ',' << (r.at_floor ? "true" : "false") << ',';
      for (std::size_t k = 0; k < r.local_slopes.size(); ++k) orders << (k ? ";" : "") << csv_number(r.local_slopes[k]);
      orders << '\n';
    }
  }
  return orders.str();
}

std::string numerics_stability_csv(const NumericsRecord& record) {
  std::ostringstream stability;
  stability << "scene,nodes,omega_max_power_iteration,omega_max_gershgorin_bound,integrator,theory_omega_dt,"
               "accepted_dt,auto_dt,stable_dt,blowup_dt,blowup_omega_dt,blowup_gershgorin_omega_dt,blowup_reason,"
               "auto_status,auto_energy_error,auto_broken_fraction,auto_fragments,auto_wall_seconds,auto_steps\n";
  for (const NumericsScene& scene : record.scenes) {
    const WorkPrecisionStudy& s = scene.study;
    for (const auto& r : s.stability) {
      stability << csv_field(s.scene_name) << ',' << s.nodes << ',' << csv_number(s.omega_power) << ','
                << csv_number(s.omega_gershgorin) << ',' << r.integrator << ',' << csv_number(r.theory_omega_dt) << ','
                << csv_number(r.accepted_dt) << ',' << csv_number(r.auto_dt) << ',' << csv_number(r.stable_dt) << ','
                << csv_number(r.blowup_dt) << ',' << csv_number(r.blowup_omega_dt) << ','
                << csv_number(s.omega_gershgorin * r.blowup_dt) << ',' << csv_field(r.blowup_reason) << ','
                << r.auto_status << ',' << csv_number(r.auto_energy_error) << ',' << csv_number(r.auto_broken_fraction)
                << ',' << r.auto_fragments << ',' << csv_number(r.auto_wall_seconds) << ',' << r.auto_steps << '\n';
    }
  }
  return stability.str();
}

NumericsRecord read_numerics_record(const JsonValue& doc, std::string_view source) {
  if (!doc.has("kind") || !doc["kind"].is_string() || doc["kind"].string() != "shellfrag numerics") {
    throw InputError(std::string(source) +
                     ": not a numerics.json of shellfrag numerics (no kind 'shellfrag numerics')");
  }
  try {
    NumericsRecord r;
    r.command = doc["command"].string();
    if (doc.has("options")) {
      const JsonValue& o = doc["options"];
      r.options.levels = static_cast<int>(integer_at(o, "levels"));
      r.options.reference_levels = static_cast<int>(integer_at(o, "reference_levels"));
      r.options.reference_integrator = text_at(o, "reference_integrator");
      r.options.seeds = static_cast<int>(integer_at(o, "seeds"));
      r.options.threads = static_cast<int>(integer_at(o, "threads"));
      r.options.bisections = static_cast<int>(integer_at(o, "bisections"));
      r.options.stability_steps = integer_at(o, "stability_steps");
      r.options.ladder = o["ladder"].boolean();
      r.options.fracture = o["fracture"].boolean();
    }
    for (const JsonValue& scene : doc["scenes"].array()) {
      NumericsScene s;
      if (scene.has("file")) s.file = scene["file"].string();
      if (scene.has("resolved_scene")) s.resolved_scene = scene["resolved_scene"].string();
      s.study = read_study(scene["study"]);
      r.scenes.push_back(std::move(s));
    }
    return r;
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
}

}  // namespace shellfrag::sim
