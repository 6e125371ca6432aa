# Truth and background: what the recovery's background models get wrong along the orbit.
graceloop_library(background SOURCES background.cpp
  DEPS graceloop::dynamics graceloop::gfr graceloop::gravity graceloop::parallel graceloop::time graceloop::core Eigen3::Eigen spdlog::spdlog)
