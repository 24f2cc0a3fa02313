#include "shellfrag/sim/numerics_record.hpp"

#include <cmath>
#include <sstream>
#include <tuple>

#include "shellfrag/core/csv_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_fields.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag::sim {

namespace {

// The keys of numerics.json, one table per struct: the writer and the reader below use them both.
using Study = WorkPrecisionStudy;
constexpr auto study_fields = std::tuple{
    json_field("scene", &Study::scene_name),
    json_field("nodes", &Study::nodes),
    json_field("springs", &Study::springs),
    json_field("omega_max_power_iteration", &Study::omega_power),
    json_field("omega_max_gershgorin_bound", &Study::omega_gershgorin),
    json_field("breathing_omega", &Study::breathing_omega),
    json_field("dt0", &Study::dt0),
    json_field("position_time", &Study::position_time),
    json_field("first_break_time", &Study::first_break_time),
    json_field("reference_dt", &Study::reference_dt),
    json_field("fracture_reference_dt", &Study::fracture_reference_dt),
    json_field("reference_position_error", &Study::reference_position_error),
};
constexpr auto ladder_fields = std::tuple{
    json_field("integrator", &LadderPoint::integrator),
    json_field("level", &LadderPoint::level),
    json_field("dt", &LadderPoint::dt),
    json_field("omega_dt", &LadderPoint::omega_dt),
    json_field("observable", &LadderPoint::observable),
    json_field("status", &LadderPoint::status),
    json_field("error", &LadderPoint::error),
    json_field("noise_floor", &LadderPoint::noise_floor),
    json_field("wall_seconds", &LadderPoint::wall_seconds),
    json_field("steps", &LadderPoint::steps),
};
// (and at_floor, curved, local_slopes: older files lack them)
constexpr auto order_fields = std::tuple{
    json_field("integrator", &ConvergenceOrder::integrator),
    json_field("observable", &ConvergenceOrder::observable),
    json_field("order", &ConvergenceOrder::order),
    json_field("points", &ConvergenceOrder::points),
};
constexpr auto spread_fields = std::tuple{
    json_field("observable", &Study::Spread::observable),
    json_field("mean", &Study::Spread::mean),
    json_field("sd", &Study::Spread::sd),
};
// (and blowup_gershgorin_omega_dt, derived on writing)
constexpr auto stability_fields = std::tuple{
    json_field("integrator", &StabilityRow::integrator),
    json_field("theory_omega_dt", &StabilityRow::theory_omega_dt),
    json_field("accepted_dt", &StabilityRow::accepted_dt),
    json_field("auto_dt", &StabilityRow::auto_dt),
    json_field("stable_dt", &StabilityRow::stable_dt),
    json_field("blowup_dt", &StabilityRow::blowup_dt),
    json_field("blowup_omega_dt", &StabilityRow::blowup_omega_dt),
    json_field("blowup_reason", &StabilityRow::blowup_reason),
    json_field("auto_status", &StabilityRow::auto_status),
    json_field("auto_energy_error", &StabilityRow::auto_energy_error),
    json_field("auto_broken_fraction", &StabilityRow::auto_broken_fraction),
    json_field("auto_fragments", &StabilityRow::auto_fragments),
    json_field("auto_wall_seconds", &StabilityRow::auto_wall_seconds),
    json_field("auto_steps", &StabilityRow::auto_steps),
};
constexpr auto option_fields = std::tuple{
    json_field("levels", &WorkPrecisionOptions::levels),
    json_field("reference_levels", &WorkPrecisionOptions::reference_levels),
    json_field("reference_integrator", &WorkPrecisionOptions::reference_integrator),
    json_field("seeds", &WorkPrecisionOptions::seeds),
    json_field("threads", &WorkPrecisionOptions::threads),
    json_field("bisections", &WorkPrecisionOptions::bisections),
    json_field("stability_steps", &WorkPrecisionOptions::stability_steps),
    json_field("ladder", &WorkPrecisionOptions::ladder),
    json_field("fracture", &WorkPrecisionOptions::fracture),
};

WorkPrecisionStudy read_study(const JsonValue& j) {
  WorkPrecisionStudy s;
  read_json_fields(j, s, study_fields);
  for (const JsonValue& p : j["ladder"].array()) read_json_fields(p, s.ladder.emplace_back(), ladder_fields);
  for (const JsonValue& o : j["orders"].array()) {
    ConvergenceOrder& c = s.orders.emplace_back();
    read_json_fields(o, c, order_fields);
    c.at_floor = o.has("at_floor") && o["at_floor"].boolean();
    if (o.has("curved")) c.curved = o["curved"].boolean();
    if (o.has("local_slopes")) {
      for (const JsonValue& x : o["local_slopes"].array()) c.local_slopes.push_back(x.number_or_nan());
    }
  }
  for (const JsonValue& r : j["reference_spread"].array()) {
    read_json_fields(r, s.reference_spread.emplace_back(), spread_fields);
  }
  for (const JsonValue& r : j["stability"].array()) read_json_fields(r, s.stability.emplace_back(), stability_fields);
  return s;
}

}  // namespace

void write_study_json(JsonWriter& j, const WorkPrecisionStudy& s) {
  j.begin_object();
  write_json_fields(j, s, study_fields);
  j.key("ladder").objects(s.ladder, [&](const LadderPoint& p) { write_json_fields(j, p, ladder_fields); });
  j.key("orders").objects(s.orders, [&](const ConvergenceOrder& o) {
    write_json_fields(j, o, order_fields);
    j.key("at_floor").value(o.at_floor);
    j.key("curved").value(o.curved);
    j.key("local_slopes").values(o.local_slopes);
  });
  j.key("reference_spread").objects(s.reference_spread, [&](const Study::Spread& r) {
    write_json_fields(j, r, spread_fields);
  });
  j.key("stability").objects(s.stability, [&](const StabilityRow& r) {
    write_json_fields(j, r, stability_fields);
    j.key("blowup_gershgorin_omega_dt").value(s.omega_gershgorin * r.blowup_dt);
  });
  j.end_object();
}

std::string numerics_json(const NumericsRecord& record) {
  const WorkPrecisionOptions& options = record.options;
  std::ostringstream json_text;
  JsonWriter j(json_text);
  j.begin_object();
  j.key("kind").value("shellfrag numerics");
  j.key("written_by").value(written_by());
  j.key("command").value(record.command);
  j.key("options").begin_object();
  write_json_fields(j, options, option_fields);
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
      read_json_fields(doc["options"], r.options, option_fields);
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
