#include "frames/eop.hpp"

#include <erfa.h>
#include <erfam.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <mutex>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/lagrange.hpp"

namespace graceloop::frames {

namespace {

constexpr double arcsec = ERFA_DAS2R;  // radians per arcsecond
constexpr double mas = ERFA_DAS2R * 1e-3;

/// Field of a fixed-width line (1-based first column, width); empty if blank.
std::string field(const std::string& line, std::size_t col, std::size_t width) {
  if (line.size() < col) return {};
  std::string f = line.substr(col - 1, width);
  auto a = f.find_first_not_of(' ');
  if (a == std::string::npos) return {};
  auto b = f.find_last_not_of(" \r");
  return f.substr(a, b - a + 1);
}

double number(const std::string& text, const std::filesystem::path& file, int line, const char* what) {
  double v = 0;
  std::string t = text;
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size() || !std::isfinite(v))
    throw InputError({file.string(), line}, std::string(what) + ": '" + text + "' is not a number");
  return v;
}

/// Physical bounds of the values read (a corrupted file is refused, not used): UTC is kept
/// within 0.9 s of UT1 (ITU-R TF.460-6), polar motion stays below 1 arcsec (it has not
/// exceeded 0.6 arcsec since 1900), LOD excess within 10 ms, celestial pole offsets w.r.t.
/// IAU 2006/2000A within 100 mas.
void check_range(const std::filesystem::path& file, int line, const EopValues& v, double ut1_utc_s) {
  auto bad = [&](const char* what, double value, const char* limit) {
    throw InputError({file.string(), line}, std::string(what) + " = " + std::to_string(value) + " is outside " + limit +
                                                " (corrupted EOP file?)");
  };
  if (std::abs(ut1_utc_s) > 1.0) bad("UT1-UTC [s]", ut1_utc_s, "-1..1 s (UTC stays within 0.9 s of UT1)");
  if (std::abs(v.xp_rad) > arcsec) bad("PM-x [arcsec]", v.xp_rad / arcsec, "-1..1 arcsec");
  if (std::abs(v.yp_rad) > arcsec) bad("PM-y [arcsec]", v.yp_rad / arcsec, "-1..1 arcsec");
  if (std::abs(v.lod_s) > 0.01) bad("LOD [ms]", v.lod_s * 1e3, "-10..10 ms");
  if (std::abs(v.dx_rad) > 100 * mas) bad("dX [mas]", v.dx_rad / mas, "-100..100 mas");
  if (std::abs(v.dy_rad) > 100 * mas) bad("dY [mas]", v.dy_rad / mas, "-100..100 mas");
}

}  // namespace

