#pragma once
// The long C++ work of a binding (reading a file, fitting, simulating) runs with the GIL
// released, so that other Python threads go on meanwhile.
#include <pybind11/pybind11.h>

#include <utility>

namespace shellfrag::python {

// Calls `work` with the GIL released and returns what it returns; `work` must touch no Python
// object.
template <typename Work>
auto without_gil(Work&& work) {
  pybind11::gil_scoped_release unlocked;
  return std::forward<Work>(work)();
}

}  // namespace shellfrag::python
