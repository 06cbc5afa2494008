# Evolution: the island GA and its baselines over the bodies of body/ —
# individuals, selection, algorithms, islands, migration — and the run's
# config. Plain deterministic C++: no MPI, no HDF5, no files except reading
# run configs.
add_library(springbok_evolution
  individual.cpp
  selection.cpp
  algorithm.cpp
  migration.cpp
  archipelago.cpp
  evolve.cpp
  migrant_exchange.cpp
  merge_groups.cpp
  config.cpp
  toml_reader.cpp
  config_file.cpp
  config_hash.cpp
)
target_include_directories(springbok_evolution PUBLIC ${PROJECT_SOURCE_DIR})
# proto: how its types are written (serialize.hpp) and the run's config hash
target_link_libraries(springbok_evolution PUBLIC springbok_body springbok_core springbok_proto
  PRIVATE tomlplusplus::tomlplusplus)
