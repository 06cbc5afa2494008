# A run's bookkeeping, for whoever owns the run: recording it (the run file,
# its checkpoints and history), drawing its progress, summarising it and
# writing its champion's scene. The command line only parses and dispatches.
# springbok_run_files is the part that reads runs without running one (inspect,
# the Python module): no MPI, master or worker.
add_library(springbok_run_files STATIC
  run_reading.cpp
  evolve_summary.cpp
  champion_scene.cpp
)
target_include_directories(springbok_run_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_run_files PUBLIC springbok_core springbok_body springbok_evolution springbok_io
  nlohmann_json::nlohmann_json)

add_library(springbok_run STATIC
  run_recorder.cpp
  evolve_progress.cpp
  evolve_run.cpp
  stop_signal.cpp
  console_log.cpp
)
target_include_directories(springbok_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_run PUBLIC springbok_run_files springbok_core springbok_body springbok_evolution springbok_io
  springbok_master springbok_worker springbok_mpi springbok_proto OpenMP::OpenMP_CXX
  PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog)
