# The springbok command line.

# the walking-cube demo is compiled in, so `springbok simulate` runs with no file
set(SPRINGBOK_DEMO_SCENE ${PROJECT_SOURCE_DIR}/scenes/walking_cube.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SPRINGBOK_DEMO_SCENE})
file(READ ${SPRINGBOK_DEMO_SCENE} SPRINGBOK_DEMO_SCENE_TEXT)
configure_file(builtin_scene.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_scene.hpp @ONLY)

add_library(springbok_cli STATIC
  run_summary.cpp
  progress_bar.cpp
  tool_input.cpp
  memory_available.cpp
  simd_option.cpp
  simulate_command.cpp
  bench_command.cpp
  tool_commands.cpp
  evolve_command.cpp
  inspect_command.cpp
  child_process.cpp
  source_tree.cpp
  run_file_arguments.cpp
  report_command.cpp
  replay_command.cpp
  study_command.cpp
  audit_command.cpp
)
target_include_directories(springbok_cli PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(springbok_cli PUBLIC springbok_core springbok_io springbok_bench springbok_evolution springbok_run
  springbok_study springbok_master springbok_worker CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)

# view / render / plot run the scripts in viewer/, study its plot script in study/, report its script in
# run/, of this source tree, or of the install this binary is part of (cli/source_tree.hpp)
file(RELATIVE_PATH SPRINGBOK_PREFIX_FROM_BIN /${CMAKE_INSTALL_BINDIR} /)
set_source_files_properties(source_tree.cpp PROPERTIES
  COMPILE_DEFINITIONS "SPRINGBOK_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";SPRINGBOK_PREFIX_FROM_BIN=\"${SPRINGBOK_PREFIX_FROM_BIN}\";SPRINGBOK_DATA_FROM_PREFIX=\"${CMAKE_INSTALL_DATADIR}/springbok\"")

add_executable(springbok main.cpp)
target_link_libraries(springbok PRIVATE springbok_cli)
set_target_properties(springbok PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
