springbok_add_test(trajectory_writer_test SOURCES trajectory_writer_test.cpp LIBS springbok_io HDF5::HDF5)
springbok_add_test(run_file_test SOURCES run_file_test.cpp LIBS springbok_io HDF5::HDF5)
