graceloop_test(test_io SOURCES test_hdf5.cpp test_signal_cleanup.cpp DEPS graceloop::io GTest::gtest_main)
# The same library writing one parallel file from 2 real MPI ranks.
add_executable(test_io_mpi test_hdf5_mpi.cpp)
target_link_libraries(test_io_mpi PRIVATE graceloop::io graceloop::testing graceloop::gtest_mpi_main)
graceloop_mpi_test(io.parallel_hdf5_2ranks RANKS 2 COMMAND $<TARGET_FILE:test_io_mpi>)
