// The lut stage: the force table of each satellite's shape (once per distinct shape and
// options) from the scenario's `lut` section, into RUN/<scenario>/lut/, with the statement the
// orbit and lifetime stages read (campaign/lut_tables.hpp); a table of the same identity in
// another scenario folder of the run is copied, not built again.
#pragma once

#include <filesystem>

#include "campaign/lut_tables.hpp"
#include "stages/stage.hpp"

namespace graceloop::stages {

/// Builds one job's table by ray tracing (geometry::ForceTable) and writes it to `out`
/// (temporary name until complete), logging its size and time.
void build_lut_table(const campaign::LutJob& job, const std::filesystem::path& out);

}  // namespace graceloop::stages
