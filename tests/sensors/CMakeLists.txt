graceloop_test(test_sensors SOURCES test_budget.cpp test_lri.cpp test_noise.cpp test_user_asd.cpp
  DEPS graceloop::sensors graceloop::spectra graceloop::io graceloop::testing GTest::gtest_main)
target_compile_definitions(test_sensors PRIVATE GRACELOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Debian's python3 with numpy/scipy/h5py (a pyenv python3 earlier in PATH may lack them).
find_program(GRACELOOP_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRACELOOP_SYSTEM_PYTHON)
  find_program(GRACELOOP_SYSTEM_PYTHON python3)
endif()
set(mpiexec_args ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root -x OPENBLAS_NUM_THREADS=1)

# The whole noise stage on 1 and on 2 real MPI ranks: the series must be identical bit for bit.
add_test(NAME sensors.series_1_vs_2_ranks_bit_identical
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ranks_identical.sh $<TARGET_FILE:graceloop> ${GRACELOOP_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/ranks ${mpiexec_args})
set_tests_properties(sensors.series_1_vs_2_ranks_bit_identical PROPERTIES LABELS "mpi" TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# graceloop spectrum --method welch against scipy.signal.welch on the same series (1e-6).
add_test(NAME sensors.welch_matches_scipy
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/welch_vs_scipy.sh $<TARGET_FILE:graceloop> ${GRACELOOP_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/welch)
set_tests_properties(sensors.welch_matches_scipy PROPERTIES LABELS "unit" TIMEOUT 120)

# Bad input at the command line: clear errors naming the key.
add_test(NAME sensors.cli_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:graceloop> ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/bad)
set_tests_properties(sensors.cli_bad_input PROPERTIES LABELS "unit" TIMEOUT 60)

# Benchmark: one month of 3-axis noise for the pair (+ LRI) at 5 s and at 1 s.
add_test(NAME sensors.bench_month_series
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_series.sh $<TARGET_FILE:graceloop> ${CMAKE_CURRENT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/bench)
set_tests_properties(sensors.bench_month_series PROPERTIES LABELS "bench" TIMEOUT 600)

# The orbit file as the source of the orbit conditions (budget and series).
add_test(NAME sensors.orbit_file_conditions
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/orbit_cli.sh $<TARGET_FILE:graceloop> ${GRACELOOP_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/orbit)
set_tests_properties(sensors.orbit_file_conditions PROPERTIES LABELS "unit" TIMEOUT 60)

# Noise of the user's own (tables, expressions, per-axis components) through the noise stage.
add_test(NAME sensors.user_asd_series
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/user_asd_series.sh $<TARGET_FILE:graceloop> ${GRACELOOP_SYSTEM_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/user_asd)
set_tests_properties(sensors.user_asd_series PROPERTIES LABELS "unit" TIMEOUT 120)

# Benchmark (label bench): the month's series made in-process against its limits measured in
# the same run (Philox draws and FFTW pairs alone, FFTW_MEASURE plans, the FMA peak, a plain
# write and SHA-256 of the same bytes); docs/performance.md, "Benchmarks and their limits".
add_executable(bench_noise bench_noise.cpp)
graceloop_benchmark(bench_noise)
target_link_libraries(bench_noise PRIVATE graceloop::sensors graceloop::testing PkgConfig::FFTW)
target_compile_definitions(bench_noise PRIVATE GRACELOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME sensors.bench_noise COMMAND bench_noise)
set_tests_properties(sensors.bench_noise PROPERTIES LABELS bench)
