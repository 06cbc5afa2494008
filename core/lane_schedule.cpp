#include "core/lane_schedule.hpp"

#include <algorithm>
#include <bit>
#include <tuple>

#include "core/state.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

// The robots' springs over (robots x union springs): how full the occupied
// lanes of their union would be.
double density(const LaneGroup& g) {
  return g.fill() * static_cast<double>(g.width()) / static_cast<double>(g.robots());
}

// The robots' masses over robots x distinct sites: how full the union's
// masses would be, a cheap look before its springs are merged.
double mass_density(std::span<const Model> models, const std::vector<std::size_t>& robots) {
  std::vector<std::int64_t> sites;
  std::size_t masses = 0;
  for (const std::size_t i : robots) {
    sites.insert(sites.end(), models[i].site.begin(), models[i].site.end());
    masses += models[i].n_masses;
  }
  std::sort(sites.begin(), sites.end());
  const auto distinct = static_cast<std::size_t>(std::unique(sites.begin(), sites.end()) - sites.begin());
  return static_cast<double>(masses) / static_cast<double>(robots.size() * distinct);
}

std::optional<LaneGroup> try_group(std::span<const Model> models, const std::vector<std::size_t>& robots,
                                   double min_own_density) {
  std::vector<const Model*> members;
  for (std::size_t i : robots) members.push_back(&models[i]);
  return LaneGroup::make(members, std::bit_ceil(robots.size()), min_own_density);
}

}  // namespace

std::vector<LaneUnit> plan_lanes(std::span<const Model> models, std::span<const State> states,
                                 const std::vector<std::size_t>& which, std::size_t max_width,
                                 double min_fill, double min_own_fill) {
  std::vector<LaneUnit> units;
  // robots that may share lanes: same settings and start time, each class in
  // the order of its first robot
  std::vector<std::vector<std::size_t>> classes;
  for (const std::size_t i : which) {
    auto it = std::find_if(classes.begin(), classes.end(), [&](const std::vector<std::size_t>& c) {
      return same_lane_settings(models[c.front()], models[i]) && states[c.front()].t == states[i].t;
    });
    if (max_width < 2 || !steps_side_by_side(models[i].sim.integrator)) it = classes.end();
    if (it == classes.end()) classes.push_back({i});
    else it->push_back(i);
  }
  for (std::vector<std::size_t>& c : classes) {
    // robots of one shape side by side, similar shapes near each other
    std::stable_sort(c.begin(), c.end(), [&](std::size_t i, std::size_t j) {
      const Model &a = models[i], &b = models[j];
      return std::tie(a.n_springs, a.n_masses, a.site, a.spring_a, a.spring_b) <
             std::tie(b.n_springs, b.n_masses, b.site, b.spring_a, b.spring_b);
    });
    LaneUnit open;
    const auto close = [&] {
      if (open.robots.size() == 1) open.group.reset();
      if (!open.robots.empty()) units.push_back(std::move(open));
      open = LaneUnit{};
    };
    for (const std::size_t i : c) {
      if (!open.robots.empty() && open.robots.size() < max_width && max_width >= 2) {
        std::vector<std::size_t> robots = open.robots;
        robots.push_back(i);
        const bool same = same_topology(models[open.robots[0]], models[i]);
        std::optional<LaneGroup> g;
        const double own_fill = std::max(min_fill, min_own_fill);
        if (same || mass_density(models, robots) >= min_fill) g = try_group(models, robots, own_fill);
        if (g && density(*g) >= (g->own_orders() ? own_fill : min_fill)) {
          open.robots = std::move(robots);
          open.group = std::move(g);
          continue;
        }
      }
      close();
      open.robots = {i};
    }
    close();
  }
  return units;
}

}  // namespace springbok
