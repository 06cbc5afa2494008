springbok_add_test(simulate_cli_test SOURCES simulate_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json HDF5::HDF5)
target_compile_definitions(simulate_cli_test PRIVATE SPRINGBOK_EXE="$<TARGET_FILE:springbok>")
add_dependencies(simulate_cli_test springbok)
springbok_add_test(evolve_cli_test SOURCES evolve_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(evolve_cli_test PRIVATE SPRINGBOK_EXE="$<TARGET_FILE:springbok>")
add_dependencies(evolve_cli_test springbok)
