# Slurm for real: a one-node cluster of the tests' own (cluster.sh, started
# and stopped as ctest fixtures), the project's scripts submitted to it with
# sbatch and stopped with scancel and scontrol (slurm_case.sh), and an install
# into a prefix outside the checkout whose scripts are submitted too
# (install_case.sh). Needs root and Debian's slurmctld slurmd slurm-client
# munge: without them the tests fail, naming the packages. `ctest -L slurm`.
set(SPRINGBOK_CLUSTER_DIR ${CMAKE_CURRENT_BINARY_DIR}/cluster)
# outside the checkout, so that the installed files are seen not to name it;
# one per build tree
string(MD5 _build_hash ${PROJECT_BINARY_DIR})
string(SUBSTRING ${_build_hash} 0 8 _build_hash)
set(SPRINGBOK_TEST_PREFIX /tmp/springbok-install-${_build_hash})

add_test(NAME slurm_cluster_start COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh start ${SPRINGBOK_CLUSTER_DIR})
add_test(NAME slurm_cluster_stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster.sh stop ${SPRINGBOK_CLUSTER_DIR})
set_tests_properties(slurm_cluster_start PROPERTIES FIXTURES_SETUP slurm_cluster LABELS slurm TIMEOUT 60)
set_tests_properties(slurm_cluster_stop PROPERTIES FIXTURES_CLEANUP slurm_cluster LABELS slurm TIMEOUT 120)

add_test(NAME slurm_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_case.sh install)
add_test(NAME slurm_install_remove COMMAND ${CMAKE_COMMAND} -E rm -rf ${SPRINGBOK_TEST_PREFIX} ${SPRINGBOK_TEST_PREFIX}.moved)
set_tests_properties(slurm_install PROPERTIES FIXTURES_SETUP slurm_install LABELS slurm TIMEOUT 120)
set_tests_properties(slurm_install_remove PROPERTIES FIXTURES_CLEANUP slurm_install LABELS slurm TIMEOUT 60)

set(_slurm_env "CLUSTER_DIR=${SPRINGBOK_CLUSTER_DIR};SPRINGBOK_BIN=$<TARGET_FILE:springbok>;BUILD_LAUNCH=${PROJECT_BINARY_DIR}/launch;INSTALL_PREFIX=${SPRINGBOK_TEST_PREFIX};SOURCE_DIR=${PROJECT_SOURCE_DIR};BUILD_DIR=${PROJECT_BINARY_DIR}")
set_tests_properties(slurm_install PROPERTIES ENVIRONMENT "${_slurm_env}")

# in parallel where ctest -j allows: requeued jobs wait ~2 minutes in the queue
# (cred_expire), and the others run meanwhile; the time-limit case first (COST)
foreach(case build_tree installed cpus refusal usr1_batch time_limit requeue cancel_resume array mpirun)
  add_test(NAME slurm_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_case.sh ${case})
  set_tests_properties(slurm_${case} PROPERTIES
    LABELS slurm
    FIXTURES_REQUIRED slurm_cluster
    TIMEOUT 900
    ENVIRONMENT "${_slurm_env}")
endforeach()
set_tests_properties(slurm_installed PROPERTIES FIXTURES_REQUIRED "slurm_cluster;slurm_install")
set_tests_properties(slurm_time_limit PROPERTIES TIMEOUT 1500 COST 1000)
foreach(case usr1_batch requeue array)
  set_tests_properties(slurm_${case} PROPERTIES COST 500)
endforeach()
