# MPI for master and workers: the session and non-blocking message passing.
find_package(MPI REQUIRED COMPONENTS C)
add_library(springbok_mpi session.cpp endpoint.cpp launcher_tasks.cpp)
target_include_directories(springbok_mpi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_mpi PUBLIC MPI::MPI_C)
# the C API only: mpi.h would otherwise pull in the removed C++ bindings
target_compile_definitions(springbok_mpi PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
