// The noise stage: per satellite 3-axis accelerometer noise in SRF and the LRI
// range-acceleration noise on the orbit's epochs (sensors/noise_file.hpp), from the scenario's
// `noise` section; its name, sampling, span and orbit file come from the scenario's orbit file.
#pragma once

#include <filesystem>

#include "core/config.hpp"
#include "parallel/mpi.hpp"
#include "stages/stage.hpp"

namespace graceloop::stages {

/// `graceloop noise series` with `settings` (its keys, docs/config.md) to `output`, unless a
/// complete file of the same identity is there; true when it was.
bool noise_to_file(const config::Node& settings, const std::filesystem::path& output, const parallel::Comm& world);

}  // namespace graceloop::stages
