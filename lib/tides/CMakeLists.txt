graceloop_library(tides SOURCES arguments.cpp solid_earth.cpp ocean.cpp pole.cpp DEPS graceloop::gravity graceloop::time graceloop::core Eigen3::Eigen PkgConfig::ERFA)