EopSeries EopSeries::read_finals2000a(const std::filesystem::path& file, Bulletin bulletin, OutsideSpan outside) {
  require_regular_input(file, "an IERS finals2000A EOP file", input_limit::eop);
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot open the EOP file");
  EopSeries s;
  s.source_ = file;
  s.outside_ = outside;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::string mjd_text = field(line, 8, 8);
    if (mjd_text.empty()) continue;
    if (field(line, 17, 1).empty() || field(line, 59, 10).empty()) break;  // end of data (no predictions left)
    Node node;
    node.mjd = number(mjd_text, file, n, "MJD (columns 8-15)");
    bool use_b = bulletin == Bulletin::B && !field(line, 135, 10).empty();
    EopValues& v = node.v;
    v.xp_rad = number(field(line, use_b ? 135 : 19, use_b ? 10 : 9), file, n, "PM-x") * arcsec;
    v.yp_rad = number(field(line, use_b ? 145 : 38, use_b ? 10 : 9), file, n, "PM-y") * arcsec;
    double ut1_utc = number(field(line, use_b ? 155 : 59, use_b ? 11 : 10), file, n, "UT1-UTC");
    std::string lod = field(line, 80, 7);
    v.lod_s = lod.empty() ? 0.0 : number(lod, file, n, "LOD (columns 80-86)") * 1e-3;
    std::string dx = field(line, use_b ? 166 : 98, use_b ? 10 : 9), dy = field(line, use_b ? 176 : 117, use_b ? 10 : 9);
    v.dx_rad = dx.empty() ? 0.0 : number(dx, file, n, "dX") * mas;
    v.dy_rad = dy.empty() ? 0.0 : number(dy, file, n, "dY") * mas;
    check_range(file, n, v, ut1_utc);
    // UT1-TAI is continuous across leap seconds; TAI-UTC at 0h UTC of this day.
    int y = 0, mo = 0, d = 0;
    double fd = 0, dat = 0;
    eraJd2cal(2400000.5, node.mjd, &y, &mo, &d, &fd);
    if (eraDat(y, mo, d, 0.0, &dat) < 0) throw InputError({file.string(), n}, "no TAI-UTC for this date");
    v.ut1_minus_utc_s = ut1_utc - dat;
    if (!s.nodes_.empty() && node.mjd != s.nodes_.back().mjd + 1.0)
      throw InputError({file.string(), n}, "MJD " + mjd_text + " does not follow the previous line's day");
    s.nodes_.push_back(node);
  }
  if (s.nodes_.size() < 4) throw InputError({file.string()}, "fewer than 4 days of EOP");
  return s;
}

EopSeries EopSeries::zero() {
  EopSeries s;
  s.zero_ = true;
  return s;
}

double EopSeries::first_mjd() const { return nodes_.empty() ? -1e9 : nodes_.front().mjd; }
double EopSeries::last_mjd() const { return nodes_.empty() ? 1e9 : nodes_.back().mjd; }

bool EopSeries::covers(const time::TimeUTC& t) const {
  if (zero_) return true;
  double m = t.mjd();
  return m >= nodes_[1].mjd && m <= nodes_[nodes_.size() - 2].mjd;
}

EopSeries::Days EopSeries::days_needed(const time::TimeUTC& first, const time::TimeUTC& last) {
  return {std::floor(first.mjd()) - 1.0, std::ceil(last.mjd()) + 1.0};
}

EopValues EopSeries::at(const time::TimeUTC& t) const {
  if (zero_) return {};
  double m = t.mjd();
  if (!covers(t)) {
    std::string msg = "EOP file " + source_.string() + " covers MJD " + std::to_string(nodes_[1].mjd) + " to " +
                      std::to_string(nodes_[nodes_.size() - 2].mjd) + " (with interpolation margins), not " +
                      time::iso(t);
    if (outside_ == OutsideSpan::error) throw InputError({source_.string()}, msg);
    std::call_once(*warn_once_, [&] { spdlog::warn("{}: using zero EOP as configured", msg); });
    return {};
  }
  // 4-point Lagrange on nodes i-1, i, i+1, i+2 around the interval [i, i+1].
  std::size_t i = static_cast<std::size_t>(m - nodes_.front().mjd);
  i = std::clamp<std::size_t>(i, 1, nodes_.size() - 3);
  const auto w = lagrange_weights<4>(m - nodes_[i - 1].mjd);  // nodes i-1 .. i+2, x in [1, 2)
  EopValues v{};
  for (int a = 0; a < 4; ++a) {
    const EopValues& nv = nodes_[i - 1 + static_cast<std::size_t>(a)].v;
    const double wa = w[static_cast<std::size_t>(a)];
    v.xp_rad += wa * nv.xp_rad;
    v.yp_rad += wa * nv.yp_rad;
    v.ut1_minus_utc_s += wa * nv.ut1_minus_utc_s;
    v.lod_s += wa * nv.lod_s;
    v.dx_rad += wa * nv.dx_rad;
    v.dy_rad += wa * nv.dy_rad;
  }
  v.ut1_minus_utc_s += time::tai_minus_utc_s(t);  // back from UT1-TAI
  return v;
}

}  // namespace graceloop::frames
