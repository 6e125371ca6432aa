// The orbit stage's part of a scenario file (configs/scenarios/*.yaml): epoch, span, output
// step, the two satellites (shape or simple surface, c_D, mass, inertia, initial state in
// GCRF), forces, Earth rotation, attitude control, integrator tolerances and checkpointing.
// Sections of later stages (noise, gfr, lut) pass through unread. Every key is declared in
// read_scenario with its unit, default and description (docs/orbit.md lists them).
//
// Checks made here, before any computation: unknown keys, missing initial states, c_D <= 0,
// span <= 0, output step not a multiple of the controller period, an inertia that no body
// has, the work the span implies (max_force_evaluations, max_attitude_steps), and
// (prepare_models) an epoch or span outside the EOP or space-weather data.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "attitude/controller.hpp"
#include "core/config.hpp"
#include "core/constants.hpp"
#include "dynamics/forces.hpp"
#include "dynamics/forces/gravity.hpp"
#include "dynamics/gravitation.hpp"
#include "dynamics/integrator.hpp"
#include "geometry/lut.hpp"
#include "platform/platform.hpp"
#include "time/time.hpp"

namespace graceloop::dynamics {

/// Where a satellite's drag and SRP coefficients come from, as its scenario states them.
/// Reading describes, build_bodies builds: a shape's table is ray-traced there, a table file
/// loaded there, never while the scenario is read (so a check reads without building).
struct SurfaceSpec {
  enum class Kind { cannonball, table, shape };
  Kind kind = Kind::cannonball;
  std::filesystem::path file;     ///< the table (HDF5, `graceloop lut build`) or the shape (YAML); empty for a cannonball
  geometry::LutOptions lut;       ///< the grid of the table built from a shape
  double area_m2 = 1.0;           ///< cannonball: cross-sectional area [m^2]
  double c_r = 1.3;               ///< cannonball: radiation pressure coefficient [1]
  Eigen::Vector3d cp_offset_m = Eigen::Vector3d::Zero();  ///< cannonball: centre of pressure from the centre of mass, SRF [m]
  bool operator==(const SurfaceSpec&) const = default;
};

struct SatelliteConfig {
  std::string name;                      ///< "A" or "B"
  SatelliteBody body;                    ///< mass, c_D, inertia; its surface model is empty until build_bodies
  SurfaceSpec surface;                   ///< what build_bodies makes the body's surface model of
  std::string surface_source;            ///< shape or table file, or "cannonball"
  Eigen::Vector3d r0_gcrf_m;             ///< initial position [m]
  Eigen::Vector3d v0_gcrf_m_s;           ///< initial velocity [m/s]
  attitude::PidSettings pid;             ///< controller (gains from this satellite's inertia)
  platform::Settings platform;           ///< free, or drag compensated (platform/platform.hpp)
};

struct AttitudeConfig {
  bool enabled = true;              ///< integrate attitude (off: satellites follow the LoS reference exactly)
  std::vector<std::string> torques_off;  ///< force terms whose torque is switched off (attitude.torques.<name>: false)
  bool gravity_gradient_torque = true;
  bool couple_to_orbit = true;      ///< drag/SRP of the orbit use the latest pointing error
  int substeps = 1;                 ///< RK4 steps per controller period
  double unload_threshold_N_m_s = 4.0;  ///< wheel momentum at which it is dumped (thrusters, ideal impulse) [N m s]; 0: never
  double controller_period_s = 1;   ///< 1/rate_hz [s]
  /// Initial pointing error (SRF, rad) and rate offset (SRF, rad/s) (tests; default 0).
  Eigen::Vector3d initial_error_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_rate_offset_rad_s = Eigen::Vector3d::Zero();
};

/// The defaults of the keys span_days and output_step_s, declared once: read_scenario and
/// the later stages' plan of the orbit's epochs (stages::planned_epochs) take them from here.
inline constexpr double default_span_days = 30.0;
inline constexpr double default_output_step_s = 5.0;

struct Scenario {
  std::string name;
  std::filesystem::path file;
  time::TimeUTC epoch_utc;
  double span_s = 0;              ///< simulated span [s]
  double output_step_s = default_output_step_s;  ///< output sampling [s]
  std::array<SatelliteConfig, 2> satellites;
  GravityConfig gravity;          ///< the central field (forces.gravity)
  /// The registered force models that are on, in the order of the sum: name and builder.
  std::vector<std::pair<std::string, ForceBuilder>> forces;
  /// The registered corrections of the central field (tides), by kind name, in registry order.
  std::vector<std::pair<std::string, CorrectionBuilder>> corrections;
  EclipseModel shadow = EclipseModel::cylindrical;  ///< the pair's Earth-shadow model (forces.srp.eclipse)
  RotationConfig rotation;
  AttitudeConfig attitude;
  IntegratorSettings integrator;
  double checkpoint_interval_s = 0;  ///< simulated time between checkpoints/restarts (0: none) [s]
  std::string resolved_yaml;         ///< resolved config (all keys with defaults)
  std::string config_hash;           ///< SHA-256 of resolved_yaml
  InputLocation epoch_location, span_location;  ///< for errors found when the data are loaded
};

/// Most force-model evaluations of one orbit: 2 per integrator step (adams PECE) and 1 per
/// output row. About 9 h of one core at d/o 90 (34 us each, docs/performance.md); the
/// ten-year default run (3660 d, 5 s steps and output) needs 1.9e8.
inline constexpr double max_force_evaluations = 1e9;
/// Most attitude RK4 steps of one orbit: span x controller rate x substeps x 2 satellites.
/// About 8 h at 7.4 us each (docs/performance.md); the ten-year default (1 Hz, 1 substep)
/// needs 6.3e8.
inline constexpr double max_attitude_steps = 4e9;

/// Reads and checks a scenario file; InputError (file, line, key, reason) on bad input.
Scenario read_scenario(const std::filesystem::path& file);
/// Same from an already loaded node (tests and documentation mode).
Scenario read_scenario(const config::Node& root);

/// The satellites' bodies with their surface models built from their SurfaceSpec: a table
/// loaded, a shape's table ray-traced (logged, with a progress line), once when both
/// satellites state the same.
std::array<SatelliteBody, 2> build_bodies(const Scenario& scenario);

/// The force model of a scenario, with its data loaded (EOP, gravity field, atmosphere) and
/// its bodies built (build_bodies), and the coverage checks of the epoch and span against the
/// data (InputError at epoch_utc).
ForceModel prepare_models(const Scenario& scenario);

}  // namespace graceloop::dynamics
