#include "shellfrag/sweep/criticality_json.hpp"

#include <cmath>
#include <sstream>

#include "shellfrag/core/csv_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/json_writer.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"

namespace shellfrag::sweep {
namespace {

void write_mean(JsonWriter& j, const char* name, const MeanWithError& m) {
  j.key(name).begin_object();
  j.key("mean").value(m.mean);
  j.key("error").value(m.error);
  j.key("count").value(m.count);
  j.end_object();
}

void write_line(JsonWriter& j, const char* name, const LineFit& f) {
  j.key(name).begin_object();
  j.key("slope").value(f.slope);
  j.key("slope_err").value(f.slope_err);
  j.key("intercept").value(f.intercept);
  j.key("r2").value(f.r2);
  j.key("points").value(f.points);
  j.key("x_low").value(f.points > 0 ? f.x_low : NAN);
  j.key("x_high").value(f.points > 0 ? f.x_high : NAN);
  j.end_object();
}

void write_exponent(JsonWriter& j, const char* name, double value, const BootstrapSpread& s, double paper) {
  j.key(name).begin_object();
  j.key("value").value(value);
  j.key("error").value(s.sd);
  j.key("low").value(s.low);
  j.key("high").value(s.high);
  j.key("replicates").value(s.replicates);
  j.key("paper").value(paper);
  j.end_object();
}

std::string transition_criterion(const CriticalOptions& copt) {
  return "abrupt if <Mmax/Mtot> drops by >= " + shortest_decimal(copt.jump) +
         " between two control values x_i < x_j with (x_j - x_i) / ((x_i + x_j) / 2) <= " +
         shortest_decimal(copt.max_step) +
         "; unresolved if only a wider step between neighbours drops that much; "
         "continuous otherwise";
}

// Derived tables: their provenance is criticality.json beside them.
std::string provenance(const std::string& command) {
  return "# derived from criticality.json; " + written_by() + "; " + command + "\n";
}

void write_options(JsonWriter& j, const CriticalityAnalysis& a, const CriticalityOptions& o) {
  const CriticalPoint& fit = a.fit;
  const CollapseOptions& col = a.collapse_options;
  const CriticalOptions& copt = o.critical;
  // The resolved options, so that the numbers can be reproduced from this file alone.
  j.key("options").begin_object();
  j.key("bracket").value(o.bracket_text.empty() ? std::string("automatic") : o.bracket_text);
  j.key("window").value(std::isfinite(copt.window) ? shortest_decimal(copt.window) : std::string("inf"));
  j.key("bootstrap").value(o.bootstrap);
  j.key("seed").value(static_cast<std::int64_t>(o.seed));
  j.key("bins_per_decade").value(o.bins_per_decade);
  j.key("min_nodes").value(o.min_nodes);
  j.key("tau_max_u").value(o.tau_max_u);
  j.key("jump").value(copt.jump);
  j.key("max_step").value(copt.max_step);
  j.key("min_decades").value(col.min_decades);
  j.key("min_tau_decades").value(col.min_tau_decades);
  j.key("branches").value(fit.both_branches ? "both (from the transition kind)" : "upper (from the transition kind)");
  j.end_object();
}

void write_controls(JsonWriter& j, const CriticalityAnalysis& a) {
  j.key("controls").objects(a.averages, [&](const auto& c) {
    j.key("control").value(c.control);
    j.key("events").value(c.events);
    write_mean(j, "largest_fraction", c.largest_fraction);
    write_mean(j, "second_fraction", c.second_fraction);
    write_mean(j, "average_mass", c.average_mass);
    write_mean(j, "fragments", c.fragments);
  });
}

void write_critical_point(JsonWriter& j, const CriticalityAnalysis& a, sim::Loading loading) {
  const CriticalPoint& fit = a.fit;
  const CriticalBootstrap& boot = a.bootstrap;
  const auto paper = [&](const char* name) { return paper_exponent(name, loading); };
  j.key("critical").begin_object();
  j.key("value").value(fit.critical);
  j.key("error").value(a.critical_error);
  j.key("bootstrap_error").value(boot.critical.sd);
  j.key("grid_resolution").value(fit.grid_resolution);
  j.key("low").value(boot.critical.low);
  j.key("high").value(boot.critical.high);
  j.key("method").value(fit.both_branches ? "straightest log <Mmax/Mtot> vs log|X0 - Xc| on both sides of Xc"
                                          : "straightest log <Mmax/Mtot> vs log(X0 - Xc) above Xc");
  j.key("both_branches").value(fit.both_branches);
  j.key("bracket_low").value(fit.bracket_low);
  j.key("bracket_high").value(fit.bracket_high);
  j.key("at_bracket_edge").value(fit.at_bracket_edge);
  j.key("peak_second_fraction").value(fit.peak_second);
  j.key("peak_average_mass").value(fit.peak_average_mass);
  j.key("scan_c").values(fit.scan_c);
  j.key("scan_ssr").values(fit.scan_ssr);
  j.end_object();
  j.key("exponents").begin_object();
  write_exponent(j, "alpha", fit.alpha, boot.alpha, paper("alpha"));
  write_exponent(j, "beta", fit.beta, boot.beta, paper("beta"));
  write_exponent(j, "gamma", fit.gamma, boot.gamma, paper("gamma"));
  write_exponent(j, "gamma_below", fit.gamma_below, boot.gamma_below, NAN);
  j.end_object();
  j.key("lines").begin_object();
  write_line(j, "largest_above", fit.largest_above);
  write_line(j, "largest_below", fit.largest_below);
  write_line(j, "mass_above", fit.mass_above);
  write_line(j, "mass_below", fit.mass_below);
  j.end_object();
}

void write_transition(JsonWriter& j, const CriticalityAnalysis& a, const CriticalOptions& copt) {
  const CriticalPoint& fit = a.fit;
  j.key("transition").begin_object();
  j.key("kind").value(transition_name(fit.transition));
  j.key("criterion").value(transition_criterion(copt));
  j.key("largest_drop").value(fit.largest_drop);
  j.key("realization_drop").begin_object();
  j.key("mean").value(a.jumps.drop.mean);
  j.key("error").value(a.jumps.drop.error);
  j.key("seeds").value(a.jumps.drop.count);
  j.key("largest").value(a.jumps.largest);
  j.key("definition")
      .value(
          "per seed, the largest drop of its own Mmax/Mtot between two of its control values within the "
          "criterion's step; mean over seeds (about 1: each shell jumps; small: each comes apart gradually)");
  j.end_object();
  j.key("drop_low").value(fit.largest_drop_low);
  j.key("drop_high").value(fit.largest_drop_high);
  j.key("drop_sigma").value(fit.largest_drop_sigma);
  j.key("window_drop").value(fit.window_drop);
  j.key("window_drop_low").value(fit.window_drop_low);
  j.key("window_drop_high").value(fit.window_drop_high);
  j.end_object();
}

void write_collapse(JsonWriter& j, const CriticalityAnalysis& a, sim::Loading loading) {
  const DataCollapse& collapse = a.collapse;
  const CollapseBootstrap& collapse_boot = a.collapse_bootstrap;
  const CollapseOptions& col = a.collapse_options;
  const auto paper = [&](const char* name) { return paper_exponent(name, loading); };
  j.key("collapse").begin_object();
  j.key("delta").value(collapse.delta);
  j.key("delta_error").value(collapse_boot.delta_sd);
  j.key("tau").value(collapse.tau);
  j.key("tau_error").value(collapse_boot.tau_sd);
  j.key("cutoff_b").value(collapse.cutoff_b);
  j.key("quality").value(collapse.quality);
  j.key("overlaps").value(collapse.overlaps);
  j.key("curves_used").value(collapse.curves_used);
  j.key("min_decades").value(col.min_decades);
  j.key("delta_reason").value(collapse.delta_reason);
  j.key("tau_reason").value(collapse.tau_reason);
  j.key("tau_decades").value(collapse.tau_decades);
  j.key("tau_points").value(collapse.tau_points);
  j.key("tau_replicates").value(collapse_boot.tau_replicates);
  j.key("replicates").value(collapse_boot.replicates);
  j.key("min_mass_fraction").value(col.min_mass);
  j.key("tau_max_u").value(col.tau_max_u);
  j.key("paper_delta").value(paper("delta"));
  j.key("paper_tau").value(paper("tau"));
  j.key("curves").objects(collapse.curves, [&](const auto& c) {
    j.key("control").value(c.control);
    j.key("average_mass").value(c.average_mass);
    j.key("events").value(c.events);
    j.key("used").value(c.used);
    j.key("u").values(c.u);
    j.key("density").values(c.density);
  });
  j.end_object();
}

void write_tau_mle(JsonWriter& j, const CriticalityAnalysis& a) {
  const auto& mle = a.mle.fit;
  j.key("tau_mle").begin_object();
  j.key("control").value(a.mle.control);
  j.key("method").value("bounded power law on [min_mass, M] (m/Mtot), first curve in the scaling regime");
  if (mle) {
    j.key("tau").value(mle->tau);
    j.key("tau_err").value(mle->tau_err);
    j.key("xmin").value(mle->xmin);
    j.key("xmax").value(mle->xmax);
    j.key("n_tail").value(mle->n_tail);
    j.key("ks").value(mle->ks);
    j.key("warning").value(a.mle.warning);
  } else {
    j.key("error").value(a.mle.error);
  }
  j.end_object();
}

}  // namespace

std::string criticality_json(const SweepResults& results, const CriticalityAnalysis& a, const CriticalityOptions& o,
                             const CriticalityRecordSource& source) {
  const CriticalBootstrap& boot = a.bootstrap;
  std::ostringstream text;
  JsonWriter j(text);
  j.begin_object();
  j.key("written_by").value(written_by());
  j.key("command").value(source.command);
  j.key("folder").value(source.folder);
  write_options(j, a, o);
  j.key("files").begin_array();
  for (const auto& e : results.events) j.value(e.file.filename().string());
  j.end_array();
  j.key("load").value(sim::loading_name(results.loading));
  j.key("control").value(sim::load_symbol(results.loading));
  j.key("unit").value(sim::load_unit(results.loading));
  j.key("nodes").value(results.nodes);
  j.key("run_files").value(results.events.size());
  j.key("missing_tasks").value(results.missing_tasks);
  j.key("bootstrap_replicates").value(o.bootstrap);
  j.key("seed").value(static_cast<std::int64_t>(o.seed));
  j.key("bootstrap_note").value(boot.no_error_reason);
  j.key("collapse_bootstrap_note").value(a.collapse_bootstrap.no_error_reason);
  write_controls(j, a);
  write_critical_point(j, a, results.loading);
  write_transition(j, a, o.critical);
  write_collapse(j, a, results.loading);
  write_tau_mle(j, a);
  j.end_object();
  text << '\n';
  return text.str();
}

std::string criticality_controls_csv(const CriticalityAnalysis& a, const std::string& command) {
  std::ostringstream csv;
  csv << provenance(command);
  csv << "control,events,largest_fraction,largest_fraction_err,second_fraction,second_fraction_err,"
         "average_mass,average_mass_err,fragments,fragments_err\n";
  for (const auto& c : a.averages) {
    csv << csv_number(c.control) << ',' << c.events << ',' << csv_number(c.largest_fraction.mean) << ','
        << csv_number(c.largest_fraction.error) << ',' << csv_number(c.second_fraction.mean) << ','
        << csv_number(c.second_fraction.error) << ',' << csv_number(c.average_mass.mean) << ','
        << csv_number(c.average_mass.error) << ',' << csv_number(c.fragments.mean) << ','
        << csv_number(c.fragments.error) << '\n';
  }
  return csv.str();
}

std::string criticality_collapse_csv(const CriticalityAnalysis& a, const std::string& command) {
  std::ostringstream ccsv;
  ccsv << provenance(command) << "control,average_mass,u,density,used\n";
  for (const auto& c : a.collapse.curves)
    for (std::size_t i = 0; i < c.u.size(); ++i)
      ccsv << csv_number(c.control) << ',' << csv_number(c.average_mass) << ',' << csv_number(c.u[i]) << ','
           << csv_number(c.density[i]) << ',' << (c.used ? 1 : 0) << '\n';
  return ccsv.str();
}

namespace {

MeanWithError read_mean(const JsonValue& v) {
  return {v["mean"].number_or_nan(), v["error"].number_or_nan(), static_cast<std::size_t>(v["count"].number())};
}

LineFit read_line(const JsonValue& v) {
  LineFit f;
  f.slope = v["slope"].number_or_nan();
  f.slope_err = v["slope_err"].number_or_nan();
  f.intercept = v["intercept"].number_or_nan();
  f.r2 = v["r2"].number_or_nan();
  f.points = static_cast<std::size_t>(v["points"].number());
  f.x_low = v["x_low"].number_or_nan();
  f.x_high = v["x_high"].number_or_nan();
  return f;
}

std::vector<double> read_numbers(const JsonValue& v) {
  std::vector<double> out;
  for (const auto& x : v.array()) out.push_back(x.number_or_nan());
  return out;
}

// An exponent's value into the fit, its spread into the bootstrap.
void read_exponent(const JsonValue& v, double& value, BootstrapSpread& spread) {
  value = v["value"].number_or_nan();
  spread.sd = v["error"].number_or_nan();
  if (v.has("low")) spread.low = v["low"].number_or_nan();
  if (v.has("high")) spread.high = v["high"].number_or_nan();
  if (v.has("replicates")) spread.replicates = static_cast<std::size_t>(v["replicates"].number());
}

TransitionKind transition_named(const std::string& name) {
  if (const auto kind = value_in(transition_names, name)) return *kind;
  throw InputError("transition.kind '" + name + "': not abrupt, continuous or unresolved");
}

void read_critical_point(const JsonValue& doc, CriticalityAnalysis& a) {
  const JsonValue& c = doc["critical"];
  CriticalPoint& fit = a.fit;
  fit.critical = c["value"].number_or_nan();
  a.critical_error = c["error"].number_or_nan();
  fit.bracket_low = c["bracket_low"].number();
  fit.bracket_high = c["bracket_high"].number();
  fit.at_bracket_edge = c["at_bracket_edge"].boolean();
  fit.peak_second = c["peak_second_fraction"].number_or_nan();
  fit.peak_average_mass = c["peak_average_mass"].number_or_nan();
  fit.scan_c = read_numbers(c["scan_c"]);
  fit.scan_ssr = read_numbers(c["scan_ssr"]);
  if (c.has("both_branches")) fit.both_branches = c["both_branches"].boolean();
  if (c.has("grid_resolution")) fit.grid_resolution = c["grid_resolution"].number_or_nan();
  if (c.has("bootstrap_error")) a.bootstrap.critical.sd = c["bootstrap_error"].number_or_nan();
  const JsonValue& e = doc["exponents"];
  read_exponent(e["alpha"], fit.alpha, a.bootstrap.alpha);
  read_exponent(e["beta"], fit.beta, a.bootstrap.beta);
  read_exponent(e["gamma"], fit.gamma, a.bootstrap.gamma);
  read_exponent(e["gamma_below"], fit.gamma_below, a.bootstrap.gamma_below);
  const JsonValue& lines = doc["lines"];
  fit.largest_above = read_line(lines["largest_above"]);
  fit.largest_below = read_line(lines["largest_below"]);
  fit.mass_above = read_line(lines["mass_above"]);
  fit.mass_below = read_line(lines["mass_below"]);
}

void read_transition(const JsonValue& doc, CriticalityRecord& r) {
  const JsonValue& t = doc["transition"];
  r.analysis.fit.transition = transition_named(t["kind"].string());
  r.criterion = t["criterion"].string();
  r.analysis.fit.largest_drop = t["largest_drop"].number_or_nan();
  if (t.has("realization_drop")) {  // written since the per-realization drop exists
    const JsonValue& d = t["realization_drop"];
    r.analysis.jumps.drop = {d["mean"].number_or_nan(), d["error"].number_or_nan(),
                             static_cast<std::size_t>(d["seeds"].number_or_nan() > 0 ? d["seeds"].number() : 0.0)};
    r.analysis.jumps.largest = d["largest"].number_or_nan();
  }
}

void read_collapse(const JsonValue& doc, CriticalityAnalysis& a) {
  const JsonValue& c = doc["collapse"];
  a.collapse.delta = c["delta"].number_or_nan();
  a.collapse_bootstrap.delta_sd = c["delta_error"].number_or_nan();
  a.collapse.tau = c["tau"].number_or_nan();
  a.collapse_bootstrap.tau_sd = c["tau_error"].number_or_nan();
  for (const auto& v : c["curves"].array()) {
    CollapseCurve curve;
    curve.control = v["control"].number();
    curve.average_mass = v["average_mass"].number_or_nan();
    curve.u = read_numbers(v["u"]);
    curve.density = read_numbers(v["density"]);
    if (v.has("used")) curve.used = v["used"].boolean();
    a.collapse.curves.push_back(std::move(curve));
  }
  if (!doc.has("tau_mle")) return;
  const JsonValue& m = doc["tau_mle"];
  if (m.has("control")) a.mle.control = m["control"].number_or_nan();
  if (m.has("tau") && std::isfinite(m["tau"].number_or_nan())) {
    BoundedPowerLawFit f;
    f.tau = m["tau"].number();
    f.tau_err = m["tau_err"].number_or_nan();
    a.mle.fit = f;
  } else if (m.has("error")) {
    a.mle.error = m["error"].string();
  }
}

}  // namespace

CriticalityRecord criticality_record(const SweepResults& results, const CriticalityAnalysis& analysis,
                                     const CriticalityOptions& options, const std::string& folder) {
  CriticalityRecord r;
  r.folder = folder;
  r.loading = results.loading;
  r.nodes = results.nodes;
  r.run_files = results.events.size();
  r.bootstrap_replicates = options.bootstrap;
  r.criterion = transition_criterion(options.critical);
  r.analysis = analysis;
  return r;
}

CriticalityRecord read_criticality_record(const JsonValue& doc, const std::string& source) {
  try {
    CriticalityRecord r;
    const std::string load = doc["load"].string();
    const auto loading = value_in(sim::loading_names, load);
    if (!loading) throw InputError("load '" + load + "': not pressure or impact");
    r.loading = *loading;
    if (doc.has("folder")) r.folder = doc["folder"].string();
    r.nodes = static_cast<std::int64_t>(doc["nodes"].number());
    r.run_files = static_cast<std::size_t>(doc["run_files"].number());
    r.bootstrap_replicates = static_cast<std::size_t>(doc["bootstrap_replicates"].number());
    for (const auto& v : doc["controls"].array()) {
      ControlAverage c;
      c.control = v["control"].number();
      c.events = static_cast<std::size_t>(v["events"].number());
      c.largest_fraction = read_mean(v["largest_fraction"]);
      c.second_fraction = read_mean(v["second_fraction"]);
      c.average_mass = read_mean(v["average_mass"]);
      c.fragments = read_mean(v["fragments"]);
      r.analysis.averages.push_back(c);
    }
    read_critical_point(doc, r.analysis);
    read_transition(doc, r);
    read_collapse(doc, r.analysis);
    return r;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

}  // namespace shellfrag::sweep
