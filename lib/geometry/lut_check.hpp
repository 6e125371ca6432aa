// How well a force lookup table interpolates: its drag and SRP coefficients against direct ray
// tracing of the shape at random directions, and the time of one lookup (`graceloop lut check`).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>

#include "geometry/forces.hpp"
#include "geometry/lut.hpp"

namespace graceloop::geometry {

/// Per kind (drag, srp): the relative force error |F_table - F_direct| / |F_direct| (max, 99th
/// percentile, median, mean, fraction within 0.5 %) and the torque error per force [m] (max,
/// median) over `samples` directions drawn uniformly on the sphere from `seed`; and
/// lookup_ns_per_call, the mean time of table.srp() over about 2e6 calls (with a checksum of
/// their results, so that they are not optimised away).
nlohmann::json check_table(const ForceTable& table, const RayTracedForces& model, int samples, std::uint64_t seed);

}  // namespace graceloop::geometry
