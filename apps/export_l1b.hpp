// The Level-1B export of `graceloop export l1b` (apps/export_l1b.cpp says what each product holds).
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace graceloop::app {

/// Writes GNV1B, SCA1B and ACT1B of both satellites and LRI1B of the pair, one file per GPS
/// day, into `dir` from the orbit stage's file and, when given, the noise stage's; returns the
/// files written. InputError naming the file for an input of another stage or other epochs.
std::vector<std::filesystem::path> export_l1b(const std::filesystem::path& orbit, const std::optional<std::filesystem::path>& noise,
                                              const std::filesystem::path& dir);

}  // namespace graceloop::app
