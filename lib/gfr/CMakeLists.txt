graceloop_library(gfr
  SOURCES parameters.cpp orbit.cpp observations.cpp stochastic.cpp noise_model.cpp normals.cpp settings.cpp recovery.cpp cost_model.cpp gfc_file.cpp gfr_file.cpp
          stochastic_models/welch.cpp stochastic_models/paper.cpp stochastic_models/budget.cpp stochastic_models/white.cpp
          stochastic_models/registry.cpp
  DEPS graceloop::core graceloop::io graceloop::parallel graceloop::gravity graceloop::spectra graceloop::sensors PkgConfig::FFTW Eigen3::Eigen spdlog::spdlog)
