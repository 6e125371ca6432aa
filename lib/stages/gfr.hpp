// The gfr stage: gravity field recovery by the acceleration approach from one or more pairs'
// orbit and noise files, on all ranks of one BLACS grid (docs/gfr.md). `graceloop gfr`, the
// campaign's gfr stage and the Monte Carlo all run a recovery through run_recovery here.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "background/background.hpp"
#include "core/config.hpp"
#include "core/job.hpp"
#include "gfr/settings.hpp"
#include "parallel/mpi.hpp"
#include "stages/stage.hpp"

namespace graceloop::stages {

/// A recovery to run: its settings, the background it reduces by, the pairs that join it.
struct GfrSpec {
  gfr::Settings settings;           ///< the recovery's keys
  background::Settings background;  ///< the section background: what the observations are reduced by
  std::vector<std::string> pairs;   ///< key pairs: the other scenarios of the campaign whose pairs join the recovery
  InputLocation pairs_at;           ///< where pairs is given
};
/// The gfr stage's job (core/job.hpp): resolved = the section's keys and the input identities.
using GfrJob = Job<GfrSpec>;

/// The keys of a gfr section (the section background among them), not yet finished (other keys
/// may follow); `resolved` empty.
GfrJob read_gfr_job(const config::Node& node);

/// The job of a complete gfr section (node.finish(): unknown keys are errors), its resolved
/// text with `identity_suffix` (input_identity of its inputs) appended.
GfrJob gfr_job(const config::Node& node, const std::string& identity_suffix);

/// The files of one pair: its orbit and (empty: noise-free) its noise.
struct PairFiles {
  std::filesystem::path orbit, noise;
};

/// Runs the recovery of `job` over the pairs' files and writes `output` (parallel HDF5, renamed
/// when complete) on every rank of `world`. Returns the numerical problem (not positive
/// definite, ...), empty on success; bad input is an InputError on every rank.
std::string run_recovery(const GfrJob& job, const std::vector<PairFiles>& files, const std::filesystem::path& output,
                         const parallel::Comm& world);

/// `graceloop gfr` with `settings` from `orbit` and `noise` to `output`, unless a complete file
/// of the same identity is there. Returns the numerical problem (empty on success, or when the
/// file was already complete).
std::string recovery_to_file(const config::Node& settings, const std::filesystem::path& orbit,
                             const std::filesystem::path& noise, const std::filesystem::path& output,
                             const parallel::Comm& world);

}  // namespace graceloop::stages
