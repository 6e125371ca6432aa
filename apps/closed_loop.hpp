// The noise and gravity-recovery steps as functions, for commands that chain them (the Monte
// Carlo runs of `graceloop montecarlo`): each reads its settings node exactly as its own
// subcommand does, writes its file atomically and returns at once when a complete file of
// the same identity (settings + input files) is already there.
#pragma once

#include <filesystem>
#include <string>

#include "core/config.hpp"
#include "parallel/mpi.hpp"

namespace graceloop::app {

/// `graceloop noise series` with `settings` (its keys, docs/config.md) to `output`; true when
/// the file was already complete.
bool noise_to_file(const config::Node& settings, const std::filesystem::path& output, const parallel::Comm& world);

/// `graceloop gfr` with `settings` from `orbit` and `noise` to `output`. Returns the
/// numerical problem (empty on success, or when the file was already complete).
std::string recovery_to_file(const config::Node& settings, const std::filesystem::path& orbit,
                             const std::filesystem::path& noise, const std::filesystem::path& output,
                             const parallel::Comm& world);

}  // namespace graceloop::app
