# The Slurm scripts, with where springbok is written into them: sbatch runs a
# copy of a script from its spool, so a script cannot look beside itself.
#   build/launch/slurm.sbatch ...           this build tree's binary
#   PREFIX/share/springbok/launch/...       the installed binary (cmake --install)
# The checkout's own launch/*.sbatch find springbok from where they are
# submitted (a checkout with build/springbok) or on PATH.
set(SPRINGBOK_SLURM_SCRIPTS slurm.sbatch slurm_array.sbatch slurm_run.sh)

set(SPRINGBOK_CONFIGURED_EXE ${PROJECT_BINARY_DIR}/springbok)
set(SPRINGBOK_CONFIGURED_LAUNCH ${PROJECT_BINARY_DIR}/launch)
foreach(script ${SPRINGBOK_SLURM_SCRIPTS})
  configure_file(${script} ${PROJECT_BINARY_DIR}/launch/${script} @ONLY)
endforeach()

# at install time, so that `cmake --install build --prefix PREFIX` writes PREFIX
install(CODE "
  set(SPRINGBOK_CONFIGURED_EXE \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/springbok\")
  set(SPRINGBOK_CONFIGURED_LAUNCH \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/springbok/launch\")
  foreach(script ${SPRINGBOK_SLURM_SCRIPTS})
    set(to \"\$ENV{DESTDIR}\${SPRINGBOK_CONFIGURED_LAUNCH}/\${script}\")
    message(STATUS \"Installing: \${to}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/\${script}\" \"\${to}\" @ONLY)
    list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${to}\")
  endforeach()
")
install(DIRECTORY configs DESTINATION ${CMAKE_INSTALL_DATADIR}/springbok/launch)
