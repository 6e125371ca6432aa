graceloop_test(test_core SOURCES test_config.cpp test_core.cpp test_input_file.cpp DEPS graceloop::core GTest::gtest_main)
target_compile_definitions(test_core PRIVATE GRACELOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
