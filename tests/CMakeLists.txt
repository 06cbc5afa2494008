include(${CMAKE_CURRENT_SOURCE_DIR}/add_test.cmake)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(viewer)
add_subdirectory(body)
add_subdirectory(evolution)
add_subdirectory(proto)
add_subdirectory(master)
add_subdirectory(mpi)
add_subdirectory(slurm)
add_subdirectory(study)
add_subdirectory(docs)
add_subdirectory(rooms)

# how launch/test_fuzz.sh tells HDF5's own findings from springbok's
add_test(NAME fuzz_report_rules COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/report_rules_test.sh)
set_tests_properties(fuzz_report_rules PROPERTIES LABELS fuzz_report_rules)
