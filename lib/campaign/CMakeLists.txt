graceloop_library(campaign SOURCES campaign.cpp plan.cpp slurm.cpp lut_tables.cpp
  DEPS graceloop::core graceloop::io graceloop::parallel graceloop::geometry yaml-cpp)
