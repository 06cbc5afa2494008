#include "core/lane_group.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "core/lane_kernel.hpp"
#include "core/scratch.hpp"
#include "core/simd_target.hpp"
#include "core/state.hpp"
#include "core/step.hpp"

namespace springbok {

namespace {

// A spring of the union: its ends as union masses, and which of the robot's
// springs between those ends it is (robots may join two masses twice).
using SpringKey = std::tuple<std::int32_t, std::int32_t, std::int32_t>;

// Each robot's springs as union keys, in spring order.
std::vector<std::vector<SpringKey>> spring_keys(std::span<const Model* const> robots,
                                                const std::vector<std::vector<std::int32_t>>& mass_at) {
  std::vector<std::vector<SpringKey>> keys(robots.size());
  std::vector<std::int32_t> order;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const Model& m = *robots[r];
    keys[r].resize(m.n_springs);
    for (std::size_t s = 0; s < m.n_springs; ++s)
      keys[r][s] = {mass_at[r][m.spring_a[s]], mass_at[r][m.spring_b[s]], 0};
    // springs with the same ends, numbered in spring order
    order.resize(m.n_springs);
    for (std::size_t s = 0; s < m.n_springs; ++s) order[s] = static_cast<std::int32_t>(s);
    std::stable_sort(order.begin(), order.end(), [&](std::int32_t x, std::int32_t y) {
      return std::tie(std::get<0>(keys[r][x]), std::get<1>(keys[r][x])) <
             std::tie(std::get<0>(keys[r][y]), std::get<1>(keys[r][y]));
    });
    for (std::size_t q = 1; q < order.size(); ++q) {
      const SpringKey &prev = keys[r][order[q - 1]];
      SpringKey& k = keys[r][order[q]];
      if (std::get<0>(k) == std::get<0>(prev) && std::get<1>(k) == std::get<1>(prev))
        std::get<2>(k) = std::get<2>(prev) + 1;
    }
  }
  return keys;
}

// One order of the chains' slots that keeps the order of every chain (a
// topological sort, smallest slot first among the free ones); empty when the
// chains contradict each other.
std::vector<std::int32_t> merge_chains(const std::vector<std::vector<std::int32_t>>& chains) {
  // the common case: every robot that has the mass lists the same springs
  const std::vector<std::int32_t>* longest = &chains.front();
  for (const auto& c : chains)
    if (c.size() > longest->size()) longest = &c;
  const bool agree = std::all_of(chains.begin(), chains.end(), [&](const auto& c) {
    return c.empty() || c == *longest;
  });
  if (agree) return *longest;

  std::vector<std::int32_t> nodes;
  for (const auto& c : chains) nodes.insert(nodes.end(), c.begin(), c.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  const auto index = [&](std::int32_t node) {
    return static_cast<std::size_t>(std::lower_bound(nodes.begin(), nodes.end(), node) - nodes.begin());
  };
  std::vector<std::vector<std::size_t>> after(nodes.size());
  std::vector<int> before(nodes.size(), 0);
  for (const auto& c : chains)
    for (std::size_t i = 1; i < c.size(); ++i) {
      after[index(c[i - 1])].push_back(index(c[i]));
      ++before[index(c[i])];
    }
  std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> free;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (before[n] == 0) free.push(n);
  std::vector<std::int32_t> out;
  while (!free.empty()) {
    const std::size_t n = free.top();
    free.pop();
    out.push_back(nodes[n]);
    for (const std::size_t next : after[n])
      if (--before[next] == 0) free.push(next);
  }
  if (out.size() != nodes.size()) return {};
  return out;
}

Features union_features(std::span<const Model* const> robots) {
  Features f = robots[0]->features;
  for (const Model* m : robots) {
    f.breathing = f.breathing || m->features.breathing;
    f.cables = f.cables || m->features.cables;
    f.dashpots = f.dashpots || m->features.dashpots;
  }
  return f;
}

}  // namespace

bool same_lane_settings(const Model& a, const Model& b) {
  const SimulationParams &sa = a.sim, &sb = b.sim;
  const GroundParams &ga = a.ground, &gb = b.ground;
  return steps_side_by_side(sa.integrator) && sa.integrator == sb.integrator && sa.dt == sb.dt &&
         sa.duration == sb.duration && sa.gravity == sb.gravity && sa.damping == sb.damping &&
         sa.drag == sb.drag && sa.omega == sb.omega && sa.breathing_ramp == sb.breathing_ramp &&
         ga.enabled == gb.enabled && ga.stiffness == gb.stiffness && ga.mu_s == gb.mu_s &&
         ga.mu_k == gb.mu_k && ga.normal == gb.normal && a.site_space == b.site_space;
}

std::optional<LaneGroup> LaneGroup::make(std::span<const Model* const> robots, std::size_t width,
                                         double min_own_density) {
  if (robots.empty() || robots.size() > width) return std::nullopt;
  for (const Model* m : robots)
    if (!same_lane_settings(*robots[0], *m)) return std::nullopt;
  LaneGroup g;
  g.robots_.assign(robots.begin(), robots.end());
  g.width_ = width;
  const bool one_topology = std::all_of(robots.begin(), robots.end(), [&](const Model* m) {
    return same_topology(*robots[0], *m);
  });
  if (one_topology) g.share_topology();
  else if (!g.merge_topologies(min_own_density)) return std::nullopt;
  g.shape_.features = union_features(robots);

  // the robots' parameters side by side; lanes beyond them copy the first
  const std::size_t n = g.shape_.n_masses * width, ns = g.shape_.n_springs * width;
  for (auto* v : {&g.mass_, &g.inv_mass_, &g.free_x_, &g.free_y_, &g.free_z_}) v->assign(n, 0.0);
  for (auto* v : {&g.frozen_x_, &g.frozen_y_, &g.frozen_z_}) v->assign(n, 0.0);
  for_each_parameter([&](std::vector<double>& values) { values.assign(ns, 0.0); }, g.slot_);
  for (std::size_t lane = 0; lane < width; ++lane)
    g.place(lane, lane < robots.size() ? *robots[lane] : *robots[0]);
  return g;
}

// Robots of one topology: the union is the first robot's shape, slots and lists.
void LaneGroup::share_topology() {
  const Model& m = *robots_[0];
  Model& u = shape_;
  u.sim = m.sim;
  u.ground = m.ground;
  u.site_space = m.site_space;
  u.n_masses = m.n_masses;
  u.n_springs = m.n_springs;
  u.slot_a = m.slot_a;
  u.slot_b = m.slot_b;
  u.spring_runs = m.spring_runs;
  u.node_spring_start = m.node_spring_start;
  u.node_spring_split = m.node_spring_split;
  u.node_spring = m.node_spring;
  std::vector<std::int32_t> identity(m.n_masses);
  for (std::size_t i = 0; i < m.n_masses; ++i) identity[i] = static_cast<std::int32_t>(i);
  mass_at_.assign(robots_.size(), identity);
  slot_at_.assign(robots_.size(), m.spring_slot);
}

// Robots of different topologies: the union of their sites and springs.
bool LaneGroup::merge_topologies(double min_own_density) {
  const std::span<const Model* const> robots(robots_);
  LaneGroup& g = *this;

  // 1. masses: every site of every robot, in site order
  std::vector<std::int64_t> sites;
  for (const Model* m : robots) sites.insert(sites.end(), m->site.begin(), m->site.end());
  std::sort(sites.begin(), sites.end());
  sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
  g.mass_at_.resize(robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r)
    for (const std::int64_t site : robots[r]->site)
      g.mass_at_[r].push_back(static_cast<std::int32_t>(
          std::lower_bound(sites.begin(), sites.end(), site) - sites.begin()));

  // 2. springs: every key of every robot, in key order, a slot each
  const auto keys = spring_keys(robots, g.mass_at_);
  std::vector<SpringKey> slots;
  for (const auto& k : keys) slots.insert(slots.end(), k.begin(), k.end());
  std::sort(slots.begin(), slots.end());
  slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
  g.slot_at_.resize(robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r)
    for (const SpringKey& key : keys[r])
      g.slot_at_[r].push_back(static_cast<std::int32_t>(
          std::lower_bound(slots.begin(), slots.end(), key) - slots.begin()));

  // 3. the union's shape: ends, and each mass's springs in an order that
  // keeps every robot's spring order (as end a, then as end b)
  Model& u = g.shape_;
  u.sim = robots[0]->sim;
  u.ground = robots[0]->ground;
  u.site_space = robots[0]->site_space;
  u.n_masses = sites.size();
  u.n_springs = slots.size();
  for (const SpringKey& key : slots) {
    u.slot_a.push_back(std::get<0>(key));
    u.slot_b.push_back(std::get<1>(key));
  }
  Chains as_a(u.n_masses, std::vector<std::vector<std::int32_t>>(robots.size()));
  Chains as_b = as_a;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const Model& m = *robots[r];
    for (std::size_t s = 0; s < m.n_springs; ++s) {
      as_a[g.mass_at_[r][m.spring_a[s]]][r].push_back(g.slot_at_[r][s]);
      as_b[g.mass_at_[r][m.spring_b[s]]][r].push_back(g.slot_at_[r][s]);
    }
  }
  std::vector<bool> conflicts(u.n_masses, false);
  u.node_spring_start.push_back(0);
  for (std::size_t i = 0; i < u.n_masses; ++i) {
    for (const Chains* parts : {&as_a, &as_b}) {
      const std::vector<std::vector<std::int32_t>>& part = (*parts)[i];
      std::vector<std::int32_t> order = merge_chains(part);
      if (order.empty() && std::any_of(part.begin(), part.end(), [](const auto& c) { return !c.empty(); })) {
        conflicts[i] = true;  // two robots sum this mass's springs in conflicting orders
        for (const auto& c : part) order.insert(order.end(), c.begin(), c.end());
        std::sort(order.begin(), order.end());
        order.erase(std::unique(order.begin(), order.end()), order.end());
      }
      u.node_spring.insert(u.node_spring.end(), order.begin(), order.end());
      if (parts == &as_a) u.node_spring_split.push_back(static_cast<std::int32_t>(u.node_spring.size()));
    }
    u.node_spring_start.push_back(static_cast<std::int32_t>(u.node_spring.size()));
  }
  if (std::find(conflicts.begin(), conflicts.end(), true) == conflicts.end()) return true;
  double springs = 0.0;
  for (const Model* m : robots) springs += static_cast<double>(m->n_springs);
  if (springs < min_own_density * static_cast<double>(robots.size() * u.n_springs)) return false;
  list_own_orders(as_a, as_b, conflicts);
  return true;
}

