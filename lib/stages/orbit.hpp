// The orbit stage: the orbit and attitude simulation of the scenario's pair into
// RUN/<scenario>/orbit.h5 (dynamics/simulation.hpp), with the lut stage's tables, resumed from
// its checkpoint after a crash.
#pragma once

#include "dynamics/scenario.hpp"
#include "dynamics/simulation.hpp"
#include "stages/stage.hpp"

namespace graceloop::stages {

/// Log lines summing up a finished orbit: time per force term, cross-sections, heights,
/// pointing, wheel momentum, drag compensation and the inter-satellite distance.
void log_orbit_summary(const dynamics::Scenario& scenario, const dynamics::RunSummary& summary);

}  // namespace graceloop::stages
