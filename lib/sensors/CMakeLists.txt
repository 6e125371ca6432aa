graceloop_library(sensors
  SOURCES orbit_conditions.cpp shape.cpp user_asd.cpp sgrs.cpp lri.cpp noise.cpp settings.cpp noise_file.cpp budget_file.cpp
  DEPS graceloop::core graceloop::platform graceloop::io graceloop::parallel PkgConfig::FFTW PkgConfig::MUPARSER spdlog::spdlog)
target_include_directories(graceloop_sensors PUBLIC ${RANDOM123_INCLUDE_DIR})
