# The simulator: model, state, forces, integrators, energy, scenes. No MPI, HDF5,
# cereal or logging here.
add_library(springbok_core
  model.cpp
  spring_order.cpp
  primitives.cpp
  forces.cpp
  impulses.cpp
  step.cpp
  stiffness.cpp
  implicit_euler.cpp
  stability.cpp
  simd_target.cpp
  lane_view.cpp
  lane_kernel.cpp
  ledger.cpp
  ledger_blocks.cpp
  thread_choice.cpp
  step_team.cpp
  energy.cpp
  simulation.cpp
  lane_group.cpp
  lane_schedule.cpp
  batch.cpp
  strict_toml.cpp
  scene.cpp
  scene_time_step.cpp
  scene_writer.cpp
)
target_include_directories(springbok_core PUBLIC ${PROJECT_SOURCE_DIR})
# PUBLIC: strict_toml.hpp, which evolution/ reads its configs with, speaks toml++ types,
# and stiffness.hpp Eigen's sparse matrices
target_link_libraries(springbok_core PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus Eigen3::Eigen
                                     PRIVATE hwy::hwy)
