// Time scales as distinct types: an instant is a two-part Julian date (ERFA convention,
// jd1 + jd2 days) tagged with its scale, never a bare double of unknown origin.
//
// Conversions between UTC, TAI, TT and GPS are exact (leap seconds from ERFA's eraDat, which
// carries the IERS table; tests check it against USNO's tai-utc.dat). UT1 needs UT1-UTC from
// the Earth orientation parameters (frames/eop.hpp). Precision: a two-part date with
// |jd2| <= 1 resolves about 1e-11 s.
#pragma once

#include <cmath>
#include <compare>
#include <string>

namespace graceloop::time {

enum class Scale { UTC, TAI, TT, GPS, UT1 };
const char* name(Scale s);

inline constexpr double seconds_per_day = 86400.0;
inline constexpr double mjd_zero_jd = 2400000.5;      ///< JD of MJD 0
inline constexpr double tt_minus_tai_s = 32.184;      ///< IAU 1991 (IERS Conventions 2010, sec. 10.1)
inline constexpr double tai_minus_gps_s = 19.0;       ///< GPS time = TAI - 19 s (IS-GPS-200)

/// An instant in scale S as a two-part Julian date.
template <Scale S>
class Time {
 public:
  static constexpr Scale scale = S;
  constexpr Time() = default;
  /// From a two-part Julian date (days); the split is normalised to jd1 = whole MJD + 2400000.5.
  Time(double jd1, double jd2) : jd1_(jd1), jd2_(jd2) { normalise(); }
  /// From a Modified Julian Date split into whole days and a fraction (days).
  static Time from_mjd(double mjd_days, double fraction_days = 0.0) {
    return Time(mjd_zero_jd + mjd_days, fraction_days);
  }
  constexpr double jd1() const { return jd1_; }  ///< days
  constexpr double jd2() const { return jd2_; }  ///< days
  /// MJD as one double (about 1e-6 s resolution): for display and interpolation keys.
  constexpr double mjd() const { return (jd1_ - mjd_zero_jd) + jd2_; }
  /// The instant plus `s` SI seconds (for UTC only within a day free of leap seconds: prefer TAI).
  Time plus_seconds(double s) const { return Time(jd1_, jd2_ + s / seconds_per_day); }
  /// Seconds from `earlier` to this instant, in this scale.
  constexpr double seconds_since(const Time& earlier) const {
    return ((jd1_ - earlier.jd1_) + (jd2_ - earlier.jd2_)) * seconds_per_day;
  }
  constexpr auto operator<=>(const Time& o) const {
    double d = (jd1_ - o.jd1_) + (jd2_ - o.jd2_);
    return d < 0 ? std::partial_ordering::less : d > 0 ? std::partial_ordering::greater : std::partial_ordering::equivalent;
  }
  constexpr bool operator==(const Time& o) const { return (jd1_ - o.jd1_) + (jd2_ - o.jd2_) == 0; }

 private:
  /// jd1 becomes 2400000.5 + whole MJD, jd2 the fraction of that day in [0, 1).
  void normalise() {
    double m = jd1_ - mjd_zero_jd;
    double whole = std::floor(m);
    jd1_ = mjd_zero_jd + whole;
    jd2_ += m - whole;
    double days = std::floor(jd2_);
    jd1_ += days;
    jd2_ -= days;
  }
  double jd1_ = mjd_zero_jd;
  double jd2_ = 0.0;
};

using TimeUTC = Time<Scale::UTC>;
using TimeTAI = Time<Scale::TAI>;
using TimeTT = Time<Scale::TT>;
using TimeGPS = Time<Scale::GPS>;
using TimeUT1 = Time<Scale::UT1>;

/// Calendar date and time of day (UTC: seconds may reach 60.999 in a leap second).
struct CalendarTime {
  int year, month, day, hour, minute;
  double second;
};

/// Parses ISO 8601 "YYYY-MM-DD[Thh:mm[:ss[.fff]]]" (optional trailing Z) as UTC.
/// Throws InputError naming `what` (e.g. the option or key) for a malformed or impossible date.
TimeUTC parse_utc(const std::string& iso, const std::string& what = "date");
CalendarTime calendar(const TimeUTC& t);
/// ISO 8601 text with the given number of decimals of seconds, e.g. "2008-01-08T00:00:00.000Z".
std::string iso(const TimeUTC& t, int decimals = 3);
/// Day of year (1..366) and seconds of day of a UTC instant (NRLMSISE-00 style inputs).
struct DayOfYear {
  int year, day_of_year;
  double seconds_of_day;
};
DayOfYear day_of_year(const TimeUTC& t);

/// TAI-UTC in seconds at a UTC instant (ERFA eraDat; before 1972 the drift formula).
double tai_minus_utc_s(const TimeUTC& t);

TimeTAI to_tai(const TimeUTC& t);
TimeUTC to_utc(const TimeTAI& t);
TimeTT to_tt(const TimeTAI& t);
TimeTAI to_tai(const TimeTT& t);
TimeGPS to_gps(const TimeTAI& t);
TimeTAI to_tai(const TimeGPS& t);
TimeTT to_tt(const TimeUTC& t);
TimeUTC to_utc(const TimeTT& t);
/// UT1 from UTC and UT1-UTC (seconds, from the EOP).
TimeUT1 to_ut1(const TimeUTC& t, double ut1_minus_utc_s);

}  // namespace graceloop::time
