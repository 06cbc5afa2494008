# libFuzzer targets, one per reader of files and messages: each turns any
# bytes into a valid value or a clear error, and checks an invariant of what
# it read (launch/test_fuzz.sh runs them over corpus/<target>/).
function(springbok_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE SPRINGBOK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(springbok_fuzzers ${name})
endfunction()

add_custom_target(springbok_fuzzers)

springbok_add_fuzzer(scene_fuzzer SOURCES scene_fuzzer.cpp LIBS springbok_core springbok_proto)
springbok_add_fuzzer(config_fuzzer SOURCES config_fuzzer.cpp LIBS springbok_evolution springbok_proto)
springbok_add_fuzzer(message_fuzzer SOURCES message_fuzzer.cpp LIBS springbok_evolution springbok_proto)
springbok_add_fuzzer(genome_fuzzer SOURCES genome_fuzzer.cpp LIBS springbok_evolution springbok_proto)
springbok_add_fuzzer(run_file_fuzzer SOURCES run_file_fuzzer.cpp LIBS springbok_io springbok_proto HDF5::HDF5)
springbok_add_fuzzer(run_history_fuzzer SOURCES run_history_fuzzer.cpp LIBS springbok_io HDF5::HDF5)
springbok_add_fuzzer(migrant_file_fuzzer SOURCES migrant_file_fuzzer.cpp LIBS springbok_io springbok_proto HDF5::HDF5)

# the binary seeds of corpus/ (write_seeds.cpp says how they are made)
add_executable(write_seeds write_seeds.cpp)
target_link_libraries(write_seeds PRIVATE springbok_io springbok_proto HDF5::HDF5)
