#pragma once
// numpy arrays over our vectors without a copy: the vector moves into a capsule that the array
// owns, so a 10^6-node position table is handed to Python as it is.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace shellfrag::python {

namespace py = pybind11;

// A 1-D array (or of `shape`, row-major, when given) that owns `values`.
template <typename T>
py::array_t<T> to_numpy(std::vector<T>&& values, std::vector<py::ssize_t> shape = {}) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  if (shape.empty()) shape = {static_cast<py::ssize_t>(owned->size())};
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

// A copy for the small tables built field by field (fragment tables, log bins).
template <typename T, typename Row, typename Field>
py::array_t<T> column(const std::vector<Row>& rows, Field field) {
  std::vector<T> values;
  values.reserve(rows.size());
  for (const auto& row : rows) values.push_back(static_cast<T>(field(row)));
  return to_numpy(std::move(values));
}

}  // namespace shellfrag::python
