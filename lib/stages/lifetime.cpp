#include "stages/lifetime.hpp"

#include <spdlog/spdlog.h>

#include "core/hash.hpp"
#include "dynamics/scenario.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "lifetime/runs.hpp"
#include "stages/context.hpp"

namespace graceloop::stages {

lifetime::Settings lifetime_settings(const config::Node& scenario) {
  return lifetime::Settings::read(scenario.child_or_empty("lifetime", "mission lifetime settings (graceloop lifetime)"));
}

namespace {

/// The lifetime stage of a campaign (named in its stages): RUN/<scenario>/lifetime.h5, the
/// lut stage's tables used, resumed from its part files.
campaign::StageOutcome run_lifetime_stage(const campaign::StageContext& c) {
  const dynamics::Scenario sc = dynamics::read_scenario(with_stage_luts(c));
  const lifetime::Settings settings = lifetime_settings(c.config);
  const std::filesystem::path out = c.directory / layout::run::lifetime.path;
  const double span_s = lifetime::span_limit_s(sc, settings);
  if (io::is_complete_output(out, sha256_hex(lifetime::configuration(sc, settings, span_s)), c.comm)) return {out, true};
  const auto lines = lifetime::run_all(c.comm, sc, settings, span_s, out);
  if (lines)
    for (const std::string& l : *lines) spdlog::info("lifetime {}: {}", sc.name, l);
  return {out, false};
}

}  // namespace

Stage lifetime_stage() {
  return {"lifetime", run_lifetime_stage, [](const campaign::StageContext& c) { lifetime_settings(c.config); }};
}

}  // namespace graceloop::stages
