// The Level-1B export of `graceloop export l1b`: a scenario's simulated mission as GRACE-FO
// Level-1B ASCII files (io/l1b.hpp); io/l1b_export.cpp says what each product holds.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace graceloop::io {

/// Writes GNV1B, SCA1B and ACT1B of both satellites and LRI1B of the pair, one file per GPS
/// day, into `dir` from the orbit stage's file and, when given, the noise stage's; returns the
/// files written. InputError naming the file for an input of another stage or other epochs.
std::vector<std::filesystem::path> export_l1b(const std::filesystem::path& orbit, const std::optional<std::filesystem::path>& noise,
                                              const std::filesystem::path& dir);

}  // namespace graceloop::io
