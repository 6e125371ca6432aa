# Truth and background on 1 and 2 real MPI ranks (needs EIGEN-6S, FES2004 and the EOP).
add_executable(test_background_mpi test_background_mpi.cpp)
target_include_directories(test_background_mpi PRIVATE ${PROJECT_SOURCE_DIR}/tests/gfr)
target_link_libraries(test_background_mpi PRIVATE graceloop::background graceloop::tides graceloop::testing graceloop::gtest_mpi_main)
target_compile_options(test_background_mpi PRIVATE -Wno-maybe-uninitialized)
foreach(ranks 1 2)
  graceloop_mpi_test(background.mismatch_${ranks}ranks RANKS ${ranks} COMMAND $<TARGET_FILE:test_background_mpi> LABELS data)
  set_tests_properties(background.mismatch_${ranks}ranks PROPERTIES COST 8)
endforeach()
