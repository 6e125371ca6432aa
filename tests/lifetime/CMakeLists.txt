graceloop_test(test_lifetime SOURCES test_lifetime.cpp DEPS graceloop::lifetime graceloop::dynamics graceloop::io spdlog::spdlog GTest::gtest_main)
# The command end to end on 2 ranks, with a resumed run (Debian's python3 with h5py).
find_program(GRACELOOP_LIFETIME_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME lifetime.command_2ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmd_lifetime_test.sh $<TARGET_FILE:graceloop> ${GRACELOOP_LIFETIME_PYTHON}
          ${CMAKE_CURRENT_BINARY_DIR}/cmd_lifetime ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe --allow-run-as-root)
set_tests_properties(lifetime.command_2ranks PROPERTIES LABELS "mpi" TIMEOUT 300 COST 7
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
