// Google Benchmark suite: one benchmark per row of the standard table (1 and 2
// threads), per feature variant of the 10x10x10 lattice, and the naive baseline.
// items_per_second = spring evaluations per second. Not part of ctest; for the
// interleaved side-by-side table use `springbok bench`.
//
//   build/springbok_benchmarks                              everything
//   build/springbok_benchmarks --benchmark_filter='^row/'   the table rows
//   build/springbok_benchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Families:
//   row/<scene>/threads:<n>      run() (track_energy off) or evaluate_batch(), as in the table
//   feature/lattice_10/<variant> run() on 1 thread
//   naive/<scene>                the naive object-oriented baseline
//   step/<scene>/threads:<n>     step() in a loop on one scratch: the kernel without run()'s
//                                per-step divergence check and per-call set-up
//   ceiling/...                  not springbok's step: upper bounds for the design on this
//                                CPU, 1 thread (bench/ceiling_benchmarks.cpp)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "bench/benchmark_counters.hpp"
#include "bench/ceiling_benchmarks.hpp"
#include "bench/naive_baseline.hpp"
#include "core/batch.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/simulation.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace {

using namespace springbok;
using bench::chunk_steps;
using bench::set_counters;

void register_run(const std::string& name, const ModelSpec& spec, int threads) {
  auto model = std::make_shared<Model>(build_model(spec));
  auto initial = std::make_shared<State>(initial_state(spec));
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    const std::uint64_t steps = chunk_steps(model->n_springs);
    model->sim.duration = static_cast<double>(steps) * model->sim.dt;
    RunOptions o;
    o.track_energy = false;
    o.threads = threads;
    if (threads > 1) o.parallel_min_springs = 0;
    State state = *initial;
    bool ok = true;
    for (auto _ : st) {
      const RunResult r = run(*model, state, o);  // continues from where the last one ended
      ok = ok && r.status == RunStatus::ok;
      benchmark::DoNotOptimize(state.x.data());
    }
    if (!ok) st.SkipWithError("diverged");
    set_counters(st, model->n_springs, model->n_masses, threads, static_cast<double>(steps));
  })->UseRealTime()->Unit(benchmark::kMillisecond);
}

void register_step(const std::string& name, const ModelSpec& spec, int threads) {
  auto model = std::make_shared<Model>(build_model(spec));
  auto initial = std::make_shared<State>(initial_state(spec));
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    const std::uint64_t steps = chunk_steps(model->n_springs);
    State state = *initial;
    StepScratch scratch = make_scratch(*model);
    scratch.threads = threads;
    for (auto _ : st) {
      for (std::uint64_t k = 0; k < steps; ++k) step(*model, state, scratch, false);
      benchmark::DoNotOptimize(state.x.data());
    }
    set_counters(st, model->n_springs, model->n_masses, threads, static_cast<double>(steps));
  })->UseRealTime()->Unit(benchmark::kMillisecond);
}

void register_batch(const std::string& name, const std::vector<ModelSpec>& specs, int threads) {
  auto models = std::make_shared<std::vector<Model>>();
  auto initial = std::make_shared<std::vector<State>>();
  std::size_t springs = 0, masses = 0;
  for (const auto& s : specs) {
    models->push_back(build_model(s));
    initial->push_back(initial_state(s));
    springs += models->back().n_springs;
    masses += models->back().n_masses;
  }
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    const std::uint64_t steps = chunk_steps(springs);
    for (auto& m : *models) m.sim.duration = static_cast<double>(steps) * m.sim.dt;
    BatchOptions o;
    o.threads = threads;
    bool ok = true;
    for (auto _ : st) {
      const auto e = evaluate_batch(*models, *initial, o);
      for (const auto& r : e) ok = ok && r.status == RunStatus::ok;
      benchmark::DoNotOptimize(e.data());
    }
    if (!ok) st.SkipWithError("diverged");
    set_counters(st, springs, masses, threads, static_cast<double>(steps));
  })->UseRealTime()->Unit(benchmark::kMillisecond);
}

void register_naive(const std::string& name, const ModelSpec& spec) {
  auto initial = std::make_shared<const bench::naive::Simulator>(spec);
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
    bench::naive::Simulator sim = *initial;
    const std::uint64_t steps = std::max<std::uint64_t>(10, chunk_steps(sim.n_springs()) / 20);
    for (auto _ : st) {
      sim.run_steps(steps);
      benchmark::DoNotOptimize(sim.masses.data());
    }
    set_counters(st, sim.n_springs(), sim.n_masses(), 1, static_cast<double>(steps));
  })->UseRealTime()->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  const ModelSpec cube = bench::single_cube(), l3 = bench::lattice_3(), l10 = bench::lattice_10(),
                  l20 = bench::lattice_20();
  const std::vector<ModelSpec> batch = bench::batch_3(64);

  register_run("row/single_cube/threads:1", cube, 1);
  register_run("row/lattice_3/threads:1", l3, 1);
  register_run("row/lattice_10/threads:1", l10, 1);
  register_run("row/lattice_10/threads:2", l10, 2);
  register_run("row/lattice_20/threads:1", l20, 1);
  register_run("row/lattice_20/threads:2", l20, 2);
  register_batch("row/batch_64x3/threads:1", batch, 1);
  register_batch("row/batch_64x3/threads:2", batch, 2);

  for (bench::Variant v : bench::kVariants)
    register_run("feature/lattice_10/" + bench::variant_name(v), bench::apply_variant(l10, v), 1);

  register_naive("naive/single_cube", cube);
  register_naive("naive/lattice_3", l3);

  register_step("step/single_cube/threads:1", cube, 1);
  register_step("step/lattice_3/threads:1", l3, 1);
  register_step("step/lattice_10/threads:1", l10, 1);
  register_step("step/lattice_10/threads:2", l10, 2);
  register_step("step/lattice_20/threads:1", l20, 1);
  register_step("step/lattice_20/threads:2", l20, 2);

  bench::register_ceilings();

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