namespace {

// The slots every lane takes at one part of one mass, entry by entry
// ([entry][lane]): its robot's own, then, where it has fewer than the longest
// lane, slots it lacks (whose force is zero), one another lane takes at that
// entry where it can, so that an entry reads as few slots as can be.
std::vector<std::vector<std::int32_t>> own_entries(const std::vector<const std::vector<std::int32_t>*>& own,
                                                   const std::vector<std::vector<std::int32_t>>& has,
                                                   const std::vector<std::int32_t>& slots_here) {
  const std::size_t w = own.size();
  std::size_t longest = 0;
  for (const auto* c : own) longest = std::max(longest, c->size());
  std::vector<std::vector<std::int32_t>> entries(longest, std::vector<std::int32_t>(w, -1));
  for (std::size_t lane = 0; lane < w; ++lane)
    for (std::size_t j = 0; j < own[lane]->size(); ++j) entries[j][lane] = (*own[lane])[j];
  for (std::size_t lane = 0; lane < w; ++lane) {
    const auto lacks = [&](std::int32_t p) {
      return p >= 0 && !std::binary_search(has[lane].begin(), has[lane].end(), p);
    };
    for (std::size_t j = own[lane]->size(); j < longest; ++j) {
      auto taken = std::find_if(entries[j].begin(), entries[j].end(), lacks);
      if (taken != entries[j].end()) {
        entries[j][lane] = *taken;
        continue;
      }
      const auto lacked = std::find_if(slots_here.begin(), slots_here.end(), lacks);
      if (lacked == slots_here.end())
        throw std::logic_error("lane group: a lane short of springs at a mass lacks none of its slots");
      entries[j][lane] = *lacked;
    }
  }
  return entries;
}

}  // namespace

