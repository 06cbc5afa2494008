# Trajectory output: HDF5 files with an XDMF sidecar. HDF5 stays private here so
# the core never sees it.
add_library(springbok_io trajectory_writer.cpp)
target_include_directories(springbok_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_io PUBLIC springbok_core PRIVATE HDF5::HDF5)
