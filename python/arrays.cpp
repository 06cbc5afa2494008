#include "python/arrays.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace springbok::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string wanted_text(std::initializer_list<py::ssize_t> shape) {
  std::string s = "(";
  std::size_t d = 0;
  for (py::ssize_t n : shape) s += (d++ ? ", " : "") + (n == kAny ? std::string("n") : std::to_string(n));
  return s + (shape.size() == 1 ? ",)" : ")");
}

void check_shape(const py::array& a, std::string_view argument, std::initializer_list<py::ssize_t> shape) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  py::ssize_t d = 0;
  for (py::ssize_t n : shape) ok = ok && (n == kAny || (d < a.ndim() && a.shape(d) == n)), ++d;
  if (!ok)
    throw std::invalid_argument(std::string(argument) + ": expected an array of shape " + wanted_text(shape) +
                                ", got shape " + shape_text(a));
}

py::array as_numpy(py::handle value, std::string_view argument) {
  try {
    return py::module_::import("numpy").attr("asarray")(value);
  } catch (py::error_already_set& e) {
    throw std::invalid_argument(std::string(argument) + ": not an array (" + e.what() + ")");
  }
}

// numpy's kind letter: 'f' float, 'i'/'u' integer, 'b' bool, 'O' object, ...
char kind_of(const py::array& a) { return a.dtype().kind(); }

// `a`, unless its kind is not among `kinds`: then the error says `wanted`
const py::array& of_kind(const py::array& a, std::string_view kinds, std::string_view argument, std::string_view wanted) {
  if (kinds.find(kind_of(a)) == std::string_view::npos)
    throw std::invalid_argument(std::string(argument) + ": expected " + std::string(wanted) + ", got dtype " +
                                std::string(py::str(a.dtype())));
  return a;
}

}  // namespace

DoubleArray double_array(py::handle value, std::string_view argument, std::initializer_list<py::ssize_t> shape,
                         bool finite) {
  const py::array raw = of_kind(as_numpy(value, argument), "fiu", argument, "numbers");
  check_shape(raw, argument, shape);
  DoubleArray a = DoubleArray::ensure(raw);
  if (finite) {
    const double* p = a.data();
    for (py::ssize_t i = 0; i < a.size(); ++i)
      if (!std::isfinite(p[i]))
        throw std::invalid_argument(std::string(argument) + ": element " + std::to_string(i) + " is " +
                                    (std::isnan(p[i]) ? "NaN" : "infinite") + ", not a finite number");
  }
  return a;
}

IndexArray index_array(py::handle value, std::string_view argument, std::initializer_list<py::ssize_t> shape) {
  const py::array raw = of_kind(as_numpy(value, argument), "iu", argument, "integers");
  check_shape(raw, argument, shape);
  return IndexArray::ensure(raw);
}

BoolArray bool_array(py::handle value, std::string_view argument, std::initializer_list<py::ssize_t> shape) {
  const py::array raw = of_kind(as_numpy(value, argument), "biu", argument, "booleans");
  check_shape(raw, argument, shape);
  if (kind_of(raw) != 'b') {
    const IndexArray ints = IndexArray::ensure(raw);
    for (py::ssize_t i = 0; i < ints.size(); ++i)
      if (ints.data()[i] != 0 && ints.data()[i] != 1)
        throw std::invalid_argument(std::string(argument) + ": element " + std::to_string(i) + " is " +
                                    std::to_string(ints.data()[i]) + ", not a boolean (0 or 1)");
  }
  return BoolArray::ensure(raw);
}

py::array_t<double> interleaved(const std::vector<double>& x, const std::vector<double>& y,
                                const std::vector<double>& z) {
  std::vector<double> xyz(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xyz[3 * i] = x[i], xyz[3 * i + 1] = y[i], xyz[3 * i + 2] = z[i];
  return take_array(std::move(xyz), {static_cast<py::ssize_t>(x.size()), 3});
}

}  // namespace springbok::python