// Each lane's own order (LaneView::own_start) at the masses where the robots'
// orders conflict: every lane's "end a" slots padded to the longest lane's,
// then its "end b" slots likewise. The other masses take the merged lists.
void LaneGroup::list_own_orders(const Chains& as_a, const Chains& as_b, const std::vector<bool>& conflicts) {
  const std::size_t w = width_, n_robots = robots_.size();
  const auto robot_of = [&](std::size_t lane) { return lane < n_robots ? lane : 0; };
  own_start_.assign(1, 0);
  own_split_.clear();
  own_row_start_.assign(1, 0);
  own_row_.clear();
  own_lanes_.clear();
  std::vector<std::vector<std::int32_t>> has(w);
  std::vector<const std::vector<std::int32_t>*> own(w);
  std::vector<std::int32_t> slots_here;
  for (std::size_t i = 0; i < shape_.n_masses; ++i) {
    const auto entries = [&] { return static_cast<std::int32_t>(own_row_start_.size() - 1); };
    if (!conflicts[i]) {  // the merged list: no entries
      own_split_.push_back(entries());
      own_start_.push_back(entries());
      continue;
    }
    slots_here.assign(shape_.node_spring.begin() + shape_.node_spring_start[i],
                      shape_.node_spring.begin() + shape_.node_spring_start[i + 1]);
    for (std::size_t lane = 0; lane < w; ++lane) {
      const std::size_t r = robot_of(lane);
      has[lane] = as_a[i][r];
      has[lane].insert(has[lane].end(), as_b[i][r].begin(), as_b[i][r].end());
      std::sort(has[lane].begin(), has[lane].end());
    }
    for (const Chains* parts : {&as_a, &as_b}) {
      for (std::size_t lane = 0; lane < w; ++lane) own[lane] = &(*parts)[i][robot_of(lane)];
      for (const std::vector<std::int32_t>& entry : own_entries(own, has, slots_here)) add_own_entry(entry);
      (parts == &as_a ? own_split_ : own_start_).push_back(entries());
    }
  }
  own_lanes_.resize(own_lanes_.size() + 8, 0);  // a mask's load may read a few bytes on
}

