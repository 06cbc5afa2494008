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
  for_each_parameter([](const double*& view, const std::vector<double>& slots) { view = slots.data(); }, v.slot,
                     m.slot);
  return v;
}

std::size_t mass_elements(const LaneView& v) { return v.shape->n_masses * v.width; }

}  // namespace springbok
