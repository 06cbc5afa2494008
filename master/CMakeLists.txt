# The master's side of distributed evaluation.
add_library(springbok_master mpi_evaluator.cpp schedule.cpp hang_watch.cpp request_size.cpp in_process_evaluator.cpp
  dispatch_stats.cpp)
target_include_directories(springbok_master PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_master PUBLIC springbok_proto springbok_mpi springbok_evolution
  PRIVATE spdlog::spdlog)
