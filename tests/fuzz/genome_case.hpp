// The genome target's input: a 5-byte header choosing a genome space (kind,
// grid or block, materials, whether the table and omega evolve), followed by
// a genome in cereal's portable binary archive, as messages, migrant files and
// run histories carry it. write_seeds.cpp writes seeds this way.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "evolution/config.hpp"

namespace springbok::fuzz {

constexpr std::size_t kGenomeHeaderBytes = 5;

// header[0]: 0 gait on a block, 1 materials on a block, 2 direct morphology,
// 3 sphere morphology, 4 cppn morphology; header[1..3]: the block's or grid's cells along x, y,
// z (1 to 3); header[4]: bits 0-1 materials - 1, bit 2 the table evolves,
// bit 3 omega evolves
inline EvolutionConfig genome_case_config(const std::uint8_t* header) {
  EvolutionConfig c = default_config();
  const std::array<int, 3> cells{1 + header[1] % 3, 1 + header[2] % 3, 1 + header[3] % 3};
  switch (header[0] % 5) {
    case 0: c.genome.kind = GenomeKind::gait; break;
    case 1: c.genome.kind = GenomeKind::materials; break;
    case 2: c.genome.kind = GenomeKind::morphology; break;
    case 3:
      c.genome.kind = GenomeKind::morphology;
      c.genome.encoding = MorphologyEncoding::spheres;
      c.genome.max_spheres = 4;
      break;
    default:
      c.genome.kind = GenomeKind::morphology;
      c.genome.encoding = MorphologyEncoding::cppn;
      c.genome.hidden_nodes = 4;
      break;
  }
  if (c.genome.kind == GenomeKind::morphology)
    c.genome.grid = cells;
  else
    c.body.cells = cells;
  c.genome.materials = 1 + (header[4] & 3);
  c.genome.evolve_table = (header[4] & 4) != 0;
  if (header[4] & 8) c.genome.omega = {1.0, 10.0};
  return c;
}

inline std::string genome_case_header(std::uint8_t space, std::array<std::uint8_t, 3> cells, std::uint8_t flags) {
  return {static_cast<char>(space), static_cast<char>(cells[0] - 1), static_cast<char>(cells[1] - 1),
          static_cast<char>(cells[2] - 1), static_cast<char>(flags)};
}

}  // namespace springbok::fuzz