// One entry of the lanes' own orders, `slots` by lane, as rows: the slot most
// lanes take, then each other slot with the lanes that take it.
void LaneGroup::add_own_entry(const std::vector<std::int32_t>& slots) {
  std::vector<std::int32_t> rows = slots;
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  const auto lanes_of = [&](std::int32_t p) {
    unsigned bits = 0;
    for (std::size_t lane = 0; lane < slots.size(); ++lane)
      if (slots[lane] == p) bits |= 1u << lane;
    return bits;
  };
  std::stable_sort(rows.begin(), rows.end(), [&](std::int32_t x, std::int32_t y) {
    return std::popcount(lanes_of(x)) > std::popcount(lanes_of(y));
  });
  for (const std::int32_t p : rows) {
    own_row_.push_back(p);
    own_lanes_.push_back(static_cast<std::uint8_t>(lanes_of(p)));
  }
  own_row_start_.push_back(static_cast<std::int32_t>(own_row_.size()));
}

void LaneGroup::place(std::size_t lane, const Model& m) {
  const std::size_t r = static_cast<std::size_t>(
      std::find(robots_.begin(), robots_.end(), &m) - robots_.begin());
  const std::size_t w = width_;
  // absent masses: no mass to move (1 kg that never accelerates)
  for (std::size_t u = 0; u < shape_.n_masses; ++u) {
    mass_[u * w + lane] = 1.0;
    inv_mass_[u * w + lane] = free_x_[u * w + lane] = free_y_[u * w + lane] = free_z_[u * w + lane] = 0.0;
  }
  for (std::size_t i = 0; i < m.n_masses; ++i) {
    const std::size_t at = static_cast<std::size_t>(mass_at_[r][i]) * w + lane;
    mass_[at] = m.mass[i];
    inv_mass_[at] = m.inv_mass[i];
    free_x_[at] = m.free_x[i];
    free_y_[at] = m.free_y[i];
    free_z_[at] = m.free_z[i];
  }
  // absent springs pull with exactly zero (core/spring_attributes.hpp)
  const SpringParameters<double> absent = absent_spring();
  for (std::size_t p = 0; p < shape_.n_springs; ++p)
    for_each_parameter([&](std::vector<double>& lanes, double value) { lanes[p * w + lane] = value; }, slot_,
                       absent);
  for (std::size_t s = 0; s < m.n_springs; ++s) {
    const std::size_t at = static_cast<std::size_t>(slot_at_[r][s]) * w + lane;
    for_each_parameter([&](std::vector<double>& lanes, const std::vector<double>& springs) { lanes[at] = springs[s]; },
                       slot_, m.spring);
  }
  if (m.n_springs < shape_.n_springs || m.n_masses < shape_.n_masses) shape_.features.cables = true;
}

