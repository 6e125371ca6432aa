graceloop_library(ephemeris SOURCES sun_moon.cpp DEPS graceloop::core graceloop::time Eigen3::Eigen PkgConfig::ERFA)
