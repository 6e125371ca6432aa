#include "time/time.hpp"

#include <erfa.h>
#include <erfam.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include "core/error.hpp"

namespace graceloop::time {

const char* name(Scale s) {
  switch (s) {
    case Scale::UTC: return "UTC";
    case Scale::TAI: return "TAI";
    case Scale::TT: return "TT";
    case Scale::GPS: return "GPS";
    case Scale::UT1: return "UT1";
  }
  return "?";
}

TimeUTC parse_utc(const std::string& iso_text, const std::string& what) {
  static const std::regex re(R"(^\s*(\d{4})-(\d{2})-(\d{2})(?:[T ](\d{2}):(\d{2})(?::(\d{2}(?:\.\d*)?))?)?[Zz]?\s*$)");
  std::smatch m;
  if (!std::regex_match(iso_text, m, re))
    throw InputError({"", 0, what}, "'" + iso_text + "' is not an ISO 8601 date YYYY-MM-DD[Thh:mm[:ss.sss]]");
  int y = std::stoi(m[1]), mo = std::stoi(m[2]), d = std::stoi(m[3]);
  int h = m[4].matched ? std::stoi(m[4]) : 0, mi = m[5].matched ? std::stoi(m[5]) : 0;
  double s = m[6].matched ? std::stod(m[6]) : 0.0;
  double jd1 = 0, jd2 = 0;
  int st = eraDtf2d("UTC", y, mo, d, h, mi, s, &jd1, &jd2);
  if (st < 0 || st >= 2)  // 2, 3: time after the end of the day (e.g. 23:59:60 on a day without a leap second)
    throw InputError({"", 0, what}, "'" + iso_text + "' is not a valid UTC date and time (ERFA eraDtf2d status " +
                                        std::to_string(st) + ")");
  return TimeUTC(jd1, jd2);
}

CalendarTime calendar(const TimeUTC& t) {
  int y = 0, mo = 0, d = 0, ihmsf[4] = {0, 0, 0, 0};
  // 6 decimals of seconds; the caller formats what it needs.
  eraD2dtf("UTC", 6, t.jd1(), t.jd2(), &y, &mo, &d, ihmsf);
  return {y, mo, d, ihmsf[0], ihmsf[1], ihmsf[2] + ihmsf[3] * 1e-6};
}

std::string iso(const TimeUTC& t, int decimals) {
  int y = 0, mo = 0, d = 0, ihmsf[4] = {0, 0, 0, 0};
  eraD2dtf("UTC", decimals, t.jd1(), t.jd2(), &y, &mo, &d, ihmsf);
  char buf[64];
  if (decimals > 0)
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%0*dZ", y, mo, d, ihmsf[0], ihmsf[1], ihmsf[2],
                  decimals, ihmsf[3]);
  else
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02dZ", y, mo, d, ihmsf[0], ihmsf[1], ihmsf[2]);
  return buf;
}

DayOfYear day_of_year(const TimeUTC& t) {
  CalendarTime c = calendar(t);
  double jd0 = 0, jd_jan1 = 0, dummy = 0;
  eraCal2jd(c.year, c.month, c.day, &dummy, &jd0);
  eraCal2jd(c.year, 1, 1, &dummy, &jd_jan1);
  return {c.year, static_cast<int>(jd0 - jd_jan1) + 1, c.hour * 3600.0 + c.minute * 60.0 + c.second};
}

double tai_minus_utc_s(const TimeUTC& t) {
  CalendarTime c = calendar(t);
  double dat = 0;
  double fraction = t.jd2();
  int st = eraDat(c.year, c.month, c.day, fraction, &dat);
  if (st < 0) throw Error("ERFA eraDat: no TAI-UTC for " + iso(t) + " (status " + std::to_string(st) + ")");
  return dat;
}

TimeTAI to_tai(const TimeUTC& t) {
  double a = 0, b = 0;
  int st = eraUtctai(t.jd1(), t.jd2(), &a, &b);
  if (st < 0) throw Error("ERFA eraUtctai failed for " + iso(t));
  return TimeTAI(a, b);
}

TimeUTC to_utc(const TimeTAI& t) {
  double a = 0, b = 0;
  int st = eraTaiutc(t.jd1(), t.jd2(), &a, &b);
  if (st < 0) throw Error("ERFA eraTaiutc failed");
  return TimeUTC(a, b);
}

TimeTT to_tt(const TimeTAI& t) { return TimeTT(t.jd1(), t.jd2() + tt_minus_tai_s / seconds_per_day); }
TimeTAI to_tai(const TimeTT& t) { return TimeTAI(t.jd1(), t.jd2() - tt_minus_tai_s / seconds_per_day); }
TimeGPS to_gps(const TimeTAI& t) { return TimeGPS(t.jd1(), t.jd2() - tai_minus_gps_s / seconds_per_day); }
TimeTAI to_tai(const TimeGPS& t) { return TimeTAI(t.jd1(), t.jd2() + tai_minus_gps_s / seconds_per_day); }
TimeTT to_tt(const TimeUTC& t) { return to_tt(to_tai(t)); }
TimeUTC to_utc(const TimeTT& t) { return to_utc(to_tai(t)); }

TimeUT1 to_ut1(const TimeUTC& t, double ut1_minus_utc_s) {
  double a = 0, b = 0;
  int st = eraUtcut1(t.jd1(), t.jd2(), ut1_minus_utc_s, &a, &b);
  if (st < 0) throw Error("ERFA eraUtcut1 failed for " + iso(t));
  return TimeUT1(a, b);
}


}  // namespace graceloop::time
