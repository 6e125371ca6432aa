// The check every reader of a user's file makes before opening it: the path must name a
// regular file (a FIFO blocks open() until a writer comes, a device such as /dev/zero reads
// forever, a directory or socket is no file) of at most the size limit of its kind. The kind
// is found by stat(2), which never opens the file. docs/faults.md lists the limits.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace graceloop {

/// Size limits of the files graceloop reads, by kind [bytes]: generous, several times the
/// largest real file of the kind, so that only a wrong file (or a wrong path) meets them.
namespace input_limit {
/// ICGEM .gfc: d/o 2190 with formal errors is about 300 MB.
inline constexpr std::uintmax_t gravity_field = 2'000'000'000;
/// Ocean-tide models in the IERS format (fes2004_Cnm-Snm.dat: 3.4 MB for d/o 100).
inline constexpr std::uintmax_t ocean_tides = 500'000'000;
/// IERS finals2000A.all: 3.4 MB for 1973-2027 (190 bytes a day).
inline constexpr std::uintmax_t eop = 100'000'000;
/// USNO tai-utc.dat: 3.3 kB (one line per leap second).
inline constexpr std::uintmax_t leap_seconds = 1'000'000;
/// CelesTrak SpaceWeather-All: 3.1 MB for 1957-2026 (one line a day).
inline constexpr std::uintmax_t space_weather = 100'000'000;
/// NRLMSISE-00 coefficient tables: 44 kB.
inline constexpr std::uintmax_t msis_coefficients = 10'000'000;
/// YAML configs (scenarios, shapes, instruments, campaigns, settings): a few kB each.
inline constexpr std::uintmax_t config = 16'000'000;
/// OBJ/STL meshes: 50 000 facets (the facet limit) in ASCII STL are about 13 MB.
inline constexpr std::uintmax_t mesh = 500'000'000;
/// Text tables of the gravity and density commands (points, batches).
inline constexpr std::uintmax_t text_table = 1'000'000'000;
/// HDF5 inputs (orbit, noise, LUT, spectra): a ten-year orbit at 5 s is about 52 GB (427 MB a month).
inline constexpr std::uintmax_t hdf5 = 1'000'000'000'000;
}  // namespace input_limit

/// InputError naming `path` unless it is a regular file (symbolic links followed) of at
/// most `max_bytes`: a missing file, a directory, a FIFO, a character or block device and a
/// socket are named as such; `what` says what the file should be ("the ICGEM gravity field").
void require_regular_input(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes);

}  // namespace graceloop
