add_executable(test_parallel_mpi test_collective.cpp test_row_share.cpp)
target_link_libraries(test_parallel_mpi PRIVATE graceloop::parallel graceloop::testing graceloop::gtest_mpi_main)
graceloop_mpi_test(parallel.collective_2ranks RANKS 2 COMMAND $<TARGET_FILE:test_parallel_mpi>)

# The whole program on 2 ranks: success, an error on one rank inside collective() (every
# rank exits 1 with the message), and an error while the other rank waits in MPI_Barrier
# (the job is aborted, not hung: the test's timeout would catch a hang).
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(mpirun ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe --allow-run-as-root -x OPENBLAS_NUM_THREADS=1)
add_test(NAME parallel.mpi_check_ok COMMAND ${expect} 0 "mpi-check ok: 2 ranks" ${mpirun} $<TARGET_FILE:graceloop> mpi-check)
add_test(NAME parallel.error_in_collective_ends_all_ranks
  COMMAND ${expect} 1 "rank 1: deliberate failure on rank 1" ${mpirun} $<TARGET_FILE:graceloop> mpi-check --fail-rank 1 --where collective)
add_test(NAME parallel.error_while_others_wait_aborts
  COMMAND ${expect} nonzero "deliberate failure on rank 0" ${mpirun} $<TARGET_FILE:graceloop> mpi-check --fail-rank 0 --where barrier)
set_tests_properties(parallel.mpi_check_ok parallel.error_in_collective_ends_all_ranks parallel.error_while_others_wait_aborts
  PROPERTIES LABELS "mpi" TIMEOUT 60)
