// Robots stepped side by side, one per lane of every register
// (core/lane_view.hpp), each ending bit for bit where run() takes it alone.
//
// The robots of a group share one shape: the union of theirs. A mass of the
// union is a site (ModelSpec::site_space: a corner of the grid the robots were
// cut from, or the mass index), a spring an ordered pair of sites. In a lane
// whose robot lacks a mass, that mass is frozen (no mass to move, no force that
// reaches it); lacking a spring, the spring pulls with exactly zero (a cable
// that is always slack), and a sum plus or minus zero is that sum. Each mass
// adds its springs in an order that keeps every robot's own order (spring
// order), so every sum is the one the robot alone computes. Where the robots'
// orders cannot be merged (a body missing an early cell numbers the springs of
// a shared corner otherwise), each lane sums that mass's springs in its own
// robot's order (LaneView::own_start). A gait population's robots
// all have one shape, which is then the union itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/lane_view.hpp"
#include "core/model.hpp"
#include "core/simulation.hpp"

namespace springbok {

struct LaneKernels;
struct State;

// Same time step, duration, integrator (one that steps side by side),
// gravity, damping, drag, breathing clock, ground and site space: robots that
// may share lanes if their shapes merge.
bool same_lane_settings(const Model& a, const Model& b);

class LaneGroup {
 public:
  // The union of the robots' shapes, `width` lanes (1, 2, 4 or 8, at least as
  // many as robots; lanes beyond them run copies of the first robot). Empty
  // when the robots' settings differ, or when their spring orders conflict
  // and their springs fill less than `min_own_density` of robots x union
  // springs (checked before the own orders are listed, which costs).
  static std::optional<LaneGroup> make(std::span<const Model* const> robots, std::size_t width,
                                       double min_own_density = 0.0);

  std::size_t width() const { return width_; }
  std::size_t robots() const { return robots_.size(); }
  std::size_t union_masses() const { return shape_.n_masses; }
  std::size_t union_springs() const { return shape_.n_springs; }
  // How full the lanes are: the robots' springs over width x union springs.
  double fill() const;
  // Whether each lane sums its springs in its own order (LaneView::own_start).
  bool own_orders() const { return !own_row_.empty(); }

  LaneView view() const;

  // Runs every robot r from *states[r] for its duration with the kernels given
  // (OpenMP off, no ledger, no observer) and leaves its final state there
  // (when diverged, the state of the step that was caught), with the
  // RunResult run() gives it (the group's wall time split evenly).
  std::vector<RunResult> run(std::span<State* const> states, const RunOptions& options,
                             const LaneKernels& kernels);

 private:
  LaneGroup() = default;
  using Chains = std::vector<std::vector<std::vector<std::int32_t>>>;  // [mass][robot]: slots in order
  void share_topology();
  bool merge_topologies(double min_own_density);
  void list_own_orders(const Chains& as_a, const Chains& as_b, const std::vector<bool>& conflicts);
  void add_own_entry(const std::vector<std::int32_t>& slots);
  void place(std::size_t lane, const Model& robot);
  void freeze(std::size_t lane, State& together);

  std::vector<const Model*> robots_;
  std::size_t width_ = 1;
  Model shape_;  // the union's topology and settings; its per-robot arrays stay empty
  // per robot: union index of each of its masses and slot of each of its springs
  std::vector<std::vector<std::int32_t>> mass_at_, slot_at_;
  // the robots' parameters side by side (core/lane_view.hpp)
  std::vector<double> mass_, inv_mass_, free_x_, free_y_, free_z_;
  SpringParameters<std::vector<double>> slot_;
  // LaneView::own_start and the rest, when orders conflict
  std::vector<std::int32_t> own_start_, own_split_, own_row_start_, own_row_;
  std::vector<std::uint8_t> own_lanes_;
  std::vector<double> frozen_x_, frozen_y_, frozen_z_;  // where absent masses sit
};

}  // namespace springbok
