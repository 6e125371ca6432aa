graceloop_library(parallel
  SOURCES mpi.cpp blacs.cpp block_cyclic.cpp scalapack.cpp gram.cpp row_share.cpp
  DEPS graceloop::core Eigen3::Eigen MPI::MPI_C PkgConfig::SCALAPACK PkgConfig::OPENBLAS)
