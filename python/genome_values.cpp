#include "python/genome_values.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <pybind11/numpy.h>

#include "body/genome_fields.hpp"
#include "python/arrays.hpp"

namespace springbok::python {

namespace {

// ------------------------------------------------------------ to Python

template <class T>
py::array copy_array(const std::vector<T>& v) {
  return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

struct ToDict {
  py::dict out;
  void operator()(const char* name, double v) { out[name] = v; }
  void operator()(const char* name, const std::vector<std::uint8_t>& v) {   // the only bytes are flags
    out[name] = copy_array(v).attr("astype")("bool");
  }
  template <class T>
  void operator()(const char* name, const std::vector<T>& v) { out[name] = copy_array(v); }
};

py::array gait_vector(const GaitGenome& g) {
  std::vector<double> genes;
  genes.reserve(3 * g.k.size() + 1);
  for (const auto* column : {&g.k, &g.b, &g.c}) genes.insert(genes.end(), column->begin(), column->end());
  genes.push_back(g.omega);
  return take_array(std::move(genes), {static_cast<py::ssize_t>(genes.size())});
}

// ------------------------------------------------------------ from Python

std::string field_argument(std::string_view argument, const char* name) {
  return std::string(argument) + "['" + name + "']";
}

template <class T>
std::vector<T> integers_within(const IndexArray& a, const std::string& argument, std::int64_t lo, std::int64_t hi) {
  std::vector<T> out(static_cast<std::size_t>(a.size()));
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    const std::int64_t v = a.data()[i];
    if (v < lo || v > hi)
      throw std::invalid_argument(argument + ": element " + std::to_string(i) + " is " + std::to_string(v) +
                                  ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out[static_cast<std::size_t>(i)] = static_cast<T>(v);
  }
  return out;
}

// ids and innovation numbers use all 64 bits (a hidden node's top bit is
// set): an unsigned array is taken as it is, a signed one must not be negative
std::vector<std::uint64_t> id_vector(py::handle value, const std::string& argument) {
  const py::array raw = py::module_::import("numpy").attr("asarray")(value);
  if (raw.dtype().kind() != 'u')
    return integers_within<std::uint64_t>(index_array(raw, argument, {kAny}), argument, 0,
                                          std::numeric_limits<std::int64_t>::max());
  if (raw.ndim() != 1)
    throw std::invalid_argument(argument + ": expected an array of shape (n,), got " + std::to_string(raw.ndim()) +
                                " dimensions");
  const auto ids = py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>::ensure(raw);
  return {ids.data(), ids.data() + ids.size()};
}

struct FromDict {
  py::dict in;
  std::string argument;
  std::string keys;   // the kind's, for messages

  py::object item(const char* name) const {
    if (!in.contains(name))
      throw std::invalid_argument(argument + ": no '" + name + "' (this kind's genome has " + keys + ")");
    return in[name];
  }
  void operator()(const char* name, double& v) {
    v = double_array(item(name), field_argument(argument, name), {}).data()[0];
  }
  void operator()(const char* name, std::vector<double>& v) {
    const DoubleArray a = double_array(item(name), field_argument(argument, name), {kAny});
    v.assign(a.data(), a.data() + a.size());
  }
  void operator()(const char* name, std::vector<std::int32_t>& v) {
    const std::string where = field_argument(argument, name);
    v = integers_within<std::int32_t>(index_array(item(name), where, {kAny}), where,
                                      std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max());
  }
  void operator()(const char* name, std::vector<std::uint64_t>& v) { v = id_vector(item(name), field_argument(argument, name)); }
  void operator()(const char* name, std::vector<std::uint8_t>& v) {
    const BoolArray a = bool_array(item(name), field_argument(argument, name), {kAny});
    v.assign(a.data(), a.data() + a.size());
  }
};

struct KeyList {
  std::string text;
  std::vector<std::string> names;
  template <class T>
  void operator()(const char* name, T&) {
    text += (text.empty() ? "" : ", ") + std::string(name);
    names.emplace_back(name);
  }
};

template <class G>
KeyList keys_of() {
  G g;
  KeyList keys;
  genome_fields(g, keys);
  return keys;
}

template <class G>
G genome_from_dict(py::handle value, std::string_view argument) {
  const KeyList keys = keys_of<G>();
  if (!py::isinstance<py::dict>(value))
    throw std::invalid_argument(std::string(argument) + ": expected a dict with " + keys.text + ", got " +
                                std::string(py::str(py::type::of(value).attr("__name__"))));
  const py::dict d = py::reinterpret_borrow<py::dict>(value);
  for (const auto& [key, unused] : d) {
    const std::string name = py::str(key);
    if (std::find(keys.names.begin(), keys.names.end(), name) == keys.names.end())
      throw std::invalid_argument(std::string(argument) + ": unknown key '" + name + "' (this kind's genome has " +
                                  keys.text + ")");
  }
  G g;
  FromDict read{d, std::string(argument), keys.text};
  genome_fields(g, read);
  return g;
}

GaitGenome gait_from_vector(py::handle value, const GaitGenome& like, std::string_view argument) {
  const std::size_t n = like.k.size();
  const DoubleArray a = double_array(value, argument, {static_cast<py::ssize_t>(3 * n + 1)});
  const double* p = a.data();
  GaitGenome g;
  g.k.assign(p, p + n), g.b.assign(p + n, p + 2 * n), g.c.assign(p + 2 * n, p + 3 * n);
  g.omega = p[3 * n];
  return g;
}

}  // namespace

py::object genome_to_python(const Genome& genome) {
  return std::visit(
      [](const auto& g) -> py::object {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, GaitGenome>) {
          return gait_vector(g);
        } else {
          ToDict out;
          genome_fields(g, out);
          return out.out;
        }
      },
      genome);
}

Genome genome_from_python(py::handle value, const Genome& like, std::string_view argument) {
  return std::visit(
      [&](const auto& l) -> Genome {
        using G = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<G, GaitGenome>)
          return gait_from_vector(value, l, argument);
        else
          return genome_from_dict<G>(value, argument);
      },
      like);
}

}  // namespace springbok::python
