// C++ errors as Python exceptions, their messages unchanged:
//   SceneError, ConfigError, std::invalid_argument -> ValueError (file:line:col: key: problem)
//   a scene or config file that cannot be opened -> OSError (FileNotFoundError, ...)
//   RunFileError                                 -> springbok.RunFileError, an OSError
//   Diverged                                     -> springbok.DivergedError, a RuntimeError
//   std::bad_alloc                               -> MemoryError, saying what happened
// Anything else pybind11 turns into RuntimeError: nothing aborts the interpreter.
#include "python/errors.hpp"

#include "core/error_text.hpp"
#include "core/file_text.hpp"
#include "core/scene.hpp"
#include "evolution/config_file.hpp"
#include "io/run_file_error.hpp"
#include "python/bindings.hpp"

namespace springbok::python {

namespace {

PyObject* diverged_type = nullptr;
PyObject* run_file_type = nullptr;

void set_os_error(int error_number, const char* message) {
  // OSError(errno, text) makes the subclass Python has for that errno
  py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(PyExc_OSError, "is", error_number, message));
  if (error) PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
}

void translate(std::exception_ptr pending) {
  try {
    std::rethrow_exception(pending);
  } catch (const UnopenedFile& e) {   // a scene or config file's
    set_os_error(e.error_number(), dynamic_cast<const std::exception&>(e).what());
  } catch (const FileError& e) {
    set_os_error(e.error_number(), e.what());
  } catch (const Diverged& e) {
    py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(diverged_type, "s", e.what()));
    if (!error) return;
    PyObject_SetAttrString(error.ptr(), "time", py::float_(e.time()).ptr());
    PyErr_SetObject(diverged_type, error.ptr());
  } catch (const RunFileError& e) {
    PyErr_SetString(run_file_type, e.what());
  } catch (const SceneError& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const ConfigError& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::bad_alloc& e) {
    PyErr_SetString(PyExc_MemoryError, error_text(e).c_str());
  }
}

}  // namespace

void bind_errors(py::module_& m) {
  diverged_type = PyErr_NewExceptionWithDoc(
      "springbok.DivergedError",
      "A simulation left its bounds (a node too far or too fast, or energy made by the integrator) and has no "
      "result. .time is the simulated time it was caught at [s]; the message says why.",
      PyExc_RuntimeError, nullptr);
  run_file_type = PyErr_NewExceptionWithDoc(
      "springbok.RunFileError",
      "A run file (evolve --out) that cannot be read: not springbok's, of another format version, or damaged. "
      "The message names the file and the problem.",
      PyExc_OSError, nullptr);
  m.add_object("DivergedError", py::handle(diverged_type));
  m.add_object("RunFileError", py::handle(run_file_type));
  py::register_exception_translator(&translate);
}

}  // namespace springbok::python
