// The report stage: the campaign report (Leipner et al.'s figures as PNG, a table per
// scenario, index.html) drawn by tools/report.py (Debian's python3 with matplotlib and h5py)
// from the HDF5 files of a run directory, into RUN/report/.
#pragma once

#include <filesystem>
#include <string>

#include "stages/stage.hpp"

namespace graceloop::stages {

/// Runs tools/report.py (or `script`, when given) on the run directory `run` into `out`;
/// returns its exit status.
int draw_report(const std::filesystem::path& run, const std::filesystem::path& out, const std::string& script);

}  // namespace graceloop::stages
