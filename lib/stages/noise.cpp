#include "stages/noise.hpp"

#include "core/hash.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "sensors/noise_file.hpp"
#include "sensors/settings.hpp"
#include "stages/context.hpp"

namespace graceloop::stages {

namespace {

using namespace graceloop::sensors;

/// One noise sample per epoch of the orbit file, as the orbit file states its epochs
/// (/time/t_tt_s: count and uniform step): (sampling_s, duration_s = count * step).
std::pair<double, double> sampling_of_orbit(const std::filesystem::path& orbit) {
  const io::Reader r(orbit);
  const std::string time = layout::path(layout::orbit::t_tt_s);
  const std::vector<hsize_t> dims = r.dims(time);
  if (dims.size() != 1 || dims[0] < 2) throw InputError({orbit.string(), 0, time}, "expected at least two epochs");
  const std::vector<double> t = r.read_slab(time, {0}, {2});
  const double step = t[1] - t[0];
  if (!(step > 0)) throw InputError({orbit.string(), 0, time}, "epochs not increasing");
  return {step, static_cast<double>(dims[0]) * step};
}

/// The noise stage: the scenario's `noise` section; name, sampling, span and the orbit file
/// come from the scenario's orbit file (its own epochs) unless the section sets them; before
/// the orbit exists (checking a plan), from the scenario's keys.
config::Node noise_section(const campaign::StageContext& c, const std::filesystem::path& orbit) {
  YAML::Node derived;
  derived["scenario"] = c.scenario.name;
  if (std::filesystem::exists(orbit)) {
    const auto [step_s, duration_s] = sampling_of_orbit(orbit);
    derived["sampling_s"] = step_s;
    derived["duration_s"] = duration_s;
    derived["orbit"] = std::filesystem::absolute(orbit).string();
  } else {
    // One sample per orbit epoch, both ends of the span included.
    const PlannedEpochs epochs = planned_epochs(c);
    derived["sampling_s"] = epochs.step_s;
    derived["duration_s"] = static_cast<double>(epochs.count) * epochs.step_s;
  }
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
