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
  build_info.cpp
)
target_include_directories(springbok_core PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# what core/build_info.hpp reports: the version and flags (at configure time)
# and the commit (at every build)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _springbok_bt)
get_property(_springbok_opts DIRECTORY PROPERTY COMPILE_OPTIONS)
list(JOIN _springbok_opts " " _springbok_opts)
set(SPRINGBOK_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_springbok_bt}} ${_springbok_opts}")
configure_file(build_flags.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_flags.hpp @ONLY)
add_custom_target(springbok_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp -P ${CMAKE_CURRENT_SOURCE_DIR}/build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp
  VERBATIM)
add_dependencies(springbok_core springbok_commit)
# PUBLIC: strict_toml.hpp, which evolution/ reads its configs with, speaks toml++ types,
# and stiffness.hpp Eigen's sparse matrices
target_link_libraries(springbok_core PUBLIC OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus Eigen3::Eigen
                                     PRIVATE hwy::hwy)
