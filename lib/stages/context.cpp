#include "stages/context.hpp"

#include <algorithm>
#include <cmath>

#include "campaign/lut_tables.hpp"
#include "core/error.hpp"
#include "dynamics/scenario.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "time/time.hpp"

namespace graceloop::stages {

config::Node section_with(const campaign::StageContext& context, const std::string& key, const YAML::Node& derived) {
  YAML::Node section = context.config.yaml()[key];
  if (section && !section.IsNull() && !section.IsMap())
    context.config.fail(key, "expected a mapping of the " + key + " stage's keys");
  YAML::Node out = section && section.IsMap() ? YAML::Clone(section) : YAML::Node(YAML::NodeType::Map);
  for (const auto& kv : derived)
    if (!out[kv.first.as<std::string>()]) out[kv.first.as<std::string>()] = kv.second;
  // The node's name is the scenario file: relative paths resolve from its folder.
  return config::Node::from_yaml(out, context.scenario.file.string() + " (section " + key + ")");
}

std::string input_identity(const std::vector<std::filesystem::path>& inputs) {
  std::string out;
  for (const auto& p : inputs) {
    io::Reader r(p);
    const layout::Attribute& config = layout::every_file::config_sha256;
    out += "# input " + p.filename().string() + " " + config.name + " " + r.attribute(config.object, config.name) + "\n";
  }
  return out;
}

PlannedEpochs planned_epochs(const campaign::StageContext& context) {
  const config::Node& n = context.config;
  PlannedEpochs e;
  e.step_s = n.get<double>("output_step_s", dynamics::default_output_step_s, "s", "output sampling step", config::positive);
  e.span_days = n.get<double>("span_days", dynamics::default_span_days, "d", "simulated span", config::positive);
  e.count = static_cast<std::size_t>(std::llround(e.span_days * time::seconds_per_day / e.step_s)) + 1;
  return e;
}

Sampling sampling_of(const campaign::StageContext& context, const std::filesystem::path& orbit) {
  if (!std::filesystem::exists(orbit)) {
    const PlannedEpochs planned = planned_epochs(context);
    return {planned.step_s, planned.count, false};
  }
  const io::Reader r(orbit);
  const std::string time = layout::path(layout::orbit::t_tt_s);
  const std::vector<hsize_t> dims = r.dims(time);
  if (dims.size() != 1 || dims[0] < 2) throw InputError({orbit.string(), 0, time}, "expected at least two epochs");
  const std::vector<double> t = r.read_slab(time, {0}, {2});
  const double step = t[1] - t[0];
  if (!(step > 0)) throw InputError({orbit.string(), 0, time}, "epochs not increasing");
  return {step, static_cast<std::size_t>(dims[0]), true};
}

campaign::StageOutcome on_first_rank(const campaign::StageContext& context,
                                     const std::function<campaign::StageOutcome()>& work) {
  campaign::StageOutcome out;
  parallel::collective(context.comm, [&] {
    if (context.comm.rank() == 0) out = work();
  });
  return out;
}

config::Node with_stage_luts(const campaign::StageContext& c) {
  const std::vector<campaign::LutTable> stated = campaign::read_lut_statement(c.directory);
  YAML::Node doc = YAML::Clone(c.config.yaml());
  for (const auto& shape : campaign::satellite_shapes(c.config)) {
    const std::string& sat = shape.first;  // named, not a structured binding: lambdas capture it
    const std::filesystem::path shape_file = std::filesystem::absolute(shape.second).lexically_normal();
    const auto t = std::find_if(stated.begin(), stated.end(), [&](const campaign::LutTable& entry) {
      return entry.satellite == sat && entry.shape_file == shape_file;
    });
    if (t == stated.end()) continue;
    // A stated table is the lut stage's finished output: one changed since (or replaced,
    // removed) is refused, not silently replaced by a start-up table.
    if (!io::is_complete_output(t->table, t->identity)) {
      io::Reader(t->table).require_complete();  // names a missing, unfinished or changed table
      throw InputError({t->table.string()}, "the lut stage's table of satellite " + sat + " (stated in " +
                                                campaign::lut_statement_path(c.directory).string() +
                                                ") has another identity or layout version; run the lut stage again");
    }
    YAML::Node s = doc["satellites"][sat];
    s.remove("shape");
    s.remove("lut_resolution_deg");
    s["lut"] = t->table.string();
  }
  return config::Node::from_yaml(doc, c.config.file());
}

}  // namespace graceloop::stages
