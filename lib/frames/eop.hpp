// Earth orientation parameters (IERS finals2000A.all, IAU 2000A series): polar motion,
// UT1-UTC, length of day and celestial pole offsets dX, dY, interpolated to any instant.
//
// Interpolation: 4-point Lagrange (cubic) on daily values, as recommended by the IERS
// Conventions 2010 (sec. 5.5.1), with UT1-UTC interpolated as UT1-TAI so that leap seconds do
// not spoil it. These are the daily values only: the sub-daily ocean-tide and libration terms
// (IERS Conventions eq. 5.11) are added by EarthOrientation (frames/subdaily_eop.hpp).
// Outside the file's span: an error, or, when the user asks for it explicitly, zero EOP with
// a warning.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "time/time.hpp"

namespace graceloop::frames {

/// EOP at one instant (SI units: radians and seconds).
struct EopValues {
  double xp_rad = 0;           ///< polar motion x
  double yp_rad = 0;           ///< polar motion y
  double ut1_minus_utc_s = 0;  ///< UT1-UTC
  double lod_s = 0;            ///< excess length of day
  double dx_rad = 0;           ///< celestial pole offset dX (IAU 2006/2000A)
  double dy_rad = 0;           ///< celestial pole offset dY
};

enum class Bulletin { A, B };
enum class OutsideSpan { error, zero_with_warning };

class EopSeries {
 public:
  /// Reads finals2000A.all (Bulletin A columns, or B where given); malformed lines are
  /// InputErrors with file and line.
  static EopSeries read_finals2000a(const std::filesystem::path& file, Bulletin bulletin = Bulletin::A,
                                    OutsideSpan outside = OutsideSpan::error);
  /// All-zero EOP (for tests and explicit user choice).
  static EopSeries zero();

  /// EOP at a UTC instant.
  EopValues at(const time::TimeUTC& t) const;
  double first_mjd() const;  ///< days (UTC)
  double last_mjd() const;   ///< days (UTC)
  /// True when `at(t)` can interpolate: one daily value before t's day and one after it.
  bool covers(const time::TimeUTC& t) const;
  /// Whole days (MJD, UTC) of daily values.
  struct Days {
    double first_mjd, last_mjd;
  };
  /// The daily values the 4-point interpolation needs for instants from `first` to `last`:
  /// MJD floor(first) - 1 to ceil(last) + 1.
  static Days days_needed(const time::TimeUTC& first, const time::TimeUTC& last);
  const std::filesystem::path& source() const { return source_; }

 private:
  struct Node {
    double mjd;  // days, 0h UTC
    EopValues v; // ut1_minus_utc_s holds UT1-TAI here
  };
  std::vector<Node> nodes_;
  std::filesystem::path source_;
  OutsideSpan outside_ = OutsideSpan::error;
  bool zero_ = false;
  std::shared_ptr<std::once_flag> warn_once_ = std::make_shared<std::once_flag>();
};

}  // namespace graceloop::frames
