graceloop_test(test_atmosphere
  SOURCES test_nrlmsise00.cpp test_space_weather.cpp test_harris_priester.cpp test_allocation.cpp
  DEPS graceloop::atmosphere GTest::gtest_main)
# The replaced global operator new/delete pair malloc and free; GCC 12 at -O1 takes the
# replacement's free for a mismatch with new (-Wmismatched-new-delete), a false positive.
set_source_files_properties(test_allocation.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)

# End-to-end tests of `graceloop density` (runs the executable).
graceloop_test(test_density_cli
  SOURCES test_density_cli.cpp
  DEPS graceloop::core graceloop::atmosphere nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(test_density_cli graceloop)
target_compile_definitions(test_density_cli PRIVATE GRACELOOP_EXE="$<TARGET_FILE:graceloop>")

# Benchmark: microseconds per gtd7 / gtd7d / Harris-Priester evaluation (label bench).
add_executable(bench_atmosphere bench_atmosphere.cpp)
graceloop_benchmark(bench_atmosphere)
target_link_libraries(bench_atmosphere PRIVATE graceloop::atmosphere graceloop::testing)
add_test(NAME bench_atmosphere COMMAND bench_atmosphere)
set_tests_properties(bench_atmosphere PROPERTIES LABELS bench)
