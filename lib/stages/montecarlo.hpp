// The Monte Carlo of `graceloop montecarlo MC.yaml -o DIR`: K noise realisations of one
// scenario from one seed, the orbit reused, each recovered with every stochastic model asked
// for; per model the Monte-Carlo RMS of the true errors per degree against the formal errors
// (docs/gfr.md, "Monte Carlo"). Realisation k uses the noise seed + k; its noise file and
// recoveries are kept in DIR (the noise and gfr stages' units, skipped when complete, so a
// stopped run continues), the summary goes to DIR/montecarlo.h5 (layout::montecarlo).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "parallel/mpi.hpp"

namespace graceloop::stages {

struct MonteCarloSettings {
  std::filesystem::path orbit;                   ///< orbit file reused by every realisation
  int realisations = 8;             ///< K [1]
  std::vector<std::string> models;  ///< stochastic models to compare
  YAML::Node noise, gfr;            ///< the noise-series and gfr settings (seed: the first realisation's)
  std::string file;                 ///< the settings file (relative paths resolve from its folder)
};

/// The keys of a Monte Carlo settings file (docs/config.md, montecarlo).
MonteCarloSettings read_montecarlo_settings(const config::Node& node);

/// Runs the Monte Carlo of `settings_file` into `dir` on every rank of `world`; returns the
/// exit status (0).
int run_montecarlo(const std::string& settings_file, const std::filesystem::path& dir, const parallel::Comm& world);

}  // namespace graceloop::stages
