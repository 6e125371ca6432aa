// GRACE-FO Level-1B ASCII files, the format the mission's Science Data System distributes and
// GROOPS, GRACE-SIGMA and other processing systems read (GRACE-FO Level-1 Data Product User
// Handbook, JPL D-56935, 2019; the YAML encoding of the NASA technical note on GRACE/GRACE-FO
// ASCII data): a YAML header
//   header:
//     dimensions: {num_records}
//     global_attributes: {title, summary, instrument, platform, processing_level, ...}
//     non-standard_attributes: {epoch_time, ...}
//     variables: [- NAME: {comment: "Nth column", long_name, units, coverage_content_type}]
// closed by the line "# End of YAML header", then one record per line, fields separated by
// blanks in the order of `variables`, quality flags as 8 bits written '0'/'1' (most
// significant first). Time is gps_time, whole seconds past 2000-01-01 12:00:00 GPS time
// ("continuous seconds past 01-Jan-2000 11:59:47 UTC"); one file per product, satellite and
// GPS day, named PRODUCT_YYYY-MM-DD_S_04.txt (S: the GRACE-FO satellite letter, C or D, or Y
// for a product of the pair).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace graceloop::io::l1b {

/// One column of a product.
struct Variable {
  std::string name;       ///< e.g. "xpos"
  std::string long_name;  ///< what it is
  std::string units;      ///< e.g. "m" (empty: none)
  std::string content_type = "physicalMeasurement";  ///< coverage_content_type
};

/// A product of one satellite (or of the pair).
struct Product {
  std::string name;        ///< e.g. "GNV1B"
  std::string satellite;   ///< C, D, or Y for the pair
  std::string title;       ///< global_attributes.title
  std::string instrument;  ///< global_attributes.instrument, e.g. "ACC"
  std::string summary;     ///< what the file holds and how it was made
  std::vector<Variable> variables;  ///< the columns after gps_time
};

/// The seconds past 2000-01-01 12:00:00 GPS of the epoch `t_tt_s` TT seconds after the epoch
/// of MJD (TT) `epoch_mjd_tt` [s]. InputError at `where` unless that is a whole second (to
/// 1e-4 s): the records carry whole GPS seconds.
long gps_seconds(double epoch_mjd_tt, double t_tt_s, const InputLocation& where);
/// The GPS calendar date of GPS second `gps_s`, "YYYY-MM-DD".
std::string gps_date(long gps_s);
/// "YYYY-MM-DDThh:mm:ss.00" in GPS time.
std::string gps_iso(long gps_s);

/// The file of the records i in [first, last) with gps times `gps_s`: the header, then
/// gps_time followed by `record(i)` (the other fields, already formatted) per line.
std::string file_text(const Product& p, const std::vector<long>& gps_s, std::size_t first, std::size_t last,
                      const std::function<std::string(std::size_t)>& record, const std::string& source);

/// Writes one file per GPS day of `gps_s` (increasing) into `dir`, each atomically
/// (io::write_text_file); returns the files in order.
std::vector<std::filesystem::path> write_days(const std::filesystem::path& dir, const Product& p, const std::vector<long>& gps_s,
                                              const std::function<std::string(std::size_t)>& record, const std::string& source);

}  // namespace graceloop::io::l1b
