// Correctness checks of the benchmark's premises (ctest: step_allocations,
// memory_field_list). Not timings.
//
//   step_allocations --steps          after make_scratch, step() performs no heap
//                                     allocation: every integrator, ledger
//                                     bookkeeping on and off, 1 and 2 OpenMP
//                                     threads, models with every feature on
//   step_allocations --memory-fields  the field lists of bench/memory.cpp account
//                                     for every byte build_model(), make_scratch()
//                                     and initial_state() keep on the heap
//   step_allocations                  both
//
// Two counters, armed only around the stepping loop:
//  - every replaceable global operator new (plain, array, nothrow, aligned);
//  - malloc, calloc and realloc, interposed over glibc's (__libc_malloc ...), which
//    also sees C allocations such as libgomp's. The step's team of threads and
//    OpenMP's pool are started once before anything is counted: creating them
//    is a one-time cost of the process, not of a step.
// operator new also keeps the live byte count (a size header per block) that the
// memory check compares with the lists. Exit status 0 when every check passes.
#include <omp.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "bench/bench_scenes.hpp"
#include "bench/memory.hpp"
#include "core/lane_group.hpp"
#include "core/lane_kernel.hpp"
#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"
#include "core/step.hpp"
#include "core/step_team.hpp"

namespace {

std::atomic<bool> armed{false};
std::atomic<long> new_calls{0};
std::atomic<long> malloc_calls{0};
std::atomic<long long> live_bytes{0};  // held through plain operator new

constexpr std::size_t kHeader = alignof(std::max_align_t);  // keeps the block aligned

void* counted_new(std::size_t n) {
  if (armed.load(std::memory_order_relaxed)) new_calls.fetch_add(1, std::memory_order_relaxed);
  if (auto* base = static_cast<unsigned char*>(std::malloc(n + kHeader))) {
    std::memcpy(base, &n, sizeof n);
    live_bytes.fetch_add(static_cast<long long>(n), std::memory_order_relaxed);
    return base + kHeader;
  }
  throw std::bad_alloc();
}

void counted_delete(void* p) noexcept {
  if (!p) return;
  unsigned char* base = static_cast<unsigned char*>(p) - kHeader;
  std::size_t n = 0;
  std::memcpy(&n, base, sizeof n);
  live_bytes.fetch_sub(static_cast<long long>(n), std::memory_order_relaxed);
  std::free(base);
}

void* counted_new_aligned(std::size_t n, std::align_val_t al) {
  if (armed.load(std::memory_order_relaxed)) new_calls.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(al);
  const std::size_t size = (n + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, size == 0 ? a : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

// ---- operator new / delete ---------------------------------------------------
void* operator new(std::size_t n) { return counted_new(n); }
void* operator new[](std::size_t n) { return counted_new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new_aligned(n, a); }
void operator delete(void* p) noexcept { counted_delete(p); }
void operator delete[](void* p) noexcept { counted_delete(p); }
void operator delete(void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_delete(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_delete(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

// ---- malloc family (glibc) -----------------------------------------------------
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);

void* malloc(std::size_t n) {
  if (armed.load(std::memory_order_relaxed)) malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  if (armed.load(std::memory_order_relaxed)) malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  if (armed.load(std::memory_order_relaxed)) malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
}

namespace {

using namespace springbok;

struct Case {
  std::string name;
  ModelSpec spec;
  int threads;  // scratch.threads
  int steps;    // counted steps, from the first one after make_scratch
};

// Every feature on: ground, friction, breathing, damping, drag, cables, an anchor
// and a locked axis.
ModelSpec everything(ModelSpec spec) {
  spec = bench::apply_variant(std::move(spec), bench::Variant::drag_on);
  spec = bench::apply_variant(std::move(spec), bench::Variant::cables_on);
  spec.masses[0].fixed = true;
  spec.masses[1].locked_axes = {true, false, false};
  return spec;
}

bool check_steps() {
  // start the threads of a large model's steps (core/step_team.hpp) and
  // OpenMP's pool before counting: one-time costs of the process
  std::atomic<int> team{0};
  StepTeam::shared().run(2, [&](std::size_t, std::size_t) { ++team; });
#pragma omp parallel num_threads(2)
  {
  }

  std::vector<Case> cases;
  cases.push_back({"3x3x3, all features", everything(bench::lattice_3()), 1, 100});
  cases.push_back({"3x3x3, all features", everything(bench::lattice_3()), 2, 100});
  {
    ModelSpec reaction = everything(bench::lattice_3());
    reaction.ground.normal = FrictionNormal::reaction;
    cases.push_back({"3x3x3, all features, reaction normal", reaction, 1, 100});
  }
  cases.push_back({"3x3x3, notes' physics", bench::lattice_3(), 1, 100});
  cases.push_back({"3x3x3, free flight",
                   bench::apply_variant(bench::lattice_3(), bench::Variant::free_flight), 1, 100});
  cases.push_back({"10x10x10, all features", everything(bench::lattice_10()), 2, 20});

  const Integrator integrators[] = {Integrator::explicit_euler, Integrator::symplectic_euler,
                                    Integrator::verlet, Integrator::rk4};
  bool all_zero = true;
  std::printf("step() heap allocations after make_scratch (team of %d threads)\n", team.load());
  std::printf("%-40s %-17s %7s %6s %6s %12s %14s\n", "model", "integrator", "threads", "ledger",
              "steps", "operator new", "malloc family");
  for (const Case& c : cases)
    for (Integrator integ : integrators)
      for (bool track : {false, true}) {
        ModelSpec spec = c.spec;
        spec.sim.integrator = integ;
        const Model model = build_model(spec);
        State state = initial_state(spec);
        StepScratch scratch = make_scratch(model);
        scratch.threads = c.threads;
        new_calls = 0;
        malloc_calls = 0;
        armed = true;
        for (int k = 0; k < c.steps; ++k) step(model, state, scratch, track);
        armed = false;
        const long n = new_calls.load(), mc = malloc_calls.load();
        const bool zero = n == 0 && mc == 0;
        all_zero = all_zero && zero;
        std::printf("%-40s %-17s %7d %6s %6d %12ld %14ld %s\n", c.name.c_str(),
                    std::string(integrator_name(integ)).c_str(), c.threads, track ? "on" : "off",
                    c.steps, n, mc, zero ? "ok" : "ALLOCATES");
      }
  std::printf("%s\n", all_zero ? "step_allocations: no allocation in any step"
                               : "step_allocations: FAILED, some step allocates");
  return all_zero;
}

// Robots stepped side by side (core/lane_group.hpp) allocate their buffers
// once per run: as many allocations for 1,000 steps as for 10.
bool check_lane_group() {
  ModelSpec a = bench::apply_variant(bench::lattice_3(), bench::Variant::cables_on);
  a.masses[0].fixed = true;
  a.masses[1].locked_axes = {true, false, false};
  const LaneKernels& kernels = lane_kernels(available_simd_targets().front());
  const std::size_t width = std::max<std::size_t>(2, kernels.max_width);
  RunOptions o;
  o.track_energy = false;
  long counts[2] = {0, 0};
  const int steps[2] = {10, 1000};
  for (int r = 0; r < 2; ++r) {
    std::vector<ModelSpec> specs(width, a);
    for (std::size_t i = 0; i < width; ++i)
      for (SpringSpec& s : specs[i].springs) s.k *= 1.0 + 0.1 * static_cast<double>(i);
    std::vector<Model> models;
    std::vector<State> states;
    for (ModelSpec& spec : specs) {
      spec.sim.duration = steps[r] * spec.sim.dt;
      models.push_back(build_model(spec));
      states.push_back(initial_state(spec));
    }
    std::vector<const Model*> robots;
    std::vector<State*> together;
    for (std::size_t i = 0; i < width; ++i) {
      robots.push_back(&models[i]);
      together.push_back(&states[i]);
    }
    std::optional<LaneGroup> group = LaneGroup::make(robots, width);
    new_calls = 0;
    malloc_calls = 0;
    armed = true;
    const bool ran = group && kernels.max_width >= width &&
                     group->run(together, o, kernels)[0].status == RunStatus::ok;
    armed = false;
    counts[r] = ran ? new_calls.load() + malloc_calls.load() : -1;
  }
  const bool ok = kernels.max_width < 2 || (counts[0] >= 0 && counts[0] == counts[1]);
  std::printf("\n%zu robots side by side on %s, 3x3x3 with cables, an anchor and a locked axis: "
              "%ld allocations for %d steps, %ld for %d steps %s\n",
              width, std::string(simd_target_name(kernels.target)).c_str(), counts[0], steps[0],
              counts[1], steps[1], ok ? "ok" : "ALLOCATES PER STEP");
  return ok;
}

std::size_t sum(const std::vector<bench::FieldBytes>& fields) {
  std::size_t total = 0;
  for (const auto& f : fields) total += f.bytes;
  return total;
}

bool compare(const char* what, const char* scene, long long held, std::size_t listed) {
  const bool ok = held == static_cast<long long>(listed);
  std::printf("%-8s %-28s %14lld %14zu  %s\n", what, scene, held, listed,
              ok ? "ok" : "MISMATCH: update the lists in bench/memory.cpp");
  return ok;
}

bool check_memory_fields() {
  std::printf("\nheap bytes kept vs the field lists of bench/memory.cpp\n");
  std::printf("%-8s %-28s %14s %14s\n", "struct", "scene", "heap bytes", "listed bytes");
  struct Named {
    const char* name;
    ModelSpec spec;
  };
  const Named scenes[] = {{"single cube", bench::single_cube()},
                          {"3x3x3, all features", everything(bench::lattice_3())},
                          {"10x10x10 lattice", bench::lattice_10()}};
  bool ok = true;
  for (const Named& n : scenes) {
    // the heap delta is read before the lists are built (they allocate too)
    long long before = live_bytes.load();
    const Model model = build_model(n.spec);
    const long long model_heap = live_bytes.load() - before;
    before = live_bytes.load();
    const StepScratch scratch = make_scratch(model);
    const long long scratch_heap = live_bytes.load() - before;
    before = live_bytes.load();
    const State state = initial_state(n.spec);
    const long long state_heap = live_bytes.load() - before;
    ok = compare("Model", n.name, model_heap, sum(bench::model_fields(model))) && ok;
    ok = compare("Scratch", n.name, scratch_heap, sum(bench::scratch_fields(scratch))) && ok;
    ok = compare("State", n.name, state_heap, sum(bench::state_fields(state))) && ok;
  }
  std::printf("%s\n", ok ? "memory_field_list: the lists account for every heap byte"
                          : "memory_field_list: FAILED, a vector is missing from the lists");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  bool steps = argc < 2, fields = argc < 2;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--steps") == 0) steps = true;
    else if (std::strcmp(argv[i], "--memory-fields") == 0) fields = true;
    else {
      std::fprintf(stderr, "usage: step_allocations [--steps] [--memory-fields]\n");
      return 2;
    }
  }
  bool ok = true;
  if (steps) ok = check_steps() && check_lane_group() && ok;
  if (fields) ok = check_memory_fields() && ok;
  return ok ? 0 : 1;
}
