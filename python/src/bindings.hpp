#pragma once
// The parts of the extension module `shellfrag._core`, one concept per file; the Python
// package (shellfrag/__init__.py) wraps them into the documented API.
#include <pybind11/pybind11.h>

namespace shellfrag::python {

void add_fit(pybind11::module_& m);           // fit_binding.cpp
void add_scan(pybind11::module_& m);          // scan_binding.cpp
void add_simulate(pybind11::module_& m);      // simulate_binding.cpp
void add_file_readers(pybind11::module_& m);  // file_readers_binding.cpp
void add_match(pybind11::module_& m);         // match_binding.cpp

}  // namespace shellfrag::python
