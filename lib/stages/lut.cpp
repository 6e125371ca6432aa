#include "stages/lut.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <optional>

#include "campaign/lut_tables.hpp"
#include "core/hash.hpp"
#include "core/log.hpp"
#include "geometry/lut.hpp"
#include "io/hdf5.hpp"
#include "io/provenance.hpp"
#include "io/signal_cleanup.hpp"
#include "stages/context.hpp"

namespace graceloop::stages {

namespace fs = std::filesystem;

/// Builds one job's table and writes it to `out` (temporary name until complete).
void build_lut_table(const campaign::LutJob& job, const fs::path& out) {
  auto node = config::Node::load_file(job.spec.shape_file.string());
  geometry::Shape shape = geometry::read_shape(node, job.spec.shape_file.parent_path());
  geometry::RayTracedForces model(std::move(shape), job.spec.options.sample_spacing_m);
  auto t0 = std::chrono::steady_clock::now();
  auto table = geometry::ForceTable::build_logged(model, job.spec.options);
  double seconds = seconds_since(t0);
  table.write(out, io::make_provenance("lut", job.resolved));
  spdlog::info("lut {}: {} x {} directions, {} rays per direction at most, {:.1f} s -> {}", model.shape().name(),
               table.n_theta(), table.n_phi(), model.caster().sample_count(), seconds, out.string());
}

namespace {

/// A complete table of this identity in another scenario folder of the run, if any.
std::optional<fs::path> complete_twin(const fs::path& run, const fs::path& name, const std::string& hash) {
  for (const auto& entry : fs::directory_iterator(run)) {
    const fs::path candidate = entry.path() / "lut" / name;
    if (entry.is_directory() && io::is_complete_output(candidate, hash)) return candidate;
  }
  return std::nullopt;
}

/// The lut stage: the table of each satellite's shape (once per distinct shape) with the
/// scenario's `lut` section, into RUN/<scenario>/lut/.
campaign::StageOutcome run_lut_stage(const campaign::StageContext& c) {
  campaign::StageOutcome outcome;
  outcome.skipped = true;
  std::vector<campaign::LutTable> tables;  // the statement for the orbit stage
  for (const auto& [sat, shape_file] : campaign::satellite_shapes(c.config)) {
    const campaign::LutJob job = campaign::lut_job(shape_file, c.config.child_or_empty("lut", "lookup-table settings"));
    const fs::path out = campaign::lut_output(c.directory, job);
    const std::string hash = job.identity();
    const bool built_already = std::any_of(tables.begin(), tables.end(), [&](const auto& t) { return t.table == out; });
    tables.push_back({sat, shape_file, out, hash});
    outcome.output = out;
    if (built_already || io::is_complete_output(out, hash)) continue;
    outcome.skipped = false;
    fs::create_directories(out.parent_path());
    if (auto twin = complete_twin(c.directory.parent_path(), out.filename(), hash)) {
      // The same shape and options in another scenario of the run: the same table.
      const fs::path tmp = out.string() + ".tmp";
      const io::RemovedOnSignal removal(tmp);
      fs::copy_file(*twin, tmp, fs::copy_options::overwrite_existing);
      fs::rename(tmp, out);
      spdlog::info("lut: {} is the table of {}, copied", out.string(), twin->string());
      continue;
    }
    build_lut_table(job, out);
  }
  if (!tables.empty()) campaign::write_lut_statement(c.directory, tables);
  return outcome;
}

}  // namespace

Stage lut_stage() {
  return {"lut", [](const campaign::StageContext& c) { return on_first_rank(c, [&] { return run_lut_stage(c); }); },
          [](const campaign::StageContext& c) {
            for (const auto& [sat, shape_file] : campaign::satellite_shapes(c.config))
              campaign::lut_job(shape_file, c.config.child_or_empty("lut", "lookup-table settings"));
          }};
}

}  // namespace graceloop::stages
