graceloop_test(test_tides SOURCES test_solid_earth.cpp DEPS graceloop::tides graceloop::frames graceloop::ephemeris GTest::gtest_main)
