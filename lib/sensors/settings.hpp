// Settings of the noise stage (`graceloop noise series`): which instruments, which random
// streams, which sampling and span. Read from a config::Node section whose keys are declared
// here; until the scenario schema exists (lib/scenario) the command reads a YAML whose top
// level holds exactly these keys. Relative instrument and orbit paths are taken relative to
// the directory of the YAML file that names them.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace graceloop::sensors {

/// Most samples a noise series may have (docs/faults.md): far beyond a mission's months, well
/// short of a request that would fill a disk.
inline constexpr double max_noise_samples = 1e9;
/// Longest noise series [s]: a series serves one scenario, whose span is at most 3660 d (ten
/// years), plus its last sample. (At 5 s, 1e9 samples alone would allow 158 years: 55 GB.)
inline constexpr double max_noise_span_s = 3660.0 * 86400.0;

struct NoiseSettings {
  std::string scenario;                     ///< scenario name (keys the random streams)
  std::uint64_t seed = 0;                   ///< random seed (required)
  double sampling_s = 5.0;                  ///< sampling interval dt [s]
  double duration_s = 30.0 * 86400.0;       ///< span of the series [s]
  double f_floor_hz = 1e-5;                 ///< target ASD held flat below this [Hz]
  std::vector<std::string> satellites;      ///< satellite names (orbit file groups), e.g. A, B
  InputLocation satellites_at;              ///< where the key was (for errors)
  std::filesystem::path accelerometer;      ///< SGRS instrument YAML
  std::filesystem::path lri;                ///< LRI instrument YAML
  std::optional<std::filesystem::path> orbit;  ///< orbit HDF5 with the mean conditions, if any
  double separation_m = 0;                  ///< mean separation [m]; 0: the LRI file's value
  long samples() const { return static_cast<long>(std::floor(duration_s / sampling_s + 1e-9)); }  ///< [1]
};

NoiseSettings read_noise_settings(const config::Node& n);

/// InputError at the key `satellites` unless each satellite named there is one of `known`, the
/// satellites of the orbit the series is made for (`orbit_name` in the message).
void check_satellites(const NoiseSettings& settings, const std::vector<std::string>& known, const std::string& orbit_name);

}  // namespace graceloop::sensors
