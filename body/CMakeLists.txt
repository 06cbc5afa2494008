# What a body is and how it is scored: the genome encodings and the models they
# decode to, fitness and its perturbations, and the in-process evaluator. What
# workers, the study and the GA share; plain deterministic C++ over
# springbok_core, with no GA, MPI, HDF5 or files.
add_library(springbok_body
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
  individual_id.cpp
  evaluator.cpp
)
target_include_directories(springbok_body PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_body PUBLIC springbok_core)
