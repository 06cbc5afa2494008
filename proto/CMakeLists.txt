# The wire types between master and workers, and their encoding with cereal.
# No MPI here: the messages are bytes, sent by whoever links mpi/. What they
# carry is the bodies' plain values (genomes, fitness, evaluation settings).
find_package(cereal REQUIRED)
add_library(springbok_proto codec.cpp)
target_include_directories(springbok_proto PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_proto PUBLIC springbok_body cereal::cereal)
