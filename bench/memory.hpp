// Memory footprint of a built model: the bytes its vectors hold (capacity x
// element size), split into what scales with the masses and what scales with the
// springs, for the Model, the per-step StepScratch and the State separately.
//
// The fields are listed explicitly in memory.cpp (list_model, list_scratch,
// list_state), one line each; a listed name the struct does not have is skipped,
// so the build survives core/ renaming a field. When core/ adds a vector, add a
// line: `step_allocations --memory-fields` (ctest: memory_field_list) compares
// the lists with the heap bytes build_model() and make_scratch() really keep and
// fails when they differ.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace springbok {
struct Model;
struct State;
struct StepScratch;
}  // namespace springbok

namespace springbok::bench {

enum class Per { mass, spring };

struct FieldBytes {
  std::string name;
  std::size_t bytes = 0;   // capacity x sizeof(element)
  Per per = Per::mass;     // what its length scales with
};

std::vector<FieldBytes> model_fields(const Model& m);
std::vector<FieldBytes> scratch_fields(const StepScratch& s);
std::vector<FieldBytes> state_fields(const State& s);

struct Bytes {
  std::size_t mass_bytes = 0, spring_bytes = 0;   // totals of the per-mass / per-spring fields
  double per_mass = 0.0, per_spring = 0.0;        // divided by n_masses / n_springs
};

struct Footprint {
  std::size_t n_masses = 0, n_springs = 0;
  Bytes model, scratch, state;
  std::size_t total_bytes = 0;     // model + scratch + state
};

// Builds the scratch with make_scratch(model) and the state it is given.
Footprint footprint(const Model& model, const State& state);

}  // namespace springbok::bench
