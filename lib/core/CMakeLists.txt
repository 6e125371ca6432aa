graceloop_library(core
  SOURCES error.cpp datadir.cpp config.cpp hash.cpp log.cpp install.cpp input_file.cpp inertia.cpp tokens.cpp random.cpp
  DEPS yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json OpenSSL::Crypto Eigen3::Eigen)
add_dependencies(graceloop_core graceloop_version_file)
target_include_directories(graceloop_core PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_include_directories(graceloop_core PUBLIC ${RANDOM123_INCLUDE_DIR})
