#include "core/ledger_blocks.hpp"

#include "core/model.hpp"

namespace springbok {

LedgerBlocks ledger_blocks(const Model& m) {
  const SpringRuns& r = m.spring_runs;
  const std::size_t runs[4] = {r.eights, r.fours, r.pairs, m.n_springs - r.singles_begin()};
  const std::size_t size[4] = {8, 4, 2, 1};
  LedgerBlocks b;
  for (std::size_t k = 0; k < 4; ++k) b.region[k + 1] = b.region[k] + blocks_of(runs[k], kLedgerBlock / size[k]);
  b.masses = blocks_of(m.n_masses, kLedgerBlock);
  return b;
}

}  // namespace springbok