double LaneGroup::fill() const {
  double springs = 0.0;
  for (const Model* m : robots_) springs += static_cast<double>(m->n_springs);
  return springs / (static_cast<double>(width_) * static_cast<double>(shape_.n_springs));
}

LaneView LaneGroup::view() const {
  LaneView v;
  v.shape = &shape_;
  v.width = width_;
  v.mass = mass_.data();
  v.inv_mass = inv_mass_.data();
  v.free_x = free_x_.data();
  v.free_y = free_y_.data();
  v.free_z = free_z_.data();
  for_each_parameter([](const double*& view, const std::vector<double>& lanes) { view = lanes.data(); }, v.slot,
                     slot_);
  if (own_orders()) {
    v.own_start = own_start_.data();
    v.own_split = own_split_.data();
    v.own_row_start = own_row_start_.data();
    v.own_row = own_row_.data();
    v.own_lanes = own_lanes_.data();
  }
  return v;
}

// A diverged robot's lane stays still from now on: no spring pulls, no mass
// moves, every node back where it started, so that it cannot slow or spoil
// the others (lanes never mix, but NaNs and denormals cost time).
void LaneGroup::freeze(std::size_t lane, State& together) {
  const std::size_t w = width_;
  for (std::size_t p = 0; p < shape_.n_springs; ++p) slot_.k[p * w + lane] = 0.0;
  for (std::size_t u = 0; u < shape_.n_masses; ++u) {
    const std::size_t at = u * w + lane;
    inv_mass_[at] = free_x_[at] = free_y_[at] = free_z_[at] = 0.0;
    together.x[at] = frozen_x_[at];
    together.y[at] = frozen_y_[at];
    together.z[at] = frozen_z_[at];
    together.vx[at] = together.vy[at] = together.vz[at] = 0.0;
  }
}

namespace {

// Robot r's own state out of the lanes.
void take_out(const std::vector<std::int32_t>& mass_at, std::size_t w, std::size_t lane,
              const State& together, State& st) {
  st.t = together.t;
  for (std::size_t i = 0; i < mass_at.size(); ++i) {
    const std::size_t at = static_cast<std::size_t>(mass_at[i]) * w + lane;
    st.x[i] = together.x[at];
    st.y[i] = together.y[at];
    st.z[i] = together.z[at];
    st.vx[i] = together.vx[at];
    st.vy[i] = together.vy[at];
    st.vz[i] = together.vz[at];
  }
}

// The lanes with a node outside its robot's bounds or not finite (for the
// integrators that do not check as they step); absent masses never are.
unsigned lanes_out_of_bounds(const LaneView& v, const State& st, const StepScratch& s) {
  unsigned out = 0;
  const std::size_t w = v.width;
  for (std::size_t e = 0; e < mass_elements(v); ++e) {
    const std::size_t r = e % w;
    const double dx = st.x[e] - s.bound_x[r], dy = st.y[e] - s.bound_y[r], dz = st.z[e] - s.bound_z[r];
    const double r2 = dx * dx + dy * dy + dz * dz;
    const double v2 = st.vx[e] * st.vx[e] + st.vy[e] * st.vy[e] + st.vz[e] * st.vz[e];
    if (!(r2 <= s.bound_radius2[r] && v2 <= s.bound_speed2[r])) out |= 1u << r;
  }
  return out;
}

}  // namespace

