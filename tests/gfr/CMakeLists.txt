graceloop_test(test_gfr SOURCES test_gfr.cpp test_stochastic.cpp test_noise_model.cpp
  DEPS graceloop::gfr graceloop::sensors GTest::gtest_main)
target_compile_definitions(test_gfr PRIVATE GRACELOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The recovery under real mpiexec on 1, 2 and 4 ranks (oversubscribed on 2 cores).
add_executable(test_gfr_mpi test_recovery_mpi.cpp)
target_link_libraries(test_gfr_mpi PRIVATE graceloop::gfr graceloop::testing graceloop::gtest_mpi_main)
foreach(ranks 1 2 4)
  graceloop_mpi_test(gfr.recovery_${ranks}ranks RANKS ${ranks} COMMAND $<TARGET_FILE:test_gfr_mpi>)
  set_tests_properties(gfr.recovery_${ranks}ranks PROPERTIES COST 25)
endforeach()
# GCC 12 reports -Wmaybe-uninitialized inside Eigen 3.4's AVX-512 GEMM kernels (a false
# positive in the intrinsics headers, not in this code); the tests use Eigen products as
# their serial references.
target_compile_options(test_gfr PRIVATE -Wno-maybe-uninitialized)
target_compile_options(test_gfr_mpi PRIVATE -Wno-maybe-uninitialized)

# Benchmark (label bench, excluded from the default run): docs/performance.md.
add_executable(bench_gfr bench_gfr.cpp)
graceloop_benchmark(bench_gfr)
target_link_libraries(bench_gfr PRIVATE graceloop::gfr)
target_compile_options(bench_gfr PRIVATE -Wno-maybe-uninitialized)
graceloop_mpi_test(gfr.bench_assembly_1rank RANKS 1 COMMAND $<TARGET_FILE:bench_gfr> LABELS bench)
graceloop_mpi_test(gfr.bench_assembly_2ranks RANKS 2 COMMAND $<TARGET_FILE:bench_gfr> LABELS bench)

# The command end to end on 2 ranks (needs gravity/eigen-6s.gfc in the data directory).
add_test(NAME gfr.command_2ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmd_gfr_test.sh $<TARGET_FILE:graceloop> $<TARGET_FILE:bench_gfr> ${graceloop_test_data}
          ${CMAKE_CURRENT_BINARY_DIR}/cmd_gfr ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe --allow-run-as-root -x OPENBLAS_NUM_THREADS=1)
set_tests_properties(gfr.command_2ranks PROPERTIES LABELS "mpi;data" TIMEOUT 300 COST 14 SKIP_RETURN_CODE 77
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Issue 12's Monte Carlo acceptance: 8 realisations of the quick campaign's standard scenario
# recovered to d/o 20 with the welch, budget and paper models on 2 ranks (~3-4 min on 2 cores;
# label montecarlo).
add_test(NAME gfr.montecarlo_formal_equals_true
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_test.sh $<TARGET_FILE:graceloop> ${PROJECT_SOURCE_DIR} ${graceloop_test_data}
          ${CMAKE_CURRENT_BINARY_DIR}/montecarlo ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe --allow-run-as-root -x OPENBLAS_NUM_THREADS=1)
set_tests_properties(gfr.montecarlo_formal_equals_true PROPERTIES LABELS "montecarlo" TIMEOUT 1500 COST 110 SKIP_RETURN_CODE 77
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
