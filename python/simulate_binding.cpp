// springbok.simulate and springbok.simulate_batch: the runs of `springbok
// simulate` (core/simulation.hpp) and of evolution's workers
// (core/batch.hpp), the GIL released while they step.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "core/model.hpp"
#include "core/scene.hpp"
#include "core/simd_target.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "io/file_format.hpp"
#include "io/output_paths.hpp"
#include "io/trajectory_writer.hpp"
#include "io/xdmf_sidecar.hpp"
#include "python/bindings.hpp"
#include "python/errors.hpp"
#include "python/frames.hpp"
#include "python/run_settings.hpp"

namespace springbok::python {

namespace {

const char* const kSimulateDoc = R"(Runs a scene as `springbok simulate` does, on the same kernel and to the same
bits. duration [s], dt [s] and integrator override the scene's (dt checked
against the integrator's stability limit unless allow_unstable_dt). A frame is
kept every `every` steps (default: about 1,000 frames), velocities too when
asked; energy=False skips the energy ledger (faster; the ledger arrays are then
zero). out="run.h5" also writes the trajectory (HDF5 + XDMF sidecar unless
xdmf=False) the viewer and ParaView open. threads: OpenMP threads for a large
model (0: the faster of one and all). simd: "scalar", "sse4", "avx2", "avx512"
(default: $SPRINGBOK_SIMD, else the widest this CPU runs). A run that diverges
returns status "diverged" with no displacement, or raises DivergedError when
raise_on_divergence. The GIL is released while it runs; Ctrl-C stops it.)";

// Passes every frame on to each observer, in order.
class FrameTee final : public FrameObserver {
 public:
  explicit FrameTee(std::vector<FrameObserver*> observers) : observers_(std::move(observers)) {}
  void on_frame(const Model& model, const State& state, const LedgerSample& ledger) override {
    for (FrameObserver* o : observers_) o->on_frame(model, state, ledger);
  }

 private:
  std::vector<FrameObserver*> observers_;
};

struct SimulateArguments {
  RunSettings settings;
  std::optional<std::uint64_t> every;
  bool velocities = false, energy = true, xdmf = true, raise_on_divergence = false;
  std::string out;
};

SimulationResult simulate(const Scene& scene_in, const SimulateArguments& a) {
  Scene scene = scene_in;
  const Model model = prepare(scene, a.settings);
  const std::uint64_t every = a.every ? *a.every : std::max<std::uint64_t>(1, run_steps(model) / 1000);
  if (every == 0) throw std::invalid_argument("every: must be >= 1 (steps between frames)");
  check_output_path({"out", a.out, kTrajectoryFormat});
  if (!a.out.empty() && a.xdmf) check_output_path({"out", xdmf_path_for(a.out)});

  Frames frames(model, a.velocities);
  std::unique_ptr<TrajectoryWriter> writer;
  if (!a.out.empty())
    writer = std::make_unique<TrajectoryWriter>(a.out, model, TrajectoryInfo{scene.text, scene.source, every, a.xdmf});
  std::vector<FrameObserver*> observers{&frames};
  if (writer) observers.push_back(writer.get());
  FrameTee tee(observers);

  RunOptions options = run_options(a.settings);
  options.track_energy = a.energy;
  options.observer = &tee;
  options.frame_every = every;
  State state = initial_state(scene.spec);
  const RunResult result = run_interruptibly(model, state, options);
  if (writer) writer->close(result.status);
  if (result.status == RunStatus::diverged && a.raise_on_divergence) throw Diverged(result.cause, result.t_end);
  return make_result(model, result, std::move(frames));
}

}  // namespace

void bind_simulate(py::module_& m) {
  m.def(
      "simulate",
      [](const Scene& scene, std::optional<double> duration, std::optional<double> dt, const std::string& integrator,
         bool allow_unstable_dt, std::optional<std::uint64_t> every, bool velocities, bool energy,
         const std::filesystem::path& out, bool xdmf, int threads, const std::string& simd, bool raise_on_divergence) {
        SimulateArguments a;
        a.settings = {{.dt = dt, .duration = duration, .integrator = integrator, .allow_unstable_dt = allow_unstable_dt},
                      threads, simd};
        a.every = every, a.velocities = velocities, a.energy = energy, a.out = out.string(), a.xdmf = xdmf;
        a.raise_on_divergence = raise_on_divergence;
        return simulate(scene, a);
      },
      py::arg("scene"), py::kw_only(), py::arg("duration") = py::none(), py::arg("dt") = py::none(),
      py::arg("integrator") = "", py::arg("allow_unstable_dt") = false, py::arg("every") = py::none(),
      py::arg("velocities") = false, py::arg("energy") = true, py::arg("out") = "", py::arg("xdmf") = true,
      py::arg("threads") = 0, py::arg("simd") = "", py::arg("raise_on_divergence") = false, kSimulateDoc);
}

}  // namespace springbok::python
