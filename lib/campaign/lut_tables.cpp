#include "campaign/lut_tables.hpp"

#include <yaml-cpp/yaml.h>

#include "core/hash.hpp"
#include "geometry/shape.hpp"
#include "io/layout.hpp"
#include "io/text.hpp"

namespace graceloop::campaign {

namespace fs = std::filesystem;

LutJob lut_job(const fs::path& shape_file, const config::Node& lut_section) {
  LutJob job{{shape_file, geometry::read_lut_options(lut_section)}, ""};
  lut_section.finish();
  auto node = config::Node::load_file(shape_file.string());
  geometry::read_shape(node, shape_file.parent_path());  // checks it, fills the resolved keys
  YAML::Node resolved;
  resolved["lut"] = YAML::Load(lut_section.resolved_yaml());
  resolved["shape"] = YAML::Load(node.resolved_yaml());
  job.resolved = YAML::Dump(resolved);
  return job;
}

fs::path lut_output(const fs::path& scenario_dir, const LutJob& job) {
  std::string name = layout::run::lut_table.path;  // lut/{shape}-{hash12}.h5
  name.replace(name.find("{hash12}"), 8, job.identity().substr(0, 12));
  name.replace(name.find("{shape}"), 7, job.spec.shape_file.stem().string());
  return scenario_dir / name;
}

std::vector<std::pair<std::string, fs::path>> satellite_shapes(const config::Node& scenario) {
  std::vector<std::pair<std::string, fs::path>> out;
  const YAML::Node sats = scenario.yaml()["satellites"];
  if (!sats || !sats.IsMap()) return out;
  for (const auto& kv : sats) {
    const YAML::Node shape = kv.second["shape"];
    if (!shape || !shape.IsScalar() || shape.as<std::string>().empty()) continue;
    fs::path p(shape.as<std::string>());
    if (!p.is_absolute()) p = fs::path(scenario.file()).parent_path() / p;
    out.emplace_back(kv.first.as<std::string>(), p);
  }
  return out;
}

fs::path lut_statement_path(const fs::path& scenario_dir) { return scenario_dir / layout::run::lut_tables.path; }

void write_lut_statement(const fs::path& scenario_dir, const std::vector<LutTable>& tables) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "satellites" << YAML::Value << YAML::BeginMap;
  for (const LutTable& t : tables)
    e << YAML::Key << t.satellite << YAML::Value << YAML::BeginMap                                       //
      << YAML::Key << "shape" << YAML::Value << fs::absolute(t.shape_file).lexically_normal().string()  //
      << YAML::Key << "table" << YAML::Value << fs::absolute(t.table).lexically_normal().string()       //
      << YAML::Key << "identity" << YAML::Value << t.identity << YAML::EndMap;
  e << YAML::EndMap << YAML::EndMap;
  io::write_text_file(lut_statement_path(scenario_dir),
                      std::string("# The lut stage's tables of this scenario, one per satellite with a shape\n") + e.c_str() + "\n");
}

std::vector<LutTable> read_lut_statement(const fs::path& scenario_dir) {
  const fs::path file = lut_statement_path(scenario_dir);
  if (!fs::exists(file)) return {};
  const config::Node node = config::Node::load_file(file.string());
  const config::Node sats = node.child("satellites", "the table of each satellite with a shape");
  std::vector<LutTable> out;
  for (const auto& kv : sats.yaml()) {
    const std::string sat = kv.first.as<std::string>();
    const config::Node entry = sats.child(sat, "one satellite's table");
    out.push_back({sat, entry.require<std::string>("shape", "", "shape file the table was built from"),
                   entry.require<std::string>("table", "", "table file"),
                   entry.require<std::string>("identity", "", "SHA-256 of the resolved shape and lut options")});
    entry.finish();
  }
  sats.finish();
  node.finish();
  return out;
}

}  // namespace graceloop::campaign
