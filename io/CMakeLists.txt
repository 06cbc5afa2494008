# Files: HDF5 trajectories with an XDMF sidecar, and evolution run files with
# their checkpoints. HDF5 stays private here so the core never sees it.
add_library(springbok_io trajectory_writer.cpp xdmf_sidecar.cpp run_file.cpp run_history.cpp hdf5_tables.cpp global_heap_check.cpp
            disk_sync.cpp file_format.cpp checked_bytes.cpp migrant_files.cpp run_lock.cpp output_paths.cpp)
target_include_directories(springbok_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_io PUBLIC springbok_core springbok_evolution PRIVATE springbok_proto HDF5::HDF5)
