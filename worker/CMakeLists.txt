# A worker rank: evaluates the master's requests with the simulator's batch API.
# It decodes and scores bodies: it links no GA.
add_library(springbok_worker worker.cpp)
target_include_directories(springbok_worker PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_worker PUBLIC springbok_proto springbok_mpi springbok_body OpenMP::OpenMP_CXX)
