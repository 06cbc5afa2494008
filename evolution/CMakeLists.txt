# Evolution: genomes, their decoding into models, fitness, and the island GA
# with its baselines. Plain deterministic C++ over springbok_core: no MPI, no
# HDF5, no files except reading run configs.
add_library(springbok_evolution
  random.cpp
  distributions.cpp
  gene_operators.cpp
  material_table.cpp
  cell_operators.cpp
  voxel_body.cpp
  gait_space.cpp
  material_space.cpp
  voxel_space.cpp
  sphere_space.cpp
  cppn.cpp
  cppn_space.cpp
  genome_space.cpp
  perturbation.cpp
  fitness.cpp
  evaluator.cpp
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
)
target_include_directories(springbok_evolution PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_evolution PUBLIC springbok_core PRIVATE tomlplusplus::tomlplusplus)
