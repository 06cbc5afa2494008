#include "core/lane_view.hpp"

#include "core/model.hpp"

namespace springbok {

LaneView lanes_of(const Model& m) {
  LaneView v;
  v.shape = &m;
  v.width = 1;
  v.mass = m.mass.data();
  v.inv_mass = m.inv_mass.data();
  v.free_x = m.free_x.data();
  v.free_y = m.free_y.data();
  v.free_z = m.free_z.data();
  v.k = m.slot_k.data();
  v.rest = m.slot_rest.data();
  v.rest_sin = m.slot_sin.data();
  v.rest_cos = m.slot_cos.data();
  v.cable = m.slot_cable.data();
  return v;
}

std::size_t mass_elements(const LaneView& v) { return v.shape->n_masses * v.width; }

}  // namespace springbok
