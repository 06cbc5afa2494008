#include "bench/memory.hpp"

#include "core/model.hpp"
#include "core/scratch.hpp"
#include "core/state.hpp"

namespace springbok::bench {

namespace {

template <class V>
FieldBytes field(const char* name, const V& v, Per per) {
  return {name, v.capacity() * sizeof(typename V::value_type), per};
}

Bytes total(const std::vector<FieldBytes>& fields, std::size_t n_masses, std::size_t n_springs) {
  Bytes b;
  for (const auto& f : fields) (f.per == Per::mass ? b.mass_bytes : b.spring_bytes) += f.bytes;
  b.per_mass = n_masses ? static_cast<double>(b.mass_bytes) / static_cast<double>(n_masses) : 0.0;
  b.per_spring =
      n_springs ? static_cast<double>(b.spring_bytes) / static_cast<double>(n_springs) : 0.0;
  return b;
}

}  // namespace

// ---- the lists: one line per std::vector member ------------------------------
// FIELD(name, per) counts member `name` when the struct has one: the lists may
// name fields of earlier and later layouts of core/ without breaking the build.
// Per::mass for vectors of n_masses (or n_masses + 1) elements, Per::spring for
// n_springs or 2 n_springs. The check `step_allocations --memory-fields`
// (ctest: memory_field_list) fails when a vector the model or scratch allocates
// is missing from these lists.
#define FIELD(name, per) \
  if constexpr (requires { obj.name.capacity(); }) out.push_back(field(#name, obj.name, per))

template <class M>
std::vector<FieldBytes> list_model(const M& obj) {
  std::vector<FieldBytes> out;
  FIELD(mass, Per::mass);
  FIELD(site, Per::mass);
  FIELD(inv_mass, Per::mass);
  FIELD(free_x, Per::mass);
  FIELD(free_y, Per::mass);
  FIELD(free_z, Per::mass);
  FIELD(node_spring_start, Per::mass);
  FIELD(node_spring_split, Per::mass);
  FIELD(spring_a, Per::spring);
  FIELD(spring_b, Per::spring);
  FIELD(slot_a, Per::spring);
  FIELD(slot_b, Per::spring);
  FIELD(spring_slot, Per::spring);
  FIELD(node_spring, Per::spring);       // 2 per spring
  FIELD(node_spring_sign, Per::spring);  // 2 per spring
  FIELD(spring_slot_a, Per::spring);
  FIELD(spring_slot_b, Per::spring);
  if constexpr (requires { obj.slot.k.capacity(); }) {
#define SPRINGBOK_PARAMETER_FIELDS(member, what)                              \
  out.push_back(field("spring." #member, obj.spring.member, Per::spring)); \
  out.push_back(field("slot." #member, obj.slot.member, Per::spring));
    SPRINGBOK_SPRING_PARAMETERS(SPRINGBOK_PARAMETER_FIELDS)
#undef SPRINGBOK_PARAMETER_FIELDS
  }
  return out;
}

template <class S>
std::vector<FieldBytes> list_scratch(const S& obj) {
  std::vector<FieldBytes> out;
  FIELD(spring_fx, Per::spring);
  FIELD(spring_fy, Per::spring);
  FIELD(spring_fz, Per::spring);
  FIELD(end_fx, Per::spring);  // 2 per spring
  FIELD(end_fy, Per::spring);
  FIELD(end_fz, Per::spring);
  FIELD(fx, Per::mass);
  FIELD(fy, Per::mass);
  FIELD(fz, Per::mass);
  FIELD(normal, Per::mass);
  FIELD(at_rest, Per::mass);
  FIELD(start_x, Per::mass);
  FIELD(start_y, Per::mass);
  FIELD(dissipated, Per::mass);
  FIELD(spring_energy, Per::spring);
  FIELD(spring_power, Per::spring);
  FIELD(px, Per::mass);
  FIELD(py, Per::mass);
  FIELD(pz, Per::mass);
  FIELD(qx, Per::mass);
  FIELD(qy, Per::mass);
  FIELD(qz, Per::mass);
  FIELD(gx, Per::mass);
  FIELD(gy, Per::mass);
  FIELD(gz, Per::mass);
  FIELD(sx, Per::mass);
  FIELD(sy, Per::mass);
  FIELD(sz, Per::mass);
  FIELD(svx, Per::mass);
  FIELD(svy, Per::mass);
  FIELD(svz, Per::mass);
  return out;
}

template <class S>
std::vector<FieldBytes> list_state(const S& obj) {
  std::vector<FieldBytes> out;
  FIELD(x, Per::mass);
  FIELD(y, Per::mass);
  FIELD(z, Per::mass);
  FIELD(vx, Per::mass);
  FIELD(vy, Per::mass);
  FIELD(vz, Per::mass);
  return out;
}

#undef FIELD

std::vector<FieldBytes> model_fields(const Model& m) { return list_model(m); }
std::vector<FieldBytes> scratch_fields(const StepScratch& s) { return list_scratch(s); }
std::vector<FieldBytes> state_fields(const State& s) { return list_state(s); }

// -----------------------------------------------------------------------------

Footprint footprint(const Model& model, const State& state) {
  const StepScratch scratch = make_scratch(model);
  Footprint f;
  f.n_masses = model.n_masses;
  f.n_springs = model.n_springs;
  f.model = total(model_fields(model), f.n_masses, f.n_springs);
  f.scratch = total(scratch_fields(scratch), f.n_masses, f.n_springs);
  f.state = total(state_fields(state), f.n_masses, f.n_springs);
  for (const Bytes* b : {&f.model, &f.scratch, &f.state})
    f.total_bytes += b->mass_bytes + b->spring_bytes;
  return f;
}

}  // namespace springbok::bench
