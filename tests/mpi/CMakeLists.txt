# Distributed runs under mpirun, started with launch/local.sh as a user would.
add_executable(mpi_fault_runner fault_runner.cpp)
target_link_libraries(mpi_fault_runner PRIVATE springbok_cli)
add_dependencies(springbok_tests springbok mpi_fault_runner)

foreach(case determinism_gait determinism_morphology two_ranks three_ranks_resume kill_and_resume
             kill_master_anywhere signal_and_resume split_run slurm_requeue damaged_checkpoint
             worker_throws slow_worker genome_throws worker_setup_fails worker_dies worker_hangs worker_stopped
             every_worker_hangs bad_input_ends_every_rank)
  add_test(NAME mpi_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh ${case})
  set_tests_properties(mpi_${case} PROPERTIES
    LABELS mpi
    TIMEOUT 600
    # two cores: distributed cases run one at a time, not beside each other;
    # started before the unit tests (COST), which fill the other core meanwhile
    RESOURCE_LOCK mpi
    COST 100
    ENVIRONMENT "SPRINGBOK_EXE=$<TARGET_FILE:springbok>;FAULT_RUNNER=$<TARGET_FILE:mpi_fault_runner>;SOURCE_DIR=${PROJECT_SOURCE_DIR};WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cases")
endforeach()

# the launch scripts that cannot run here (Slurm) at least parse
add_test(NAME launch_scripts_parse
  COMMAND bash -c "for s in ${PROJECT_SOURCE_DIR}/launch/*.sh ${PROJECT_SOURCE_DIR}/launch/*.sbatch; do bash -n \"$s\" || exit 1; done")
set_tests_properties(launch_scripts_parse PROPERTIES LABELS mpi)

# when evolve refuses N processes that each see an MPI world of one
springbok_add_test(launcher_tasks_test SOURCES launcher_tasks_test.cpp LIBS springbok_mpi)
