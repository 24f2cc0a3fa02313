// read_sample(), read_run(), read_experiment(): our files back as numpy arrays, through the
// readers the commands use (compare/mass_sample_io, report/report_inputs), so Python sees
// what `fit` and `report` see.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "shellfrag/compare/mass_sample_io.hpp"
#include "shellfrag/report/report_inputs.hpp"
#include "without_gil.hpp"

namespace shellfrag::python {
namespace {

py::dict sample_dict(MassSample&& s) {
  py::dict d;
  d["masses"] = to_numpy(std::move(s.masses));
  d["unit"] = s.unit;
  d["total_mass"] = s.total_mass;
  d["resolution_limit"] = s.resolution_limit;
  py::dict provenance;
  for (const auto& [key, value] : s.provenance) provenance[py::str(key)] = value;
  d["provenance"] = provenance;
  return d;
}

py::dict series_dict(report::Series&& s) {
  return py::dict(py::arg("time") = to_numpy(std::move(s.time)), py::arg("value") = to_numpy(std::move(s.value)));
}

py::dict file_dict(const report::InputFile& f) {
  return py::dict(py::arg("path") = f.path, py::arg("bytes") = f.bytes, py::arg("sha256") = f.sha256,
                  py::arg("written_by") = f.written_by, py::arg("command") = f.command);
}

}  // namespace

void add_file_readers(py::module_& m) {
  m.def(
      "read_sample",
      [](const std::string& path, const std::string& group, const std::string& column) {
        SampleFile file = without_gil([&] { return read_mass_sample(path, {group, column}); });
        py::dict d = sample_dict(std::move(file.sample));
        d["format"] = std::string(format_name(file.format));
        d["written_by"] = file.written_by;
        return d;
      },
      py::arg("path"), py::arg("group"), py::arg("column"), "A mass sample file (see shellfrag.read_sample).");

  m.def(
      "read_run",
      [](const std::string& path) {
        report::ModelInput r = without_gil([&] { return report::read_model(path); });
        py::dict d = sample_dict(std::move(r.sample));
        d["file"] = file_dict(r.file);
        d["load_kind"] = r.load_kind;
        d["load"] = r.load;
        d["seed"] = r.seed;
        d["nodes"] = r.nodes;
        d["springs"] = r.springs;
        d["wall_time_s"] = r.wall_time_s;
        d["scene"] = r.scene;
        d["affine_elastic_constant_C"] = r.affine_c;
        const auto nodes = static_cast<py::ssize_t>(r.nodes);
        d["initial_positions"] = to_numpy(std::move(r.positions), {nodes, 3});
        d["final_positions"] = r.final_positions.empty()
                                   ? py::object(py::none())
                                   : py::object(to_numpy(std::move(r.final_positions), {nodes, 3}));
        d["node_fragment"] = to_numpy(std::move(r.node_fragment));
        d["break_time"] = to_numpy(std::move(r.break_time));
        py::dict observables;
        observables["kinetic_energy"] = series_dict(std::move(r.kinetic));
        observables["elastic_energy"] = series_dict(std::move(r.elastic));
        observables["pressure_work"] = series_dict(std::move(r.pressure_work));
        observables["dissipated_energy"] = series_dict(std::move(r.dissipated));
        observables["broken_spring_energy"] = series_dict(std::move(r.broken_energy));
        observables["relative_volume_change"] = series_dict(std::move(r.dv));
        observables["intact_springs"] = series_dict(std::move(r.intact_springs));
        d["observables"] = observables;
        return d;
      },
      py::arg("path"), "A run file of shellfrag simulate (see shellfrag.read_run).");

  m.def(
      "read_experiment",
      [](const std::string& path) {
        report::ExperimentInput e = without_gil([&] { return report::read_experiment(path); });
        py::dict d = sample_dict(std::move(e.sample));
        d["file"] = file_dict(e.file);
        d["settings"] = e.settings;
        d["synthetic"] = e.synthetic;
        const imaging::ExperimentMetadata& m = e.metadata;
        const auto stated = [](const std::optional<double>& v) { return v ? py::object(py::float_(*v)) : py::none(); };
        d["experiment"] = py::dict(
            py::arg("loading") = std::string(imaging::name_of(m.loading)),
            py::arg("drop_height_m") = stated(m.drop_height_m),
            py::arg("hole_diameter_mm") = stated(m.hole_diameter_mm), py::arg("egg_mass_g") = stated(m.egg_mass_g),
            py::arg("egg_length_mm") = stated(m.egg_length_mm), py::arg("egg_width_mm") = stated(m.egg_width_mm),
            py::arg("eggs") = m.eggs ? py::object(py::int_(*m.eggs)) : py::none());
        py::list images;
        for (auto& image : e.images) {
          images.append(py::dict(py::arg("name") = image.name, py::arg("file") = image.file,
                                 py::arg("fragments") = image.fragments, py::arg("dust_count") = image.dust_count,
                                 py::arg("dpi") = image.dpi, py::arg("masses") = to_numpy(std::move(image.masses)),
                                 py::arg("total_px") = image.total_px));
        }
        d["images"] = images;
        return d;
      },
      py::arg("path"), "An experiment file of shellfrag scan (see shellfrag.read_experiment).");
}

}  // namespace shellfrag::python
