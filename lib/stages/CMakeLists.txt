# The stages of the closed loop (lut, orbit, noise, lifetime, gfr, report) as units that the
# campaign runner and each stage's subcommand call alike (stages/stage.hpp).
graceloop_library(stages
  SOURCES context.cpp table.cpp lut.cpp orbit.cpp noise.cpp lifetime.cpp gfr.cpp report.cpp montecarlo.cpp
  DEPS graceloop::campaign graceloop::core graceloop::io graceloop::parallel graceloop::geometry graceloop::dynamics
       graceloop::platform graceloop::sensors graceloop::lifetime graceloop::gfr graceloop::gravity graceloop::background graceloop::time
       yaml-cpp spdlog::spdlog)
