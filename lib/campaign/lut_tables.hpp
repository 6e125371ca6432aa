// The force tables of a scenario's shapes between the lut and the orbit stage: which table
// a shape gets (its identity: the SHA-256 of the resolved shape and lut options), where the
// lut stage writes it (RUN/<scenario>/lut/<shape>-<hash12>.h5), and the statement the lut
// stage leaves next to its tables (RUN/<scenario>/lut/tables.yaml) saying which table it
// wrote for which satellite. The orbit stage takes its tables from that statement; it does
// not re-read the shapes to recompute where they would be.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "core/job.hpp"
#include "geometry/lut.hpp"

namespace graceloop::campaign {

/// A force table to build: the shape and the options.
struct LutSpec {
  std::filesystem::path shape_file;  ///< shape YAML
  geometry::LutOptions options;      ///< grid and ray spacing
};
/// The lut stage's job (core/job.hpp): resolved = the lut options and the resolved shape.
using LutJob = Job<LutSpec>;
/// Reads and checks the shape and the lut options (a `lut` section or the command line's).
LutJob lut_job(const std::filesystem::path& shape_file, const config::Node& lut_section);
/// Where the lut stage puts a job's table: DIR/lut/<shape>-<first 12 hex of its hash>.h5.
std::filesystem::path lut_output(const std::filesystem::path& scenario_dir, const LutJob& job);
/// The satellites of a scenario config that name a `shape` file, with the path resolved
/// against the scenario file's folder.
std::vector<std::pair<std::string, std::filesystem::path>> satellite_shapes(const config::Node& scenario);

/// One satellite's line of the lut stage's statement.
struct LutTable {
  std::string satellite;             ///< "A" or "B"
  std::filesystem::path shape_file;  ///< the shape the table was built from (as the scenario names it, resolved)
  std::filesystem::path table;       ///< the table file (absolute)
  std::string identity;              ///< SHA-256 of the job's resolved text (the table's config_hash)
};
/// RUN/<scenario>/lut/tables.yaml.
std::filesystem::path lut_statement_path(const std::filesystem::path& scenario_dir);
/// Writes the statement atomically (io::write_text_file).
void write_lut_statement(const std::filesystem::path& scenario_dir, const std::vector<LutTable>& tables);
/// The statement's tables; empty when the lut stage has not written one in this directory.
/// A statement that does not parse is an InputError naming the file and key.
std::vector<LutTable> read_lut_statement(const std::filesystem::path& scenario_dir);

}  // namespace graceloop::campaign
