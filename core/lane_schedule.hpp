// Which robots of a batch step side by side (core/lane_group.hpp) and which run
// alone: robots that may share lanes (same settings and start time) are sorted
// by shape, then gathered greedily into groups of up to `max_width`, each
// robot joining the group before it while the union of their shapes stays at
// least `min_fill` full of real springs (`min_own_fill` where their spring
// orders conflict, core/lane_group.hpp). A gait population (one shape) fills
// its lanes completely; bodies cut from one grid fill them as far as their
// shapes overlap. Which robots end up together changes no result.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/lane_group.hpp"

namespace springbok {

struct LaneUnit {
  std::vector<std::size_t> robots;  // indices into the batch; one: it runs alone
  std::optional<LaneGroup> group;   // set when robots share lanes
};

// Units covering every index of `which`, each once.
std::vector<LaneUnit> plan_lanes(std::span<const Model> models, std::span<const State> states,
                                 const std::vector<std::size_t>& which, std::size_t max_width,
                                 double min_fill, double min_own_fill);

}  // namespace springbok
