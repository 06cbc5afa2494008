#include "python/frames.hpp"

#include <pybind11/stl.h>

#include "core/model.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "python/arrays.hpp"

namespace springbok::python {

Frames::Frames(const Model& model, bool velocities) : keep_velocities(velocities), masses(model.n_masses) {}

void Frames::on_frame(const Model& model, const State& state, const LedgerSample& ledger) {
  ++count;
  t.push_back(state.t);
  for (std::size_t i = 0; i < masses; ++i) positions.insert(positions.end(), {state.x[i], state.y[i], state.z[i]});
  if (keep_velocities)
    for (std::size_t i = 0; i < masses; ++i) velocities.insert(velocities.end(), {state.vx[i], state.vy[i], state.vz[i]});
  const Vec3 c = center_of_mass(model, state);
  com.insert(com.end(), c.begin(), c.end());
  kinetic.push_back(ledger.terms.kinetic);
  gravity.push_back(ledger.terms.gravity);
  spring.push_back(ledger.terms.spring);
  ground.push_back(ledger.terms.ground);
  dissipated.push_back(ledger.dissipated);
  actuation.push_back(ledger.actuation);
}

SimulationResult make_result(const Model& model, const RunResult& run, Frames&& f) {
  SimulationResult r;
  r.run = run;
  r.masses = model.n_masses, r.springs = model.n_springs, r.dt = model.sim.dt;
  r.integrator = std::string(integrator_name(model.sim.integrator));
  const auto frames = static_cast<py::ssize_t>(f.count), n = static_cast<py::ssize_t>(f.masses);
  std::vector<double> total(f.kinetic.size());
  for (std::size_t k = 0; k < total.size(); ++k) total[k] = f.kinetic[k] + f.gravity[k] + f.spring[k] + f.ground[k];
  r.times = take_array(std::move(f.t), {frames});
  r.positions = take_array(std::move(f.positions), {frames, n, 3});
  r.velocities = f.keep_velocities ? py::object(take_array(std::move(f.velocities), {frames, n, 3})) : py::none();
  r.com = take_array(std::move(f.com), {frames, 3});
  py::dict ledger;
  ledger["kinetic"] = take_array(std::move(f.kinetic), {frames});
  ledger["gravity"] = take_array(std::move(f.gravity), {frames});
  ledger["spring"] = take_array(std::move(f.spring), {frames});
  ledger["ground"] = take_array(std::move(f.ground), {frames});
  ledger["total"] = take_array(std::move(total), {frames});
  ledger["dissipated"] = take_array(std::move(f.dissipated), {frames});
  ledger["actuation"] = take_array(std::move(f.actuation), {frames});
  r.ledger = ledger;
  return r;
}

namespace {

py::tuple vec(const Vec3& v) { return py::make_tuple(v[0], v[1], v[2]); }

py::dict energy_report(const EnergyReport& e) {
  py::dict d;
  d["initial"] = e.initial, d["final"] = e.final, d["max_rel_drift"] = e.max_rel_drift;
  d["max_created"] = e.max_created, d["dissipated"] = e.dissipated, d["actuation"] = e.actuation;
  return d;
}

bool diverged(const SimulationResult& r) { return r.run.status == RunStatus::diverged; }

}  // namespace

void bind_results(py::module_& m) {
  using R = SimulationResult;
  py::class_<R> c(m, "Result", "What springbok.simulate returns: the run's report and its frames.");
  c.def_property_readonly("status", [](const R& r) { return std::string(run_status_name(r.run.status)); },
                          "\"ok\", \"diverged\" or \"interrupted\"");
  c.def_property_readonly("diverged", &diverged);
  c.def_property_readonly("cause", [](const R& r) { return r.run.cause; }, "why it diverged; \"\" when ok");
  c.def_property_readonly("diverged_at", [](const R& r) { return diverged(r) ? py::object(py::float_(r.run.t_end)) : py::none(); },
                          "the simulated time the divergence was caught at [s], or None");
  c.def_property_readonly("t_end", [](const R& r) { return r.run.t_end; }, "[s]");
  c.def_property_readonly("steps", [](const R& r) { return r.run.steps; });
  c.def_property_readonly("force_evaluations", [](const R& r) { return r.run.force_evaluations; });
  c.def_property_readonly("dt", [](const R& r) { return r.dt; }, "[s]");
  c.def_property_readonly("integrator", [](const R& r) { return r.integrator; });
  c.def_property_readonly("n_masses", [](const R& r) { return r.masses; });
  c.def_property_readonly("n_springs", [](const R& r) { return r.springs; });
  c.def_property_readonly("com_start", [](const R& r) { return vec(r.run.com_start); }, "centre of mass at t = 0 [m]");
  c.def_property_readonly("com_end", [](const R& r) { return diverged(r) ? py::object(py::none()) : py::object(vec(r.run.com_end)); },
                          "centre of mass at the end [m]; None when diverged");
  c.def_property_readonly("displacement", [](const R& r) { return diverged(r) ? py::object(py::none()) : py::object(py::float_(r.run.displacement)); },
                          "horizontal distance of the centre of mass [m]; None when diverged: a diverged run has no result");
  c.def_property_readonly("energy", [](const R& r) { return energy_report(r.run.energy); },
                          "the ledger's report [J]: initial, final, max_rel_drift, max_created, dissipated, actuation");
  c.def_property_readonly("momentum_drift", [](const R& r) { return r.run.momentum_drift; });
  c.def_property_readonly("wall_s", [](const R& r) { return r.run.wall_s; }, "[s]");
  c.def_property_readonly("spring_evals_per_s", [](const R& r) { return r.run.spring_evals_per_s; });
  c.def_property_readonly("threads", [](const R& r) { return r.run.threads; });
  c.def_property_readonly("simd", [](const R& r) { return std::string(simd_target_name(r.run.simd)); });
  c.def_readonly("times", &R::times, "each frame's time, (frames,) [s]");
  c.def_readonly("positions", &R::positions, "(frames, n_masses, 3) [m]");
  c.def_readonly("velocities", &R::velocities, "(frames, n_masses, 3) [m/s], or None unless velocities=True");
  c.def_readonly("com", &R::com, "centre of mass of each frame, (frames, 3) [m]");
  c.def_readonly("ledger", &R::ledger,
                 "the energy ledger at each frame [J]: kinetic, gravity, spring, ground, total, dissipated, actuation; "
                 "total + dissipated - actuation stays at its initial value");
  c.def("__repr__", [](const R& r) {
    return "<springbok.Result " + std::string(run_status_name(r.run.status)) + ", " + std::to_string(r.run.steps) +
           " steps, " + std::to_string(r.run.t_end) + " s>";
  });
}

}  // namespace springbok::python
