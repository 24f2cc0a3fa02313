// shellfrag._core: the C++ libraries of shellfrag for Python (pybind11). Our exceptions become
// Python exceptions with the same one-line messages: Error (a RuntimeError) and below it
// InputError, UsageError and NumericalError.
#include <pybind11/pybind11.h>

#include <string>

#include "bindings.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "shellfrag's C++ libraries (use the package `shellfrag`, which documents them)";
  // Translators are tried newest first: the base class is registered first.
  static py::exception<shellfrag::Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception<shellfrag::InputError>(m, "InputError", error.ptr());
  py::register_exception<shellfrag::UsageError>(m, "UsageError", error.ptr());
  py::register_exception<shellfrag::NumericalError>(m, "NumericalError", error.ptr());
  m.attr("__version__") = std::string(shellfrag::version());
  m.attr("written_by") = shellfrag::written_by();
  shellfrag::python::add_fit(m);
  shellfrag::python::add_scan(m);
  shellfrag::python::add_simulate(m);
  shellfrag::python::add_file_readers(m);
  shellfrag::python::add_match(m);
}
