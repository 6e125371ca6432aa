#include "io/l1b.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "io/text.hpp"
#include "time/time.hpp"

namespace graceloop::io::l1b {

namespace {

/// 2000-01-01 12:00:00 GPS, the records' time origin, is TT - GPS = 51.184 s after J2000.0
/// TT (MJD 51544.5).
constexpr double j2000_mjd = 51544.5;
constexpr double tt_minus_gps_s = time::tt_minus_tai_s + time::tai_minus_gps_s;
/// Days from 1970-01-01 to 2000-01-01.
constexpr long days_1970_to_2000 = 10957;

/// The GPS day of GPS second s, counted from 2000-01-01: second 0 is 12:00 of that day.
long gps_day(long gps_s) { return static_cast<long>(std::floor((static_cast<double>(gps_s) + 43200.0) / 86400.0)); }

std::string two(int v) {
  char b[8];
  std::snprintf(b, sizeof b, "%02d", v);
  return b;
}

/// A YAML scalar in double quotes (the header's free texts may hold ':' or '#').
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string header(const Product& p, std::size_t records, long first_gps, long last_gps, const std::string& source) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char created[32];
  std::strftime(created, sizeof created, "%Y-%m-%dT%H:%M:%SZ", &utc);
  std::ostringstream h;
  h << "header:\n  dimensions:\n    num_records: " << records << "\n  global_attributes:\n"
    << "    acknowledgement: " << quoted("Simulated data of a GRACE-like mission (graceloop), not mission data") << "\n"
    << "    conventions: CF-1.6, ACDD-1.3, ISO 8601\n"
    << "    creator_name: graceloop\n"
    << "    creator_type: software\n"
    << "    date_created: " << created << "\n"
    << "    instrument: " << p.instrument << "\n"
    << "    platform: " << (p.satellite == "Y" ? std::string("GRACE C and D (simulated)") : "GRACE " + p.satellite + " (simulated)") << "\n"
    << "    processing_level: 1B\n"
    << "    product_version: 04\n"
    << "    source: " << quoted(source) << "\n"
    << "    summary: " << quoted(p.summary) << "\n"
    << "    time_coverage_start: " << gps_iso(first_gps) << "\n"
    << "    time_coverage_stop: " << gps_iso(last_gps) << "\n"
    << "    title: " << quoted(p.title) << "\n"
    << "  non-standard_attributes:\n"
    << "    epoch_time: 2000-01-01T12:00:00.00\n"
    << "    time_scale: GPS\n"
    << "  variables:\n";
  auto variable = [&](int column, const Variable& v) {
    h << "    - " << v.name << ":\n        comment: " << column << (column == 1 ? "st" : column == 2 ? "nd" : column == 3 ? "rd" : "th")
      << " column\n        coverage_content_type: " << v.content_type << "\n        long_name: " << quoted(v.long_name) << "\n";
    if (!v.units.empty()) h << "        units: " << v.units << "\n";
  };
  variable(1, {"gps_time", "Continuous seconds past 01-Jan-2000 11:59:47 UTC", "second", "referenceInformation"});
  for (std::size_t i = 0; i < p.variables.size(); ++i) variable(static_cast<int>(i) + 2, p.variables[i]);
  h << "# End of YAML header\n";
  return h.str();
}

}  // namespace

long gps_seconds(double epoch_mjd_tt, double t_tt_s, const InputLocation& where) {
  // The epoch's part first, then the (exact) offset: MJD in a double resolves ~1 us.
  const double s = (epoch_mjd_tt - j2000_mjd) * 86400.0 - tt_minus_gps_s + t_tt_s;
  const double whole = std::round(s);
  if (!(std::abs(s - whole) < 1e-4))
    throw InputError(where, "epoch at " + std::to_string(s) + " s past 2000-01-01 12:00 GPS: Level-1B records need whole GPS seconds "
                            "(a scenario epoch at a whole UTC second gives them)");
  return static_cast<long>(whole);
}

std::string gps_date(long gps_s) {
  const std::chrono::year_month_day ymd{std::chrono::sys_days{std::chrono::days{days_1970_to_2000 + gps_day(gps_s)}}};
  return std::to_string(static_cast<int>(ymd.year())) + "-" + two(static_cast<int>(static_cast<unsigned>(ymd.month()))) + "-" +
         two(static_cast<int>(static_cast<unsigned>(ymd.day())));
}

std::string gps_iso(long gps_s) {
  const long in_day = gps_s + 43200 - 86400 * gps_day(gps_s);
  return gps_date(gps_s) + "T" + two(static_cast<int>(in_day / 3600)) + ":" + two(static_cast<int>(in_day / 60 % 60)) + ":" +
         two(static_cast<int>(in_day % 60)) + ".00";
}

std::string file_text(const Product& p, const std::vector<long>& gps_s, std::size_t first, std::size_t last,
                      const std::function<std::string(std::size_t)>& record, const std::string& source) {
  GRACELOOP_REQUIRE(first < last && last <= gps_s.size(), "a Level-1B file needs records");
  std::string text = header(p, last - first, gps_s[first], gps_s[last - 1], source);
  for (std::size_t i = first; i < last; ++i) text += std::to_string(gps_s[i]) + " " + record(i) + "\n";
  return text;
}

std::vector<std::filesystem::path> write_days(const std::filesystem::path& dir, const Product& p, const std::vector<long>& gps_s,
                                              const std::function<std::string(std::size_t)>& record, const std::string& source) {
  std::vector<std::filesystem::path> files;
  for (std::size_t first = 0; first < gps_s.size();) {
    const long day = gps_day(gps_s[first]);
    std::size_t last = first;
    while (last < gps_s.size() && gps_day(gps_s[last]) == day) ++last;
    const auto path = dir / (p.name + "_" + gps_date(gps_s[first]) + "_" + p.satellite + "_04.txt");
    write_text_file(path, file_text(p, gps_s, first, last, record, source));
    files.push_back(path);
    first = last;
  }
  return files;
}

}  // namespace graceloop::io::l1b
