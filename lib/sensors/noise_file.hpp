// The noise series file of a scenario (layout: io/layout.hpp, kind "noise"; docs/sensors.md):
// what identifies it (the settings, the two instrument files and the input files' identities)
// and its rank-parallel writer. Each series is written in the generator's fixed blocks,
// shared out contiguously among the ranks, so that the file's bits do not depend on how many
// ranks write it (sensors/noise.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "core/config.hpp"
#include "core/job.hpp"
#include "parallel/mpi.hpp"
#include "sensors/lri.hpp"
#include "sensors/settings.hpp"
#include "sensors/sgrs.hpp"

namespace graceloop::sensors {

/// A noise file to write: the settings and the instruments.
struct NoiseSpec {
  NoiseSettings settings;  ///< the noise series keys
  SgrsBudget sgrs;         ///< the accelerometer budget the settings name
  LriModel lri;            ///< the LRI model they name
};
/// The noise stage's job (core/job.hpp): resolved = settings, instruments, input identities.
using NoiseJob = Job<NoiseSpec>;

/// Reads the settings `node` (`noise series` keys, docs/config.md) and the instrument files
/// it names; `identity_suffix` (input files' identities) is appended to the resolved text.
NoiseJob noise_job(const config::Node& node, const std::string& identity_suffix);

/// Writes the job's series, their target ASDs and the file's attributes to `output`
/// (atomically: io::Writer), on all ranks of `world`, each rank its blocks.
void write_noise(const NoiseJob& job, const std::filesystem::path& output, const parallel::Comm& world);

}  // namespace graceloop::sensors
