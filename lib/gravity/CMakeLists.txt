graceloop_library(gravity
  SOURCES icgem.cpp solid.cpp basis.cpp field.cpp signal.cpp
  DEPS graceloop::core Eigen3::Eigen PkgConfig::ERFA)
