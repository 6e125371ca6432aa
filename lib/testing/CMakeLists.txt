# Helpers for the tests (not part of the program): data guards and an MPI-aware gtest main.
if(NOT GRACELOOP_TESTS)
  return()
endif()
graceloop_library(testing SOURCES testing.cpp limits.cpp DEPS graceloop::core GTest::gtest)
add_library(graceloop_gtest_mpi_main STATIC gtest_mpi_main.cpp)
add_library(graceloop::gtest_mpi_main ALIAS graceloop_gtest_mpi_main)
target_link_libraries(graceloop_gtest_mpi_main PUBLIC graceloop::parallel GTest::gtest)
