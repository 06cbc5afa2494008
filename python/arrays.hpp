// numpy arrays in and out. Arguments are checked before any C++ sees them:
// a wrong shape, dtype or a NaN is refused with a ValueError naming the
// argument. Arrays out own their C++ buffer (no copy).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string_view>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace springbok::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using BoolArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;

inline constexpr py::ssize_t kAny = -1;  // a dimension of any length

// `value` as a float64 array of `shape` (kAny: any length; an empty shape: a
// scalar is refused), every element finite unless `finite` is false.
DoubleArray double_array(py::handle value, std::string_view argument, std::initializer_list<py::ssize_t> shape,
                         bool finite = true);
// `value` as an integer array of `shape`: floats and bools are refused.
IndexArray index_array(py::handle value, std::string_view argument, std::initializer_list<py::ssize_t> shape);
// `value` as a bool array of `shape`: only bool (or 0/1 integer) arrays.
BoolArray bool_array(py::handle value, std::string_view argument, std::initializer_list<py::ssize_t> shape);

// An (n, 3) copy of three vectors of n: a state's x, y, z as positions.
py::array_t<double> interleaved(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z);

// A numpy array of `shape` over `values`, which it takes over (no copy).
template <class T>
py::array_t<T> take_array(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), free_when_done);
}

}  // namespace springbok::python
