springbok_add_test(trajectory_writer_test SOURCES trajectory_writer_test.cpp LIBS springbok_io HDF5::HDF5)
springbok_add_test(run_file_test SOURCES run_file_test.cpp LIBS springbok_io springbok_proto HDF5::HDF5)

# the sidecar as meshio and ParaView read it (skipped where the reader is missing)
foreach(reader meshio paraview)
  add_test(NAME xdmf_${reader}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_readers_test.py ${reader}
      $<TARGET_FILE:springbok> ${PROJECT_SOURCE_DIR}/scenes/walking_cube.toml
      ${CMAKE_CURRENT_BINARY_DIR}/xdmf_${reader})
  set_tests_properties(xdmf_${reader} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS xdmf)
endforeach()
springbok_add_test(migrant_files_test SOURCES migrant_files_test.cpp LIBS springbok_io HDF5::HDF5)
springbok_add_test(run_file_damage_test SOURCES run_file_damage_test.cpp LIBS springbok_io springbok_proto HDF5::HDF5)
