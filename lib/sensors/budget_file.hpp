// The noise budget file of `graceloop noise budget` (layout::noise_budget): the SGRS budget's
// total and components on a frequency axis with the orbit conditions and actuation it was
// evaluated at, and the LRI's range and range-acceleration noise; and the short table of it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/hdf5.hpp"
#include "sensors/lri.hpp"
#include "sensors/orbit_conditions.hpp"
#include "sensors/sgrs.hpp"

namespace graceloop::sensors {

/// The short table of a budget: conditions, actuation, the ASD of each component and the
/// total at 0.1, 1, 10 and 100 mHz, and the LRI's range-acceleration ASD when given.
std::string budget_table(const SgrsBudget& budget, const OrbitConditions& conditions, const ActuationState& actuation,
                         const std::optional<LriModel>& lri, double separation_m);

/// The SGRS part of the noise budget file at frequencies `f` [Hz].
void write_sgrs_budget(io::Writer& w, const std::vector<double>& f, const BudgetCurves& curves, const OrbitConditions& conditions);

/// The LRI part of the noise budget file, at `separation_m` [m].
void write_lri_budget(io::Writer& w, const LriCurves& curves, const LriModel& lri, double separation_m);

}  // namespace graceloop::sensors
