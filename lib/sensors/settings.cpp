#include "sensors/settings.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sensors/noise.hpp"

namespace graceloop::sensors {

namespace {

std::filesystem::path relative_to(const config::Node& n, const std::string& value) {
  const std::filesystem::path p(value);
  if (p.is_absolute() || n.file().empty()) return p;
  return std::filesystem::path(n.file()).parent_path() / p;
}

}  // namespace

NoiseSettings read_noise_settings(const config::Node& n) {
  NoiseSettings s;
  s.scenario = n.require<std::string>("scenario", "", "scenario name (keys the random streams)");
  const long seed = n.require<long>("seed", "1", "random seed of the noise streams (integer >= 0)",
                                    [](const long& v) -> std::optional<std::string> {
                                      if (v < 0) return "must be >= 0";
                                      return std::nullopt;
                                    });
  s.seed = static_cast<std::uint64_t>(seed);
  s.sampling_s = n.get<double>("sampling_s", 5.0, "s", "sampling interval of the series", config::positive);
  s.duration_s = n.get<double>("duration_s", 30.0 * 86400.0, "s",
                               "span of the series (at most 3660 d, the longest scenario, plus one sample)", config::positive);
  s.f_floor_hz = n.get<double>("f_floor_hz", 1e-5, "Hz", "the target ASD is held flat below this frequency",
                               config::positive);
  s.satellites = n.get<std::vector<std::string>>("satellites", {"A", "B"}, "", "satellite names");
  s.satellites_at = n.location("satellites");
  s.accelerometer = relative_to(n, n.get<std::string>("accelerometer", "../instruments/sgrs.yaml", "",
                                                      "SGRS instrument YAML (relative to this file)"));
  s.lri = relative_to(n, n.get<std::string>("lri", "../instruments/lri_2033.yaml", "",
                                            "LRI instrument YAML (relative to this file)"));
  const std::string orbit = n.get<std::string>("orbit", "", "", "orbit HDF5 with mean area/density/height/mass (empty: none)");
  if (!orbit.empty()) s.orbit = relative_to(n, orbit);
  s.separation_m = n.get<double>("separation_m", 0.0, "m", "mean separation for the LRI (0: the LRI file's)",
                                 config::non_negative);
  if (!n.documenting()) {
    if (filter_taps(s.sampling_s, s.f_floor_hz) > max_filter_taps)
      n.fail("sampling_s", fmt::format("value {:g} s would need a shaping filter of more than {} taps (4 / (f_floor_hz "
                                       "sampling_s) at f_floor_hz {:g} Hz): expected sampling_s >= {:g} s, or a higher f_floor_hz",
                                       s.sampling_s, max_filter_taps, s.f_floor_hz, shortest_sampling_s(s.f_floor_hz)));
    if (s.sampling_s * 2 > s.duration_s) n.fail("duration_s", "must hold at least two samples");
    if (s.duration_s - s.sampling_s > max_noise_span_s)
      n.fail("duration_s", "value " + config::flow_text(n.yaml()["duration_s"]) + " s is " +
                               std::to_string(s.duration_s / 86400.0) + " d; at most 3660 d (the longest scenario span) plus one "
                               "sample are accepted (docs/faults.md)");
    if (s.duration_s / s.sampling_s > max_noise_samples)
      n.fail("duration_s", "value " + config::flow_text(n.yaml()["duration_s"]) + " s at " + std::to_string(s.sampling_s) +
                               " s sampling is " + std::to_string(s.duration_s / s.sampling_s) + " samples; at most " +
                               std::to_string(max_noise_samples) + " per series are accepted (docs/faults.md)");
    if (s.f_floor_hz >= 0.5 / s.sampling_s)
      n.fail("f_floor_hz", "value " + std::to_string(s.f_floor_hz) + " must be below the Nyquist frequency");
    if (s.satellites.empty()) n.fail("satellites", "needs at least one satellite");
  }
  return s;
}

void check_satellites(const NoiseSettings& s, const std::vector<std::string>& known, const std::string& orbit_name) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  for (const auto& sat : s.satellites)
    if (std::find(known.begin(), known.end(), sat) == known.end())
      throw InputError(s.satellites_at, "satellite '" + sat + "' is not one of " + orbit_name + " (" + list + ")");
}

}  // namespace graceloop::sensors
