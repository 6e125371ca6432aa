// The lifetime stage: how long each satellite of a scenario stays up, with the sensitivity to
// c_D (lib/lifetime/lifetime.hpp), RUN/<scenario>/lifetime.h5, the lut stage's tables used and
// the runs resumed from their part files (lifetime/runs.hpp).
#pragma once

#include "core/config.hpp"
#include "lifetime/lifetime.hpp"
#include "stages/stage.hpp"

namespace graceloop::stages {

/// The scenario's section lifetime (empty: the defaults).
lifetime::Settings lifetime_settings(const config::Node& scenario);

}  // namespace graceloop::stages
