#include "stages/noise.hpp"

#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "sensors/noise_file.hpp"
#include "sensors/settings.hpp"
#include "stages/context.hpp"

namespace graceloop::stages {

namespace {

using namespace graceloop::sensors;

/// The noise stage: the scenario's `noise` section; name, sampling, span and the orbit file
/// come from the scenario's orbit file (its own epochs) unless the section sets them; before
/// the orbit exists (checking a plan), from the scenario's keys.
config::Node noise_section(const campaign::StageContext& c, const std::filesystem::path& orbit) {
  YAML::Node derived;
  derived["scenario"] = c.scenario.name;
  const Sampling sampling = sampling_of(c, orbit);
  derived["sampling_s"] = sampling.step_s;
  derived["duration_s"] = static_cast<double>(sampling.count) * sampling.step_s;
  if (sampling.from_orbit_file) derived["orbit"] = std::filesystem::absolute(orbit).string();
  return section_with(c, "noise", derived);
}

campaign::StageOutcome run_noise_stage(const campaign::StageContext& c) {
  const std::filesystem::path out = c.directory / layout::run::noise.path, orbit = c.directory / layout::run::orbit.path;
  const bool with_orbit = std::filesystem::exists(orbit);
  const NoiseJob job = noise_job(noise_section(c, orbit), with_orbit ? input_identity({orbit}) : "");
  if (io::is_complete_output(out, job.identity(), c.comm)) return {out, true};
  std::filesystem::create_directories(c.directory);
  write_noise(job, out, c.comm);
  return {out, false};
}

/// The up-front check of the noise stage: its keys, and its satellites against the orbit's.
void check_noise_stage(const campaign::StageContext& c) {
  const NoiseJob job = noise_job(noise_section(c, c.directory / layout::run::orbit.path), "");
  check_satellites(job.spec.settings, {layout::orbit::satellites.begin(), layout::orbit::satellites.end()},
                   "the scenario's orbit");
}

}  // namespace

Stage noise_stage() { return {"noise", run_noise_stage, check_noise_stage}; }

bool noise_to_file(const config::Node& settings, const std::filesystem::path& output, const parallel::Comm& world) {
  sensors::NoiseJob job;
  parallel::collective(world, [&] { job = sensors::noise_job(settings, ""); });
  if (io::is_complete_output(output, job.identity(), world)) return true;
  sensors::write_noise(job, output, world);
  return false;
}

}  // namespace graceloop::stages
