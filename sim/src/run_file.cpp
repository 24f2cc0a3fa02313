#include "shellfrag/sim/run_file.hpp"

#include <algorithm>
#include <fstream>
#include <span>

#include "shellfrag/compare/mass_sample_hdf5.hpp"
#include "shellfrag/core/atomic_file.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/file_guards.hpp"
#include "shellfrag/core/number_text.hpp"
#include "shellfrag/core/version.hpp"
#include "shellfrag/io/h5.hpp"

namespace shellfrag::sim {
namespace {

using I64 = std::vector<std::int64_t>;

void write_series(h5::Group& parent, std::string_view name, const Observables& obs, std::span<const double> values,
                  std::string_view unit) {
  h5::Group g = parent.create_group(name);
  g.write("step", std::span<const std::int64_t>(obs.step));
  g.write("time", std::span<const double>(obs.time));
  g.write("value", values);
  g.set_attribute("unit", unit);
}

void write_series(h5::Group& parent, std::string_view name, const Observables& obs,
                  std::span<const std::int64_t> values) {
  h5::Group g = parent.create_group(name);
  g.write("step", std::span<const std::int64_t>(obs.step));
  g.write("time", std::span<const double>(obs.time));
  g.write("value", values);
}

// Per triangle: the fragment of its three nodes, or -1 when a crack runs through it.
I64 triangle_fragments(const SimulationResult& r) {
  I64 out;
  out.reserve(r.mesh.triangles.size());
  const auto& f = r.fragments.node_fragment;
  for (const auto& t : r.mesh.triangles) {
    const std::int32_t a = f[t[0]], b = f[t[1]], c = f[t[2]];
    out.push_back(a == b && b == c ? a : -1);
  }
  return out;
}

std::string xdmf_text(const std::string& h5_name, const SimulationResult& r) {
  const std::size_t n = r.mesh.positions.size(), nt = r.mesh.triangles.size();
  auto item = [&](const std::string& path, const std::string& dims, const std::string& type) {
    return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + type + "\" Precision=\"8\" Format=\"HDF\">" +
           h5_name + ":" + path + "</DataItem>";
  };
  const std::string ns = std::to_string(n), nts = std::to_string(nt);
  // The two states are one temporal collection (t = 0 and t = end_time): ParaView's default
  // reader (Xdmf3ReaderS) would draw two grids of a domain as pieces of one dataset, the final
  // shell on top of the crack map.
  auto grid = [&](const std::string& name, double time, const std::string& geometry) {
    return "   <Grid Name=\"" + name + "\" GridType=\"Uniform\">\n" + "    <Time Value=\"" + shortest_decimal(time) +
           "\"/>\n" + "    <Topology TopologyType=\"Triangle\" NumberOfElements=\"" + nts + "\">" +
           item("/connectivity/triangles", nts + " 3", "Int") + "</Topology>\n" +
           "    <Geometry GeometryType=\"XYZ\">" + item(geometry, ns + " 3", "Float") + "</Geometry>\n" +
           "    <Attribute Name=\"fragment\" AttributeType=\"Scalar\" Center=\"Cell\">" +
           item("/connectivity/triangle_fragment", nts, "Int") + "</Attribute>\n" +
           "    <Attribute Name=\"node_fragment\" AttributeType=\"Scalar\" Center=\"Node\">" +
           item("/particles/shell/fragment", ns, "Int") + "</Attribute>\n" +
           "    <Attribute Name=\"mass\" AttributeType=\"Scalar\" Center=\"Node\">" +
           item("/particles/shell/mass", ns, "Float") + "</Attribute>\n   </Grid>\n";
  };
  return std::string("<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n") +
         "  <Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
         grid("initial (crack map: fragment id per triangle, -1 = crack)", 0.0, "/particles/shell/initial_position") +
         grid("final", r.end_time, "/particles/shell/final_position") + "  </Grid>\n </Domain>\n</Xdmf>\n";
}

}  // namespace

std::filesystem::path xdmf_path(const std::filesystem::path& run_file) {
  auto p = run_file;
  p.replace_extension(".xdmf");
  return p;
}

void require_run_file_name(const std::filesystem::path& path, std::string_view named_as) {
  require_output_extension(path, named_as, "a run file is HDF5 (with an .xdmf sidecar)", {".h5", ".hdf5"});
}

MassSample fragment_sample(const SimulationResult& result, const RunInfo& info) {
  MassSample sample;
  sample.masses = result.fragments.mass;
  sample.unit = "kg";
  sample.total_mass = result.total_mass;
  sample.resolution_limit = *std::min_element(result.node_mass.begin(), result.node_mass.end());
  sample.provenance = {{"origin", "shellfrag simulate (DEM, Wittel et al. PRE 71, 016108)"},
                       {"scene", info.scene_file},
                       {"seed", std::to_string(info.seed)},
                       {"nodes", std::to_string(result.mesh.positions.size())},
                       {"command", info.command}};
  return sample;
}

namespace {

// The H5MD 1.1 header.
void write_h5md(h5::File& file) {
  h5::Group h5md = file.create_group("h5md");
  const I64 version{1, 1};
  h5md.set_attribute("version", std::span<const std::int64_t>(version));
  h5::Group author = h5md.create_group("author");
  author.set_attribute("name", std::string_view("shellfrag"));
  h5::Group creator = h5md.create_group("creator");
  creator.set_attribute("name", std::string_view("shellfrag"));
  creator.set_attribute("version", written_by());
}

// /particles/shell: positions at t = 0 and at the end, masses, areas, fragments, snapshots.
void write_particles(h5::File& file, const SimulationResult& r) {
  const std::size_t n = r.mesh.positions.size();
  h5::Group shell = file.create_group("particles/shell");
  h5::Group box = shell.create_group("box");
  box.set_attribute("dimension", std::int64_t{3});
  box.set_attribute("boundary", std::string_view("none"));
  std::vector<double> initial(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) initial[3 * i + d] = r.mesh.positions[i][d];
  }
  shell.write("initial_position", std::span<const double>(initial), {n, 3});
  shell.write("final_position", std::span<const double>(r.final_position), {n, 3});
  shell.write("mass", std::span<const double>(r.node_mass));
  shell.write("area", std::span<const double>(r.mesh.node_area));
  const I64 fragment(r.fragments.node_fragment.begin(), r.fragments.node_fragment.end());
  shell.write("fragment", std::span<const std::int64_t>(fragment));
  if (!r.snapshots.step.empty()) {
    h5::Group position = shell.create_group("position");
    position.write("step", std::span<const std::int64_t>(r.snapshots.step));
    position.write("time", std::span<const double>(r.snapshots.time));
    position.write("value", std::span<const double>(r.snapshots.position), {r.snapshots.step.size(), n, 3});
  }
}

// /observables: the time series, H5MD style (step, time, value).
void write_observables(h5::File& file, const SimulationResult& r) {
  h5::Group obs = file.create_group("observables");
  const Observables& o = r.observables;
  write_series(obs, "kinetic_energy", o, o.kinetic, "J");
  write_series(obs, "elastic_energy", o, o.elastic, "J");
  write_series(obs, "pressure_work", o, o.pressure_work, "J");
  if (!o.bending.empty()) write_series(obs, "bending_energy", o, o.bending, "J");  // with bending only
  if (!o.angular.empty()) write_series(obs, "angular_energy", o, o.angular, "J");  // with angular springs only
  if (!o.plate.empty()) write_series(obs, "plate_energy", o, o.plate, "J");        // plate scenes only
  write_series(obs, "dissipated_energy", o, o.dissipated, "J");
  write_series(obs, "broken_spring_energy", o, o.broken, "J");
  write_series(obs, "energy_residual", o, o.residual, "J");
  write_series(obs, "volume", o, o.volume, "m^3");
  write_series(obs, "relative_volume_change", o, o.dv, "1");
  write_series(obs, "largest_fragment_mass", o, o.largest_fragment, "kg");
  write_series(obs, "max_intact_strain", o, o.max_strain, "1");
  write_series(obs, "intact_springs", o, o.intact);
}

// /connectivity: springs, triangles and each triangle's fragment (-1 across a crack).
void write_connectivity(h5::File& file, const SimulationResult& r) {
  h5::Group conn = file.create_group("connectivity");
  I64 springs, triangles;
  for (const auto& s : r.mesh.springs) springs.insert(springs.end(), {s[0], s[1]});
  for (const auto& t : r.mesh.triangles) triangles.insert(triangles.end(), {t[0], t[1], t[2]});
  conn.write("springs", std::span<const std::int64_t>(springs), {r.mesh.springs.size(), 2});
  conn.write("triangles", std::span<const std::int64_t>(triangles), {r.mesh.triangles.size(), 3});
  const I64 tf = triangle_fragments(r);
  conn.write("triangle_fragment", std::span<const std::int64_t>(tf));
  conn.set_attribute("particles_group", std::string_view("/particles/shell"));
}

// /springs (per spring) and /breaks (one row per break, in time order).
void write_springs_and_breaks(h5::File& file, const SimulationResult& r) {
  h5::Group springs = file.create_group("springs");
  springs.write("rest_length", std::span<const double>(r.mesh.rest_length));
  springs.write("dual_length", std::span<const double>(r.mesh.dual_length));
  springs.write("stiffness", std::span<const double>(r.stiffness));
  const I64 intact(r.intact.begin(), r.intact.end());
  springs.write("intact", std::span<const std::int64_t>(intact));
  h5::Group breaks = file.create_group("breaks");
  I64 step, spring;
  std::vector<double> time, strain;
  for (const auto& b : r.breaks) {
    step.push_back(b.step);
    spring.push_back(b.spring);
    time.push_back(b.time);
    strain.push_back(b.strain);
  }
  breaks.write("step", std::span<const std::int64_t>(step));
  breaks.write("time", std::span<const double>(time));
  breaks.write("spring", std::span<const std::int64_t>(spring));
  breaks.write("strain", std::span<const double>(strain));
}

// /parameters: the resolved scene, seed, command and the stability estimate.
void write_parameters(h5::File& file, const SimulationResult& r, const RunInfo& info) {
  h5::Group parameters = file.create_group("parameters");
  parameters.set_attribute("scene", info.resolved_scene);
  parameters.set_attribute("scene_file", info.scene_file);
  parameters.set_attribute("seed", static_cast<std::int64_t>(info.seed));
  parameters.set_attribute("written_by", written_by());
  parameters.set_attribute("command", info.command);
  h5::Group stability = parameters.create_group("stability");
  stability.set_attribute("omega_max_power_iteration", r.stability.power_omega);
  stability.set_attribute("omega_max_gershgorin_bound", r.stability.gershgorin_omega);
  stability.set_attribute("power_iterations", r.stability.iterations);
  stability.set_attribute("limit_dt_central_difference", r.stability.limit_dt());
  stability.set_attribute("max_dt_integrator", r.stable_dt);
  stability.set_attribute("dt", r.dt);
}

// /run: timings, steps, stop reason and the derived physical constants.
void write_run_attributes(h5::File& file, const SimulationResult& r, const RunInfo& info) {
  h5::Group run = file.create_group("run");
  run.set_attribute("wall_time_s", r.wall_seconds);
  run.set_attribute("stepping_time_s", r.stepping_seconds);
  run.set_attribute("steps", r.steps);
  run.set_attribute("steps_per_second", static_cast<double>(r.steps) / r.wall_seconds);
  run.set_attribute("end_time", r.end_time);
  run.set_attribute("dt", r.dt);
  run.set_attribute("stop_reason", r.stop_reason);
  if (r.gas_escaped_time) run.set_attribute("gas_escaped_time", *r.gas_escaped_time);
  run.set_attribute("threads", static_cast<std::int64_t>(info.threads));
  run.set_attribute("total_mass", r.total_mass);
  run.set_attribute("initial_velocity", r.initial_velocity);
  run.set_attribute("affine_elastic_constant_C", r.affine_c);
  run.set_attribute("breathing_omega", r.breathing_omega);
  run.set_attribute("damping_gamma", r.damping.gamma);  // [kg/s] per spring or node, as used
  run.set_attribute("damping_ratio", r.damping.ratio);  // zeta of the breathing mode
  run.set_attribute("damping_rate", r.damping.rate);    // 2 zeta omega [1/s]
}

// /fragments: the fragment-mass sample every compare tool reads.
void write_fragments(h5::File& file, const SimulationResult& r, const RunInfo& info) {
  h5::Group fragments = file.create_group("fragments");
  write_mass_sample(fragments, fragment_sample(r, info));
  fragments.write("node_count", std::span<const std::int64_t>(r.fragments.node_count));
}

}  // namespace

void write_run_file(const std::filesystem::path& path, const SimulationResult& r, const RunInfo& info) {
  AtomicFile out(path);
  AtomicFile sidecar(xdmf_path(path));
  {
    h5::File file = h5::File::create(out.temp_path(), path.string());
    file.set_attribute("written_by", written_by());
    file.set_attribute("shellfrag_kind", std::string_view("simulation run"));
    write_h5md(file);
    write_particles(file, r);
    write_observables(file, r);
    write_connectivity(file, r);
    write_springs_and_breaks(file, r);
    write_parameters(file, r, info);
    write_run_attributes(file, r, info);
    write_fragments(file, r, info);
    file.close();
  }
  {
    std::ofstream xdmf(sidecar.temp_path());
    xdmf << xdmf_text(path.filename().string(), r);
    xdmf.close();
    if (!xdmf) throw InputError(sidecar.final_path().string() + ": cannot write");
  }
  AtomicFile* const both[] = {&out, &sidecar};
  AtomicFile::commit_together(both);
}

}  // namespace shellfrag::sim
