// The log of `springbok evolve` (rank 0 only): a line per generation with the
// evaluation rate, worker utilisation, evaluation-time percentiles, invalid
// count and ETA, then a line per island (best, mean, diversity), the invalid
// individuals (a few) and the migrations.
#pragma once

#include <functional>

#include "evolution/evolve.hpp"
#include "evolution/config.hpp"
#include "master/dispatch_stats.hpp"

namespace springbok {

class ProgressLog final : public GenerationObserver {
 public:
  // `dispatch` gives the statistics of the generation's evaluation batch.
  ProgressLog(const EvolutionConfig& config, std::function<master::DispatchStats()> dispatch);

  void on_generation(const GenerationReport& report, const Archipelago& archipelago) override;

 private:
  const EvolutionConfig& config_;
  std::function<master::DispatchStats()> dispatch_;
  const char* unit_;
  double stepping_s_ = 0.0;
  std::uint32_t stepped_ = 0;
};

std::string duration_text(double seconds);   // h:mm:ss

}  // namespace springbok