std::vector<RunResult> LaneGroup::run(std::span<State* const> states, const RunOptions& o,
                                      const LaneKernels& kernels) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::size_t w = width_, n_robots = robots_.size();
  if (w > kernels.max_width)
    throw std::invalid_argument("a group of " + std::to_string(w) + " lanes cannot step on SIMD target " +
                                std::string(simd_target_name(kernels.target)) + " (at most " +
                                std::to_string(kernels.max_width) + " doubles per register)");
  std::vector<RunResult> results(n_robots);
  std::vector<RunBounds> bounds(w);
  for (std::size_t lane = 0; lane < w; ++lane) {
    const std::size_t r = lane < n_robots ? lane : 0;
    bounds[lane] = run_bounds(*robots_[r], *states[r], o);
  }

  // side by side: absent masses at rest at their robot's starting centre of
  // mass, inside its bounds whatever they are
  State together;
  together.t = states[0]->t;
  for (auto* v : {&together.x, &together.y, &together.z, &together.vx, &together.vy, &together.vz})
    v->assign(shape_.n_masses * w, 0.0);
  for (std::size_t lane = 0; lane < w; ++lane) {
    const std::size_t r = lane < n_robots ? lane : 0;
    const State& st = *states[r];
    for (std::size_t u = 0; u < shape_.n_masses; ++u) {
      together.x[u * w + lane] = bounds[lane].origin[0];
      together.y[u * w + lane] = bounds[lane].origin[1];
      together.z[u * w + lane] = bounds[lane].origin[2];
    }
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::size_t at = static_cast<std::size_t>(mass_at_[r][i]) * w + lane;
      together.x[at] = st.x[i];
      together.y[at] = st.y[i];
      together.z[at] = st.z[i];
      together.vx[at] = st.vx[i];
      together.vy[at] = st.vy[i];
      together.vz[at] = st.vz[i];
    }
  }
  frozen_x_ = together.x;
  frozen_y_ = together.y;
  frozen_z_ = together.z;

  const LaneView v = view();
  StepScratch scratch = make_scratch(v, kernels);
  for (std::size_t lane = 0; lane < w; ++lane) set_bounds(scratch, lane, bounds[lane]);
  for (std::size_t r = 0; r < n_robots; ++r) {
    results[r].com_start = center_of_mass(*robots_[r], *states[r]);
    results[r].threads = 1;
    results[r].simd = kernels.target;
    results[r].lanes = w;
    results[r].lane_fill = fill();
  }

  const std::uint64_t total_steps = run_steps(*robots_[0]);
  std::vector<std::uint64_t> steps(n_robots, total_steps);
  const unsigned all_lanes = (1u << w) - 1u;
  unsigned frozen = 0;  // lanes that stopped: their robot diverged (or copied one that did)
  for (std::uint64_t k = 1; k <= total_steps; ++k) {
    const int evaluations = step(v, together, scratch, false);
    for (std::size_t r = 0; r < n_robots; ++r)
      if (!((frozen >> r) & 1u)) results[r].force_evaluations += static_cast<std::uint64_t>(evaluations);
    const unsigned bad =
        (scratch.checked ? scratch.insane_lanes : lanes_out_of_bounds(v, together, scratch)) & ~frozen;
    if (bad == 0) continue;
    for (std::size_t lane = 0; lane < w; ++lane) {
      if (!((bad >> lane) & 1u)) continue;
      if (lane < n_robots) {
        // as run() would: the robot's state at the step that was caught, and why
        take_out(mass_at_[lane], w, lane, together, *states[lane]);
        results[lane].status = RunStatus::diverged;
        results[lane].cause = check_bounds(*robots_[lane], *states[lane], bounds[lane]);
        steps[lane] = k;
      }
      freeze(lane, together);
      frozen |= 1u << lane;
    }
    if ((frozen & all_lanes) == all_lanes) break;
  }

  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (std::size_t r = 0; r < n_robots; ++r) {
    if (!((frozen >> r) & 1u)) take_out(mass_at_[r], w, r, together, *states[r]);
    finish_result(*robots_[r], *states[r], steps[r], wall / static_cast<double>(n_robots), results[r]);
  }
  return results;
}

}  // namespace springbok
