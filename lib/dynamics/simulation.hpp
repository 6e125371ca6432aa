// The orbit and attitude simulation of the pair over a scenario's span.
//
// Scheme (docs/orbit.md explains it and its error): the 12 translational states are
// integrated continuously by the orbit integrator (fixed-step Adams PECE, or CVODE); the loop
// walks the controller ticks (default 1 Hz), asking it for its dense output at every tick
// (no restart). Between
// two ticks each satellite's attitude (quaternion, rate, wheel momentum) is integrated with
// RK4 under the zero-order-held control torque and the disturbance torques, with both
// satellites' positions and velocities from a cubic Hermite interpolation between the ticks.
// The orbit's drag and SRP use the LoS reference attitude of the current positions composed
// with each satellite's pointing error at the last tick. Output rows at every output step.
//
// Checkpoints: every checkpoint interval of simulated time the integrator is restarted
// (Integrator::restart) from its state there, in every run; a checkpoint file holds that
// state, the attitude and controller states and the number of rows written. A run resumed
// from it starts the integrator fresh at the same state, so it repeats the unbroken run's
// arithmetic exactly.
#pragma once

#include <filesystem>
#include <optional>

#include "dynamics/forces.hpp"
#include "dynamics/integrator.hpp"
#include "dynamics/output.hpp"
#include "dynamics/scenario.hpp"

namespace graceloop::dynamics {

struct RunOptions {
  std::filesystem::path output;          ///< HDF5 orbit file
  bool resume = false;                   ///< continue from <output>.ckpt
  std::optional<double> stop_after_s;    ///< stop (as if killed) at the first checkpoint at or after this time (tests)
  bool progress = true;                  ///< progress line / periodic log lines
};

struct RunSummary {
  bool completed = false;       ///< false when stopped by stop_after_s
  double wall_s = 0;            ///< wall time [s]
  double attitude_s = 0;        ///< wall time in the attitude integration [s]
  double output_s = 0;          ///< wall time in sampling and writing [s]
  IntegratorStats integrator;   ///< accumulated over restarts
  ForceTiming forces;           ///< time split inside the force model
  long rows = 0;                ///< output rows
  OrbitSummary diagnostics;     ///< headline diagnostics of the written file
};

/// Runs the scenario with its prepared force model; writes options.output (via io::Writer).
RunSummary run_simulation(const Scenario& scenario, const ForceModel& forces, const RunOptions& options);

/// Paths of the run's side files (row log and checkpoint), next to the output.
std::filesystem::path rows_path(const std::filesystem::path& output);
std::filesystem::path checkpoint_path(const std::filesystem::path& output);
/// What the checkpoint file `path` offers a run of the configuration with `hash`.
enum class CheckpointUse {
  none,                 ///< there is no file
  resume,               ///< a sound checkpoint of this configuration
  other_configuration,  ///< a sound checkpoint of another configuration (a campaign starts over)
};
/// Checks the file as --resume does: InputError naming it when it is not a graceloop orbit
/// checkpoint of this format, truncated, or its SHA-256 does not match its contents.
CheckpointUse checkpoint_use(const std::filesystem::path& path, const std::string& hash);

}  // namespace graceloop::dynamics
