// What every stage of the closed loop shares: its section of the scenario, the identity of its
// inputs, the epochs the orbit stage will write, serial work on one rank, and the lut stage's
// tables in place of start-up tables.
//
// A stage reads its section of the scenario (with the campaign's overrides merged in), writes
// its output into the scenario's run directory and returns at once when a complete output of
// the same identity (config hash, which includes the hashes of its input files) is already
// there. Run directory of a campaign (docs/campaign.md):
//   RUN/campaign.yaml, RUN/<scenario>/scenario.yaml       what was run
//   RUN/<scenario>/lut/<shape>-<hash>.h5, tables.yaml     lut stage (campaign/lut_tables.hpp)
//   RUN/<scenario>/orbit.h5 (+ .ckpt while running)       orbit stage
//   RUN/<scenario>/noise.h5, lifetime.h5, gfr.h5          noise, lifetime, gfr stages
//   RUN/report/                                           report stage
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "campaign/plan.hpp"
#include "core/config.hpp"

namespace graceloop::stages {

/// Section `key` of the stage's scenario config with the `derived` keys added where the
/// section does not set them; named after the scenario file, so that relative paths in it
/// resolve from the scenario's folder and errors name the file and section.
config::Node section_with(const campaign::StageContext& context, const std::string& key, const YAML::Node& derived);

/// Lines naming each input file and its config hash, appended to a stage's resolved config so
/// that its identity changes when an input does.
std::string input_identity(const std::vector<std::filesystem::path>& inputs);

/// The epochs the orbit stage will write for the context's scenario, from its keys span_days
/// and output_step_s (both ends of the span: span / step + 1): what the noise and gfr checks
/// compare with before the orbit file exists.
struct PlannedEpochs {
  std::size_t count = 0;  ///< [1]
  double step_s = 0;      ///< output_step_s [s]
  double span_days = 0;   ///< [d]
};
PlannedEpochs planned_epochs(const campaign::StageContext& context);

/// The epochs the stages after the orbit sample, one fact for all of them: the orbit file's own
/// (/time/t_tt_s: its count and uniform step) once the orbit stage has written `orbit`, else
/// the planned ones (checking a plan). InputError naming the file when its epochs are fewer
/// than two or not increasing.
struct Sampling {
  double step_s = 0;             ///< [s]
  std::size_t count = 0;         ///< epochs, both ends of the span [1]
  bool from_orbit_file = false;  ///< read from `orbit` (else planned)
};
Sampling sampling_of(const campaign::StageContext& context, const std::filesystem::path& orbit);

/// Runs a serial stage's work on the group's first rank only; the others wait for it (idle),
/// and an error of the first rank is thrown on every rank (parallel::collective).
campaign::StageOutcome on_first_rank(const campaign::StageContext& context,
                                     const std::function<campaign::StageOutcome()>& work);

/// The scenario as the orbit and lifetime stages read it: satellites for which the lut stage
/// states a complete table built from the shape the scenario names use that table (`lut:`)
/// instead of building one at start-up (campaign/lut_tables.hpp).
config::Node with_stage_luts(const campaign::StageContext& context);

}  // namespace graceloop::stages
