graceloop_library(atmosphere
  SOURCES nrlmsise00.cpp space_weather.cpp harris_priester.cpp probe.cpp
  DEPS graceloop::core graceloop::time graceloop::frames Eigen3::Eigen PkgConfig::ERFA)
