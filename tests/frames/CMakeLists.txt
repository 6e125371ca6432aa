graceloop_test(test_frames SOURCES test_frames.cpp DEPS graceloop::frames GTest::gtest_main)

# Benchmark (label bench, not in the default run): cost of the GCRF<->ITRF rotation.
add_executable(bench_frames bench_frames.cpp)
graceloop_benchmark(bench_frames)
target_link_libraries(bench_frames PRIVATE graceloop::frames graceloop::ephemeris graceloop::testing)
add_test(NAME bench.frames COMMAND bench_frames)
set_tests_properties(bench.frames PROPERTIES LABELS bench)
