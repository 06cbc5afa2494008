// springbok.Scene: a scene read from a file or TOML text, or made of numpy
// arrays, with the checks and messages of the command line (core/scene.cpp).
// Scene.from_arrays writes the arrays as a scene's text and parses that, so an
// array scene is refused or accepted exactly as its file would be, and
// to_toml() gives a file `springbok simulate` runs to the same bits.
#include <filesystem>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/scene.hpp"
#include "core/scene_writer.hpp"
#include "core/step.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/scene_arrays.hpp"

namespace springbok::python {

namespace {

Scene from_file(const std::filesystem::path& path) { return load_scene_file(path.string()); }

Scene from_toml(const std::string& text, const std::string& source) { return parse_scene(text, source); }

// every mass's or spring's value of one attribute, as a numpy array
template <class Item, class Get>
py::array_t<double> column(const std::vector<Item>& items, std::size_t width, Get get) {
  std::vector<double> values;
  values.reserve(items.size() * width);
  for (const Item& item : items) get(item, values);
  if (width == 1) return take_array(std::move(values), {static_cast<py::ssize_t>(items.size())});
  return take_array(std::move(values), {static_cast<py::ssize_t>(items.size()), static_cast<py::ssize_t>(width)});
}

py::array_t<double> positions(const Scene& s) {
  return column(s.spec.masses, 3, [](const MassSpec& m, auto& v) { v.insert(v.end(), m.position.begin(), m.position.end()); });
}

py::array_t<double> velocities(const Scene& s) {
  return column(s.spec.masses, 3, [](const MassSpec& m, auto& v) { v.insert(v.end(), m.velocity.begin(), m.velocity.end()); });
}

py::array_t<std::int64_t> spring_ends(const Scene& s) {
  py::array_t<std::int64_t> ends({static_cast<py::ssize_t>(s.spec.springs.size()), py::ssize_t{2}});
  auto e = ends.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.spec.springs.size(); ++i) e(i, 0) = s.spec.springs[i].a, e(i, 1) = s.spec.springs[i].b;
  return ends;
}

std::string repr(const Scene& s) {
  return "<springbok.Scene " + s.source + ": " + std::to_string(s.spec.masses.size()) + " masses, " +
         std::to_string(s.spec.springs.size()) + " springs, " + std::string(integrator_name(s.spec.sim.integrator)) +
         ">";
}

void bind_spring_columns(py::class_<Scene>& scene) {
#define SPRINGBOK_SPRING_COLUMN(type, member, key, fallback, bound, material, need, what)                       \
  scene.def_property_readonly(                                                                                 \
      key, [](const Scene& s) { return column(s.spec.springs, 1, [](const SpringSpec& p, auto& v) { v.push_back(p.member); }); }, \
      "each spring's " what " (a copy)");
  SPRINGBOK_SPRING_FIELDS(SPRINGBOK_SPRING_COLUMN)
#undef SPRINGBOK_SPRING_COLUMN
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene> scene(m, "Scene",
                          "A spring-mass scene (docs/SCENES.md): masses, springs, simulation and ground settings. "
                          "Immutable; every array property is a copy.");
  scene.def_static("from_file", &from_file, py::arg("path"),
                   "Reads a scene TOML file. Raises OSError when it cannot be read and ValueError "
                   "(\"file:line:column: key: problem\") when it is not a valid scene.");
  scene.def_static("from_toml", &from_toml, py::arg("text"), py::arg("source") = "<string>",
                   "Parses a scene from TOML text; `source` names it in messages.");
  scene.def_static("from_arrays", &scene_from_arrays, py::arg("positions"), py::arg("masses"), py::arg("springs"),
                   kFromArraysDoc);
  scene.def("to_toml", [](const Scene& s, const std::string& name, const std::string& description) {
              return write_scene(s.spec, name, description);
            },
            py::arg("name") = "scene", py::arg("description") = "",
            "The scene as a TOML file's text, every mass and spring explicit: `springbok simulate` runs it to the "
            "same bits as springbok.simulate runs this scene.");
  scene.def_property_readonly("source", [](const Scene& s) { return s.source; }, "where it came from");
  scene.def_property_readonly("text", [](const Scene& s) { return s.text; }, "the TOML text it was parsed from");
  scene.def_property_readonly("warnings", [](const Scene& s) { return s.warnings; });
  scene.def_property_readonly("n_masses", [](const Scene& s) { return s.spec.masses.size(); });
  scene.def_property_readonly("n_springs", [](const Scene& s) { return s.spec.springs.size(); });
  scene.def_property_readonly("dt", [](const Scene& s) { return s.spec.sim.dt; }, "time step [s], resolved");
  scene.def_property_readonly("duration", [](const Scene& s) { return s.spec.sim.duration; }, "[s]");
  scene.def_property_readonly("omega", [](const Scene& s) { return s.spec.sim.omega; }, "breathing frequency [rad/s]");
  scene.def_property_readonly("integrator", [](const Scene& s) { return std::string(integrator_name(s.spec.sim.integrator)); });
  scene.def_property_readonly("ground", [](const Scene& s) { return s.spec.ground.enabled; }, "whether it has a ground");
  scene.def_property_readonly("stability_limit", [](const Scene& s) { return s.stability_limit; },
                              "the integrator's largest stable dt at the initial state [s]");
  scene.def_property_readonly("positions", &positions, "initial positions, (n_masses, 3) [m]");
  scene.def_property_readonly("velocities", &velocities, "initial velocities, (n_masses, 3) [m/s]");
  scene.def_property_readonly("mass", [](const Scene& s) { return column(s.spec.masses, 1, [](const MassSpec& p, auto& v) { v.push_back(p.mass); }); },
                              "each mass [kg]");
  scene.def_property_readonly("spring_ends", &spring_ends, "each spring's two mass indices, (n_springs, 2)");
  bind_spring_columns(scene);
  scene.def("__repr__", &repr);
}

}  // namespace springbok::python
