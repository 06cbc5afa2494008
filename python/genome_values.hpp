// Genomes in Python. A gait genome is one float64 vector, the natural form of
// its genes: k of every spring [N/m], then b [-], then c [rad], then omega
// [rad/s] (3 n_springs + 1 numbers). Every other kind is a dict of numpy
// arrays with its fields' names (body/genome_fields.hpp), its material table's
// columns flattened to "k", "b", "c", and "omega" a float:
//   materials            k, b, c, cell_material (int32), omega
//   morphology direct    k, b, c, cells (int32), omega
//   morphology spheres   k, b, c, x, y, z, radius, material (int32), omega
//   morphology cppn      k, b, c, node_id, node_activation (int32), link_innovation,
//                        link_from, link_to (uint64), link_weight, link_enabled (bool), omega
#pragma once

#include <string_view>

#include <pybind11/pybind11.h>

#include "body/genome.hpp"

namespace springbok::python {

namespace py = pybind11;

py::object genome_to_python(const Genome& genome);

// `value` as a genome of `like`'s kind and, for a gait, of its length: a
// vector of the wrong shape, a dict with a key missing or unknown, a NaN or
// an integer out of range is refused with a ValueError naming `argument`.
// Whether the genes are valid is the genome space's to say (check).
Genome genome_from_python(py::handle value, const Genome& like, std::string_view argument);

}  // namespace springbok::python
