#include "time/leap_seconds.hpp"

#include <fstream>
#include <regex>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace graceloop::time {

std::vector<LeapStep> read_tai_utc(const std::filesystem::path& file) {
  require_regular_input(file, "a USNO tai-utc.dat leap-second file", input_limit::leap_seconds);
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot open the leap-second file");
  static const std::regex re(
      R"(=JD\s+([0-9.]+)\s+TAI-UTC=\s*([-0-9.]+)\s+S\s+\+\s+\(MJD\s+-\s+([-0-9.]+)\)\s+X\s+([-0-9.]+)\s*S)");
  std::vector<LeapStep> steps;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::smatch m;
    if (!std::regex_search(line, m, re))
      throw InputError({file.string(), n}, "not a tai-utc.dat line ('=JD ... TAI-UTC= ... S + (MJD - ...) X ... S')");
    steps.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])});
  }
  if (steps.empty()) throw InputError({file.string()}, "no leap-second lines");
  return steps;
}

double tai_minus_utc_s(const std::vector<LeapStep>& table, double jd_utc) {
  GRACELOOP_REQUIRE(!table.empty() && jd_utc >= table.front().jd_utc, "date before the first TAI-UTC step");
  const LeapStep* s = &table.front();
  for (const auto& step : table)
    if (step.jd_utc <= jd_utc) s = &step;
  double mjd = jd_utc - 2400000.5;
  return s->offset_s + (mjd - s->mjd_ref) * s->rate_s_per_day;
}

}  // namespace graceloop::time
