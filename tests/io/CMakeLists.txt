springbok_add_test(trajectory_writer_test SOURCES trajectory_writer_test.cpp LIBS springbok_io HDF5::HDF5)
