graceloop_library(frames SOURCES eop.cpp earth_rotation.cpp subdaily_eop.cpp geodetic.cpp DEPS graceloop::core graceloop::time Eigen3::Eigen PkgConfig::ERFA)
