graceloop_library(io
  SOURCES hdf5.cpp content.cpp provenance.cpp text.cpp l1b.cpp l1b_export.cpp guard.cpp layout.cpp signal_cleanup.cpp
  DEPS graceloop::core graceloop::time graceloop::parallel HDF5::HDF5 Eigen3::Eigen)
