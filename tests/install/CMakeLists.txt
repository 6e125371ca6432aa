# The installed product (issue 15): `cmake --install` into a fresh prefix and a 2-scenario
# closed loop on 2 MPI ranks run from an empty directory with only the prefix on PATH
# (installed_prefix.sh says what it checks). Needs the data directory (skipped without it).
add_test(NAME install.prefix_runs_outside_the_source_tree
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_prefix.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${graceloop_test_data} ${CMAKE_CURRENT_BINARY_DIR}/work ${MPIEXEC_EXECUTABLE})
set_tests_properties(install.prefix_runs_outside_the_source_tree PROPERTIES LABELS "mpi" TIMEOUT 600 COST 9 SKIP_RETURN_CODE 77)
