// The gravity field recovery file (layout::gfr; docs/gfr.md "Output", docs/layout.md): its one
// writer. The file holds the recovered coefficients and their formal errors (vector and C/S
// triangles), the reference and the difference, degree RMS, the stochastic model of each
// iteration, the first pair's series, each further pair's part, the optional per-arc fields
// and normal equations, and what the recovery was made of (reference field, background,
// signal, orbit and noise files).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "gfr/recovery.hpp"
#include "io/provenance.hpp"

namespace graceloop::gfr {

/// One pair of the recovery as the file records it.
struct PairRecord {
  const PairOrbit* orbit = nullptr;               ///< its orbit (epochs of the series)
  const Observations* observations = nullptr;     ///< its reduced observations and noise
  std::filesystem::path orbit_file;               ///< the orbit file it came from
  std::filesystem::path noise_file;               ///< its noise file; empty: noise-free
};

/// What the file states of the recovery's inputs beside the result.
struct InputRecord {
  std::string reference_field;        ///< the reference field's file
  std::string reference_time;         ///< the epoch the reference field was evaluated at
  std::string reference_tide_system;  ///< its tide system (ICGEM header)
  std::string background;             ///< the background models' mismatch (background::Mismatch::summary)
  std::string aliasing;               ///< its short label (background::Mismatch::label)
  std::vector<double> monthly_signal_m;  ///< degree RMS of the month's signal (empty: none) [m]
  int signal_year = 0;                ///< the year of that signal
  std::vector<PairRecord> pairs;      ///< in the recovery's order; the first is the one /series holds
};

/// Writes `output` (temporary name until committed; collective over comm, the normal matrix
/// in parallel): the result, the pairs, the input record, the provenance and the wall time
/// since `started`. PreconditionError unless the recovery succeeded and `inputs` has one
/// record per pair.
void write_gfr_file(const std::filesystem::path& output, const io::Provenance& provenance, const parallel::Comm& comm,
                    const Settings& settings, const Parameters& params, const Coefficients& reference, const InputRecord& inputs,
                    const Recovery& result, std::chrono::steady_clock::time_point started);

}  // namespace graceloop::gfr
