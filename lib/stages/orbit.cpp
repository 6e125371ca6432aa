#include "stages/orbit.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "platform/platform.hpp"
#include "stages/context.hpp"

namespace graceloop::stages {

void log_orbit_summary(const dynamics::Scenario& sc, const dynamics::RunSummary& sum) {
  std::string terms;
  for (const auto& [name, seconds] : sum.forces.terms) terms += fmt::format("{} {:.1f} s, ", name, seconds);
  spdlog::info("orbit {}: done in {:.1f} s; {} steps, {} f-evals; {}rotation and Sun {:.1f} s, attitude {:.1f} s, output {:.1f} s",
               sc.name, sum.wall_s, sum.integrator.steps, sum.integrator.rhs_evaluations, terms, sum.forces.rotation_s,
               sum.attitude_s, sum.output_s);
  const auto& d = sum.diagnostics;
  for (int k = 0; k < 2; ++k)
    spdlog::info("orbit {} {}: mean cross-section {:.4f} m^2; max height per revolution {:.1f} m (first) -> {:.1f} m "
                 "(last of {} complete revolutions); max pointing error {:.3g} rad; max wheel momentum {:.3g} N m s, {} unloadings",
                 sc.name, k == 0 ? "A" : "B", d.mean_area_m2[k], d.first_max_height_m[k], d.last_max_height_m[k],
                 d.revolutions[k], d.max_pointing_error_rad[k], d.max_wheel_momentum_N_m_s[k], d.wheel_unloadings[k]);
  for (int k = 0; k < 2; ++k)
    if (sc.satellites[k].platform.compensated())
      spdlog::info("orbit {} {}: drag compensated ({}): mean thrust {:.4g} N, propellant {:.4g} kg, along-track reading {:.3g} m/s^2 RMS",
                   sc.name, sc.satellites[k].name, sc.satellites[k].platform.thruster.name, d.mean_thrust_N[k], d.propellant_used_kg[k],
                   d.along_track_rms_m_s2[k]);
  if (d.revolutions[0] > 0)
    spdlog::info("orbit {}: inter-satellite distance {:.1f} m to {:.1f} m", sc.name, d.min_distance_m, d.max_distance_m);
  else  // the range is taken per complete revolution of A
    spdlog::info("orbit {}: no complete revolution of A, so no inter-satellite distance range", sc.name);
}

namespace {

/// The orbit stage: RUN/<scenario>/orbit.h5, resumed from its checkpoint after a crash.
campaign::StageOutcome run_orbit_stage(const campaign::StageContext& c) {
  const dynamics::Scenario sc = dynamics::read_scenario(with_stage_luts(c));
  dynamics::RunOptions opt;
  opt.output = c.directory / layout::run::orbit.path;
  if (io::is_complete_output(opt.output, sc.config_hash)) return {opt.output, true};
  std::filesystem::create_directories(c.directory);
  // A sound checkpoint of this configuration is resumed, one of another configuration (the
  // scenario changed) is replaced, anything else is refused naming it.
  const std::filesystem::path checkpoint = dynamics::checkpoint_path(opt.output);
  const dynamics::CheckpointUse use = dynamics::checkpoint_use(checkpoint, sc.config_hash);
  opt.resume = use == dynamics::CheckpointUse::resume;
  if (opt.resume) spdlog::info("orbit {}: resuming from {}", sc.name, checkpoint.string());
  if (use == dynamics::CheckpointUse::other_configuration)
    spdlog::warn("orbit {}: {} is of another configuration of the scenario: starting the orbit over", sc.name,
                 checkpoint.string());
  dynamics::ForceModel forces = dynamics::prepare_models(sc);
  log_orbit_summary(sc, dynamics::run_simulation(sc, forces, opt));
  return {opt.output, false};
}

/// The up-front check of the orbit keys: the scenario read as the stage reads it (reading
/// builds no surface model, so a shape is checked without ray-tracing its table).
void check_orbit_stage(const campaign::StageContext& c) { dynamics::read_scenario(c.config); }

}  // namespace

Stage orbit_stage() {
  return {"orbit", [](const campaign::StageContext& c) { return on_first_rank(c, [&] { return run_orbit_stage(c); }); },
          check_orbit_stage};
}

}  // namespace graceloop::stages
