springbok_add_test(evolution_random_test SOURCES random_test.cpp LIBS springbok_body)
# the tests below build their genome spaces from the GA's default run config
springbok_add_test(genome_operators_test SOURCES genome_operators_test.cpp LIBS springbok_evolution)
springbok_add_test(cppn_test SOURCES cppn_test.cpp LIBS springbok_evolution)
springbok_add_test(decode_test SOURCES decode_test.cpp LIBS springbok_evolution)
springbok_add_test(voxel_body_test SOURCES voxel_body_test.cpp LIBS springbok_body)
springbok_add_test(fitness_test SOURCES fitness_test.cpp LIBS springbok_evolution)
