// springbok.Simulation: a scene stepped from Python, a few steps at a time,
// with its springs' rest lengths and breathing set between the calls (a
// closed-loop controller's actuation). The stepping is core/stepper.hpp's,
// the body of run()'s loop, so n steps here are the bits `simulate` makes.
#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/scene.hpp"
#include "core/simd_target.hpp"
#include "core/step.hpp"
#include "core/stepper.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/errors.hpp"
#include "python/run_settings.hpp"

namespace springbok::python {

namespace {

struct Simulation {
  std::unique_ptr<Stepper> stepper;
  bool raise_on_divergence = false;
  // true while step() runs without the GIL: nothing else may touch the stepper then
  bool stepping = false;

  Stepper& use(const char* what) {
    if (stepping)
      throw std::runtime_error(std::string("Simulation.") + what + ": the simulation is stepping in another thread");
    return *stepper;
  }
};

struct SimulationArguments {
  RunSettings settings;
  bool energy = true, raise_on_divergence = false;
};

Simulation make(const Scene& scene_in, const SimulationArguments& a) {
  Scene scene = scene_in;
  Model model = prepare(scene, a.settings);
  RunOptions options = run_options(a.settings);
  options.track_energy = a.energy;
  return {std::make_unique<Stepper>(std::move(model), initial_state(scene.spec), scene.spec.springs, options),
          a.raise_on_divergence};
}

// ---------------------------------------------------------------------------
// stepping

// Marks a simulation busy for as long as it lives.
struct Busy {
  explicit Busy(bool& flag) : flag_(flag) { flag_ = true; }
  ~Busy() { flag_ = false; }
  bool& flag_;
};

// Steps in chunks, each without the GIL, so that Ctrl-C stops a long call
// between two of them (KeyboardInterrupt; the state is a whole step's).
std::string step(Simulation& sim, std::int64_t n) {
  Stepper& s = sim.use("step");
  if (n < 0) throw std::invalid_argument("n: must be >= 0 (steps), got " + std::to_string(n));
  if (s.diverged())
    throw Diverged(s.cause() + "; a diverged simulation takes no more steps", s.state().t);
  for (std::int64_t left = n; left > 0 && !s.diverged();) {
    const std::int64_t chunk = std::min<std::int64_t>(left, kProgressSteps);
    {
      const Busy busy(sim.stepping);
      py::gil_scoped_release free;
      s.step(static_cast<std::uint64_t>(chunk));
    }
    left -= chunk;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  if (s.diverged() && sim.raise_on_divergence) throw Diverged(s.cause(), s.state().t);
  return s.diverged() ? "diverged" : "ok";
}

// ---------------------------------------------------------------------------
// the state as numpy arrays

// A read-only array over one of the state's vectors, which never move: it
// follows the steps and keeps the simulation alive.
py::array view_of(const std::vector<double>& values, py::handle owner) {
  py::array_t<double> a({static_cast<py::ssize_t>(values.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                        values.data(), owner);
  // numpy's own flag, not setflags(): a controller reads these every control step
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::dict energy(Simulation& sim) {
  Stepper& s = sim.use("energy");
  const LedgerSample e = s.energy();
  py::dict d;
  d["t"] = e.t;
  d["kinetic"] = e.terms.kinetic;
  d["gravity"] = e.terms.gravity;
  d["spring"] = e.terms.spring;
  d["ground"] = e.terms.ground;
  d["total"] = e.terms.total();
  if (s.tracks_energy()) d["dissipated"] = e.dissipated, d["actuation"] = e.actuation;
  return d;
}

// ---------------------------------------------------------------------------
// actuation

template <class Get>
py::array_t<double> spring_column(const Simulation& sim, Get get) {
  const std::vector<SpringSpec>& springs = sim.stepper->springs();
  std::vector<double> values(springs.size());
  std::transform(springs.begin(), springs.end(), values.begin(), get);
  return take_array(std::move(values), {static_cast<py::ssize_t>(values.size())});
}

// The springs an actuation names: all, or an integer array of spring indices.
std::vector<std::size_t> springs_named(py::handle springs, std::size_t n_springs) {
  std::vector<std::size_t> which;
  if (springs.is_none()) {
    for (std::size_t s = 0; s < n_springs; ++s) which.push_back(s);
    return which;
  }
  const IndexArray indices = index_array(springs, "springs", {kAny});
  for (py::ssize_t i = 0; i < indices.size(); ++i) {
    const std::int64_t s = indices.data()[i];
    if (s < 0 || static_cast<std::size_t>(s) >= n_springs)
      throw std::invalid_argument("springs: element " + std::to_string(i) + " is " + std::to_string(s) +
                                  ", not a spring index (the simulation has " + std::to_string(n_springs) +
                                  " springs)");
    which.push_back(static_cast<std::size_t>(s));
  }
  return which;
}

// `values` (one per named spring, or one number for all of them) into `member` of those springs
void put(py::handle values, const char* argument, const std::vector<std::size_t>& which,
         double SpringSpec::*member, std::vector<SpringSpec>& springs) {
  if (values.is_none()) return;
  const auto count = static_cast<py::ssize_t>(which.size());
  py::object array = py::module_::import("numpy").attr("asarray")(values);
  if (array.attr("ndim").cast<int>() == 0) array = py::module_::import("numpy").attr("broadcast_to")(array, count);
  const DoubleArray v = double_array(array, argument, {count});
  for (py::ssize_t i = 0; i < count; ++i) springs[which[i]].*member = v.data()[i];
}

void set_actuation(Simulation& sim, py::handle springs, py::handle rest, py::handle b, py::handle c) {
  Stepper& s = sim.use("set_actuation");
  if (rest.is_none() && b.is_none() && c.is_none())
    throw std::invalid_argument("set_actuation: give rest, b or c (or several)");
  const std::vector<std::size_t> which = springs_named(springs, s.model().n_springs);
  std::vector<SpringSpec> next = s.springs();
  put(rest, "rest", which, &SpringSpec::rest, next);
  put(b, "b", which, &SpringSpec::amplitude, next);
  put(c, "c", which, &SpringSpec::phase, next);
  s.set_springs(std::move(next), which);
}

// ---------------------------------------------------------------------------

constexpr const char* kSimulationDoc = R"(Simulation(scene, *, dt=None, integrator="", allow_unstable_dt=False, threads=0, simd="", energy=True, raise_on_divergence=False)

A scene stepped a few steps at a time, for a controller in the loop: read
the state (positions, velocities, com, energy) and set each spring's
actuation (set_actuation: rest length, breathing amplitude b and phase c)
between calls of step(n). The scene's own breathing, L0(t) = rest (1 + b
sin(omega t + c)) ramped in over breathing_ramp, is the case where nothing
is set. n steps here give the bits springbok.simulate's run gives after n
steps, whatever the chunks.
  dt [s], integrator, allow_unstable_dt: override the scene's, as simulate
  threads, simd: as simulate (the same kernels)
  energy: keep the energy ledger: its divergence check (energy the
    integrator made) and energy()'s dissipated and actuation terms
  raise_on_divergence: step() raises springbok.DivergedError when a step
    diverges, instead of returning "diverged"
The scene's duration plays no part: the simulation steps while asked.)";

constexpr const char* kStepDoc = R"(step(n) -> "ok" or "diverged"

Advances n steps of dt (the GIL released; Ctrl-C stops it between chunks
of 4096 steps). A step that leaves the run's bounds (a node too far or too
fast, or, with energy, energy the integrator made) ends the call there:
status becomes "diverged", cause says why, t is when, and the state is that
step's. With raise_on_divergence it raises DivergedError (.time [s]).
Stepping a diverged simulation raises DivergedError.)";

constexpr const char* kSetActuationDoc = R"(set_actuation(springs=None, *, rest=None, b=None, c=None)

Sets the named springs' actuation from the next step on: each spring's
rest length is L0(t) = rest (1 + ramp(t) b sin(omega t + c)) (omega and the
breathing ramp are the scene's).
  springs: integer indices of the springs set (n,), or None: all springs
  rest: L0_init, rest length without breathing [m], > 0
  b: breathing amplitude [-], |b| < 1 (0: a fixed rest length)
  c: breathing phase [rad]
Each is an array of one value per named spring, or one number for all; an
argument left None keeps those springs' values. Nothing changes when any
value is refused (ValueError naming the argument or the spring).
Changing a rest length at a stretched spring does work on it: the energy
ledger counts its jump as actuation.)";

// a read-only view of one of the state's vectors as property `name`
void def_view(py::class_<Simulation>& c, const char* name, const std::vector<double> State::*member, const char* doc) {
  c.def_property_readonly(
      name, [member](py::object self) { return view_of(self.cast<Simulation&>().stepper->state().*member, self); }, doc);
}

void bind_state(py::class_<Simulation>& c) {
  def_view(c, "x", &State::x, "positions along x [m] (n_masses,): a read-only view that follows the steps");
  def_view(c, "y", &State::y, "positions along y [m] (n_masses,): a read-only view that follows the steps");
  def_view(c, "z", &State::z, "positions along z [m] (n_masses,): a read-only view that follows the steps");
  def_view(c, "vx", &State::vx, "velocities along x [m/s] (n_masses,): a read-only view that follows the steps");
  def_view(c, "vy", &State::vy, "velocities along y [m/s] (n_masses,): a read-only view that follows the steps");
  def_view(c, "vz", &State::vz, "velocities along z [m/s] (n_masses,): a read-only view that follows the steps");
  c.def_property_readonly("positions", [](const Simulation& s) {
    const State& st = s.stepper->state();
    return interleaved(st.x, st.y, st.z);
  }, "positions [m] (n_masses, 3): a copy of the current state (x, y, z are views)");
  c.def_property_readonly("velocities", [](const Simulation& s) {
    const State& st = s.stepper->state();
    return interleaved(st.vx, st.vy, st.vz);
  }, "velocities [m/s] (n_masses, 3): a copy of the current state (vx, vy, vz are views)");
  c.def_property_readonly("com", [](const Simulation& s) {
    const Vec3 com = center_of_mass(s.stepper->model(), s.stepper->state());
    return take_array(std::vector<double>{com[0], com[1], com[2]}, {3});
  }, "centre of mass [m] (3,)");
  c.def_property_readonly("t", [](const Simulation& s) { return s.stepper->state().t; }, "simulated time [s]");
  c.def("energy", &energy,
        "The current state's energy terms [J] as a dict: kinetic, gravity, spring, ground, total, and t [s]; "
        "with the ledger (energy=True) also dissipated (by damping, drag, friction, dashpots) and actuation "
        "(work done by breathing and set_actuation) since the start.");
}

void bind_actuation(py::class_<Simulation>& c) {
  c.def("set_actuation", &set_actuation, py::arg("springs") = py::none(), py::kw_only(),
        py::arg("rest") = py::none(), py::arg("b") = py::none(), py::arg("c") = py::none(), kSetActuationDoc);
  c.def_property_readonly("rest", [](const Simulation& s) { return spring_column(s, [](const SpringSpec& p) { return p.rest; }); },
                          "each spring's rest length without breathing, L0_init [m] (n_springs,): a copy");
  c.def_property_readonly("b", [](const Simulation& s) { return spring_column(s, [](const SpringSpec& p) { return p.amplitude; }); },
                          "each spring's breathing amplitude [-] (n_springs,): a copy");
  c.def_property_readonly("c", [](const Simulation& s) { return spring_column(s, [](const SpringSpec& p) { return p.phase; }); },
                          "each spring's breathing phase [rad] (n_springs,): a copy");
}

void bind_report(py::class_<Simulation>& c) {
  c.def_property_readonly("status", [](const Simulation& s) { return s.stepper->diverged() ? "diverged" : "ok"; },
                          "\"ok\", or \"diverged\" once a step left the bounds");
  c.def_property_readonly("cause", [](const Simulation& s) { return s.stepper->cause(); },
                          "why it diverged (with the mass and the time); empty while it has not");
  c.def_property_readonly("steps", [](const Simulation& s) { return s.stepper->steps(); }, "steps taken");
  c.def_property_readonly("dt", [](const Simulation& s) { return s.stepper->model().sim.dt; }, "time step [s]");
  c.def_property_readonly("omega", [](const Simulation& s) { return s.stepper->model().sim.omega; },
                          "breathing frequency [rad/s]");
  c.def_property_readonly("integrator", [](const Simulation& s) {
    return std::string(integrator_name(s.stepper->model().sim.integrator));
  });
  c.def_property_readonly("simd", [](const Simulation& s) { return std::string(simd_target_name(s.stepper->simd())); },
                          "the SIMD target the kernels run");
  c.def_property_readonly("n_masses", [](const Simulation& s) { return s.stepper->model().n_masses; });
  c.def_property_readonly("n_springs", [](const Simulation& s) { return s.stepper->model().n_springs; });
  c.def("__repr__", [](const Simulation& s) {
    return "<springbok.Simulation t = " + std::to_string(s.stepper->state().t) + " s, " +
           (s.stepper->diverged() ? "diverged" : "ok") + ">";
  });
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation> c(m, "Simulation", kSimulationDoc);
  c.def(py::init([](const Scene& scene, std::optional<double> dt, const std::string& integrator, bool allow_unstable_dt,
                    int threads, const std::string& simd, bool energy, bool raise_on_divergence) {
          SimulationArguments a;
          a.settings = {{.dt = dt, .duration = std::nullopt, .integrator = integrator, .allow_unstable_dt = allow_unstable_dt}, threads, simd};
          a.energy = energy, a.raise_on_divergence = raise_on_divergence;
          return make(scene, a);
        }),
        py::arg("scene"), py::kw_only(), py::arg("dt") = py::none(), py::arg("integrator") = "",
        py::arg("allow_unstable_dt") = false, py::arg("threads") = 0, py::arg("simd") = "", py::arg("energy") = true,
        py::arg("raise_on_divergence") = false);
  c.def("step", &step, py::arg("n") = 1, kStepDoc);
  bind_state(c);
  bind_actuation(c);
  bind_report(c);
}

}  // namespace springbok::python
