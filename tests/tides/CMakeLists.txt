graceloop_test(test_tides SOURCES test_solid_earth.cpp test_ocean.cpp test_pole.cpp DEPS graceloop::tides graceloop::frames graceloop::ephemeris GTest::gtest_main)
