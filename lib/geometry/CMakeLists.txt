# Satellite shapes (facet meshes with optics and mass properties), ray-traced self-shadowing
# (Intel Embree 3, Debian libembree-dev), drag/SRP force coefficients and lookup tables.
find_package(embree 3 REQUIRED)
graceloop_library(geometry
  SOURCES shape.cpp mesh_io.cpp shadow.cpp forces.cpp lut.cpp lut_check.cpp
  DEPS graceloop::core graceloop::io Eigen3::Eigen embree yaml-cpp)
