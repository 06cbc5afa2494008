// Every genome kind's fields, named, in the order a genome is stored (the
// wire and the run history, proto/serialize_types.hpp): the material table's
// columns k, b, c first, omega last. genome_fields(g, visit) calls
// visit(name, member) for each field of g; the serialiser and the Python
// module's genome dicts (python/genome_values.cpp) both read this one list.
#pragma once

#include <type_traits>

#include "body/genome.hpp"

namespace springbok {

template <class Table, class Visit>
void material_table_fields(Table& t, Visit&& visit) {
  visit("k", t.k), visit("b", t.b), visit("c", t.c);
}

template <class G, class Visit>
  requires std::is_same_v<std::remove_const_t<G>, GaitGenome>
void genome_fields(G& g, Visit&& visit) {
  visit("k", g.k), visit("b", g.b), visit("c", g.c), visit("omega", g.omega);
}

template <class G, class Visit>
  requires std::is_same_v<std::remove_const_t<G>, MaterialGenome>
void genome_fields(G& g, Visit&& visit) {
  material_table_fields(g.table, visit);
  visit("cell_material", g.cell_material), visit("omega", g.omega);
}

template <class G, class Visit>
  requires std::is_same_v<std::remove_const_t<G>, VoxelGenome>
void genome_fields(G& g, Visit&& visit) {
  material_table_fields(g.table, visit);
  visit("cells", g.cells), visit("omega", g.omega);
}

template <class G, class Visit>
  requires std::is_same_v<std::remove_const_t<G>, SphereGenome>
void genome_fields(G& g, Visit&& visit) {
  material_table_fields(g.table, visit);
  visit("x", g.x), visit("y", g.y), visit("z", g.z), visit("radius", g.radius), visit("material", g.material);
  visit("omega", g.omega);
}

template <class G, class Visit>
  requires std::is_same_v<std::remove_const_t<G>, CppnGenome>
void genome_fields(G& g, Visit&& visit) {
  material_table_fields(g.table, visit);
  visit("node_id", g.node_id), visit("node_activation", g.node_activation);
  visit("link_innovation", g.link_innovation), visit("link_from", g.link_from), visit("link_to", g.link_to);
  visit("link_weight", g.link_weight), visit("link_enabled", g.link_enabled), visit("omega", g.omega);
}

}  // namespace springbok
