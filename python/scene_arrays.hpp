// Scene.from_arrays: numpy arrays and keyword arguments, written as a scene's
// TOML text and parsed, so they get the scene file's checks and messages.
#pragma once

#include <pybind11/pybind11.h>

#include "core/scene.hpp"

namespace springbok::python {

namespace py = pybind11;

Scene scene_from_arrays(py::handle positions, py::handle masses, py::handle springs, const py::kwargs& settings);

extern const char* const kFromArraysDoc;

}  // namespace springbok::python
