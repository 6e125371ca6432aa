// NRLMSISE-00 in double precision, from the model's formulation:
//   Picone et al. 2002 (JGR 107(A12) 1468) for the NRLMSISE-00 changes (anomalous oxygen,
//   O2 and O departures from diffusive equilibrium, F10.7 dependence of O),
//   Hedin 1987 (JGR 92(A5) 4649, MSIS-86; Appendix: equations A1-A24) for the thermosphere
//   (Bates temperature profile, diffusive/mixed densities, turbopause and chemistry
//   corrections, the expansion G(L) in spherical harmonics, the Ap functions eq. A24),
//   Hedin 1991 (JGR 96(A2) 1159, MSISE-90) for the lower atmosphere (temperature nodes joined
//   by cubic splines in geopotential height, density by integrating the inverse temperature).
// Index conventions (P(i), PLG(n,m), PDM(i,j), PDL(i,j), 1-based) follow the coefficient
// tables of the official NRL release so that the tables in the data file can be used as
// they are; the numerical constants (degree-to-radian 1.74533e-2, day-to-radian 1.72142e-2,
// R = 831.4, amu 1.66e-24 g, the 50-cap of the exponentials) are the model's own, kept to
// reproduce it.
#include "atmosphere/nrlmsise00.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/datadir.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"

namespace graceloop::atmosphere {

// ---------------------------------------------------------------------------------------
// Coefficients
// ---------------------------------------------------------------------------------------

struct Nrlmsise00::Coefficients {
  std::array<double, 150> pt{};                   ///< Tinf expansion (PT1..PT3)
  std::array<std::array<double, 150>, 9> pd{};    ///< He, O, N2, TLB, O2, Ar, H, N, hot O
  std::array<double, 150> ps{};                   ///< S (temperature gradient) expansion
  std::array<std::array<double, 25>, 2> pdl{};    ///< turbopause/chemistry parameters
  std::array<std::array<double, 100>, 4> ptl{};   ///< lower-thermosphere temperature nodes
  std::array<std::array<double, 100>, 10> pma{};  ///< middle/lower atmosphere nodes
  std::array<double, 10> ptm{};                   ///< global temperature parameters
  std::array<std::array<double, 10>, 8> pdm{};    ///< global density parameters per species
  std::array<double, 10> pavgm{};                 ///< average lower-atmosphere temperatures
};

namespace {

using Coeffs = Nrlmsise00::Coefficients;

/// One table of the file: its numbers and the line of its header.
struct Table {
  std::vector<double> values;
  int line = 0;
};

/// The tables of BLOCK DATA GTD7BK in order, with their sizes.
std::vector<std::pair<std::string, int>> expected_tables() {
  std::vector<std::pair<std::string, int>> t;
  for (const char* prefix : {"PT", "PA", "PB", "PC", "PD", "PE", "PF", "PG", "PH", "PI", "PJ"})
    for (int k = 1; k <= 3; ++k) t.emplace_back(std::string(prefix) + std::to_string(k), 50);
  t.emplace_back("PK1", 50);
  t.emplace_back("PTM", 10);
  t.emplace_back("PDM", 80);
  for (const char* prefix : {"PL", "PM", "PN", "PO", "PP", "PQ", "PR", "PS", "PU", "PV", "PW", "PX", "PY", "PZ", "PAA"})
    for (int k = 1; k <= 2; ++k) t.emplace_back(std::string(prefix) + std::to_string(k), 50);
  t.emplace_back("PAVGM", 10);
  return t;
}

std::map<std::string, Table> read_tables(const std::filesystem::path& file) {
  require_regular_input(file, "the NRLMSISE-00 coefficient file", input_limit::msis_coefficients);
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot open the NRLMSISE-00 coefficient file");
  std::map<std::string, Table> tables;
  std::map<std::string, int> sizes;
  for (const auto& [name, n] : expected_tables()) sizes[name] = n;
  std::string line, current;
  int expected = 0, lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word.empty()) continue;
    if (std::isalpha(static_cast<unsigned char>(word[0]))) {
      if (!current.empty() && static_cast<int>(tables[current].values.size()) != expected)
        throw InputError({file.string(), tables[current].line},
                         "table " + current + " has " + std::to_string(tables[current].values.size()) +
                             " numbers, expected " + std::to_string(expected));
      int count = -1;
      words >> count;
      if (!sizes.count(word))
        throw InputError({file.string(), lineno}, "unknown table '" + word + "' (expected NRLMSISE-00 DATA tables PT1..PAVGM)");
      if (count != sizes[word])
        throw InputError({file.string(), lineno}, "table " + word + " announces " + std::to_string(count) +
                                                      " numbers, expected " + std::to_string(sizes[word]));
      if (tables.count(word)) throw InputError({file.string(), lineno}, "table " + word + " appears twice");
      current = word;
      expected = count;
      tables[current].line = lineno;
      continue;
    }
    if (current.empty()) throw InputError({file.string(), lineno}, "numbers before the first table header");
    do {
      double v = 0;
      auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
      if (ec != std::errc() || ptr != word.data() + word.size() || !std::isfinite(v))
        throw InputError({file.string(), lineno}, "table " + current + ": '" + word + "' is not a number");
      if (static_cast<int>(tables[current].values.size()) == expected)
        throw InputError({file.string(), lineno}, "table " + current + " has more than " + std::to_string(expected) + " numbers");
      tables[current].values.push_back(v);
    } while (words >> word);
  }
  if (!current.empty() && static_cast<int>(tables[current].values.size()) != expected)
    throw InputError({file.string(), tables[current].line},
                     "table " + current + " has " + std::to_string(tables[current].values.size()) +
                         " numbers, expected " + std::to_string(expected) + " (file ends early)");
  for (const auto& [name, n] : expected_tables())
    if (!tables.count(name)) throw InputError({file.string()}, "table " + name + " is missing");
  return tables;
}

/// Copies tables end to end into an array (the Fortran COMMON layout).
template <std::size_t N>
void fill(std::array<double, N>& dst, const std::map<std::string, Table>& t, std::initializer_list<std::string> names) {
  std::size_t k = 0;
  for (const auto& name : names)
    for (double v : t.at(name).values) dst.at(k++) = v;
  GRACELOOP_REQUIRE(k == N, "table layout");
}

// ---------------------------------------------------------------------------------------
// Model constants (the values of the NRL source, kept to reproduce the model)
// ---------------------------------------------------------------------------------------
constexpr double kDgtr = 1.74533e-2;  // degrees to radians
constexpr double kDr = 1.72142e-2;    // day of year to radians (2 pi / 365)
constexpr double kHr = 0.2618;        // hours to radians
constexpr double kSr = 7.2722e-5;     // seconds to radians
constexpr double kRgas = 831.4;       // gas constant, [g/mol cm^2/s^2/K] scaled so that heights are in km
constexpr double kAmuG = 1.66e-24;    // atomic mass unit [g] as used by the model
// Species order of the density tables PD(.,j) and PDM(.,j).
enum Pd { kHe = 0, kO = 1, kN2 = 2, kTlb = 3, kO2 = 4, kAr = 5, kH = 6, kN = 7, kHotO = 8 };
enum Pdm { mHe = 0, mO = 1, mN2 = 2, mO2 = 3, mAr = 4, mH = 5, mN = 6, mHotO = 7 };
// Thermal diffusion coefficients alpha (Hedin 1987 eq. A12; ALPHA in the source).
constexpr double kAlphaHe = -0.38, kAlphaO = 0.0, kAlphaN2 = 0.0, kAlphaO2 = 0.0, kAlphaAr = 0.17, kAlphaH = -0.38,
                 kAlphaN = 0.0, kAlphaHotO = 0.0;
// Altitudes above which the mixing and chemistry corrections are skipped [km]
// (ALTL in the source: He, O, N2, O2, Ar, -, H, N).
constexpr double kAltlHe = 200, kAltlO = 300, kAltlN2 = 160, kAltlO2 = 250, kAltlAr = 240, kAltlH = 320, kAltlN = 450;
constexpr double kZmix = 62.5;  // full mixing below [km]
constexpr double kZn2[4] = {72.5, 55.0, 45.0, 32.5};            // stratosphere/mesosphere nodes [km]
constexpr double kZn3[5] = {32.5, 20.0, 15.0, 10.0, 0.0};       // troposphere/stratosphere nodes [km]

/// 1-based view of a parameter set, P(i) as in the model's tables.
struct P {
  const double* p;
  double operator()(int i) const { return p[i - 1]; }
};

/// Gravity and effective radius at a latitude (GLATF; Hedin 1987 eq. A1 context).
struct Gravity {
  double gsurf_cm_s2;  ///< surface gravity [cm/s^2]
  double re_km;        ///< effective Earth radius [km]
};
Gravity gravity_at(double lat_deg) {
  const double c2 = std::cos(2.0 * kDgtr * lat_deg);
  const double g = 980.616 * (1.0 - 0.0026373 * c2);
  return {g, 2.0 * g / (3.085462e-6 + 2.27e-9 * c2) * 1.0e-5};
}

/// Everything that depends on the inputs only, computed once per evaluation.
struct Ctx {
  const Nrlmsise00Switches& s;
  const Nrlmsise00Input& in;
  double day = 0;
  double plg[10][5] = {};  // associated Legendre functions PLG(n,m) of sin(lat)
  double stloc = 0, ctloc = 0, s2tloc = 0, c2tloc = 0, s3tloc = 0, c3tloc = 0;
  double df = 0, dfa = 0, apd = 0;
  double coslon = 0, sinlon = 0;
  Gravity g{};

  Ctx(const Nrlmsise00Input& input, const Nrlmsise00Switches& sw) : s(sw), in(input) {
    day = input.day_of_year;
    legendre(input.lat_deg);
    if (!(s.sw(7) == 0 && s.sw(8) == 0 && s.sw(14) == 0)) {
      const double t = kHr * input.lst_h;
      stloc = std::sin(t), ctloc = std::cos(t);
      s2tloc = std::sin(2 * t), c2tloc = std::cos(2 * t);
      s3tloc = std::sin(3 * t), c3tloc = std::cos(3 * t);
    }
    df = input.f107_sfu - input.f107a_sfu;
    dfa = input.f107a_sfu - 150.0;
    apd = input.ap[0] - 4.0;
    coslon = std::cos(kDgtr * input.lon_deg);
    sinlon = std::sin(kDgtr * input.lon_deg);
    g = gravity_at(s.sw(2) == 0 ? 45.0 : input.lat_deg);
  }
  double sw(int i) const { return s.sw(i); }
  double swc(int i) const { return s.swc(i); }

  /// Legendre functions up to the degrees the model uses (explicit forms and recursions).
  void legendre(double lat_deg) {
    const double c = std::sin(lat_deg * kDgtr), st = std::cos(lat_deg * kDgtr);
    const double c2 = c * c, c4 = c2 * c2, s2 = st * st;
    plg[2][1] = c;
    plg[3][1] = 0.5 * (3.0 * c2 - 1.0);
    plg[4][1] = 0.5 * (5.0 * c * c2 - 3.0 * c);
    plg[5][1] = (35.0 * c4 - 30.0 * c2 + 3.0) / 8.0;
    plg[6][1] = (63.0 * c2 * c2 * c - 70.0 * c2 * c + 15.0 * c) / 8.0;
    plg[7][1] = (11.0 * c * plg[6][1] - 5.0 * plg[5][1]) / 6.0;
    plg[2][2] = st;
    plg[3][2] = 3.0 * c * st;
    plg[4][2] = 1.5 * (5.0 * c2 - 1.0) * st;
    plg[5][2] = 2.5 * (7.0 * c2 * c - 3.0 * c) * st;
    plg[6][2] = 1.875 * (21.0 * c4 - 14.0 * c2 + 1.0) * st;
    plg[7][2] = (11.0 * c * plg[6][2] - 6.0 * plg[5][2]) / 5.0;
    plg[3][3] = 3.0 * s2;
    plg[4][3] = 15.0 * s2 * c;
    plg[5][3] = 7.5 * (7.0 * c2 - 1.0) * s2;
    plg[6][3] = 3.0 * c * plg[5][3] - 2.0 * plg[4][3];
    plg[7][3] = (11.0 * c * plg[6][3] - 7.0 * plg[5][3]) / 4.0;
    plg[8][3] = (13.0 * c * plg[7][3] - 8.0 * plg[6][3]) / 5.0;
    plg[4][4] = 15.0 * s2 * st;
    plg[5][4] = 105.0 * s2 * st * c;
    plg[6][4] = (9.0 * c * plg[5][4] - 7.0 * plg[4][4]) / 2.0;
    plg[7][4] = (11.0 * c * plg[6][4] - 8.0 * plg[5][4]) / 3.0;
  }
};

/// The magnetic-activity functions of one parameter set: daily (APDF) and 3-hour (APT).
struct Magnetic {
  double apdf = 0;  ///< function of the daily Ap
  double apt = 0;   ///< function of the Ap history (only when P(52) != 0)
};

/// Hedin 1987 eq. A24: g0(a) and the weighted sum over the Ap history, exponential decay
/// exp1 per 3-hour interval; daily form with the saturation parameters P(44), P(45).
Magnetic magnetic(const Ctx& c, P p) {
  Magnetic m;
  if (!c.s.ap_history()) {
    const double p44 = p(44) < 0 ? 1.0e-5 : p(44);
    m.apdf = c.apd + (p(45) - 1.0) * (c.apd + (std::exp(-p44 * c.apd) - 1.0) / p44);
    return m;
  }
  if (p(52) == 0) return m;
  double ex = std::exp(-10800.0 * std::abs(p(52)) / (1.0 + p(139) * (45.0 - std::abs(c.in.lat_deg))));
  ex = std::min(ex, 0.99999);
  const double p25 = std::max(p(25), 1.0e-4);
  auto g0 = [&](double a) { return a - 4.0 + (p(26) - 1.0) * (a - 4.0 + (std::exp(-std::abs(p25) * (a - 4.0)) - 1.0) / std::abs(p25)); };
  const double ex2 = ex * ex, ex3 = ex2 * ex, ex4 = ex2 * ex2, ex8 = ex4 * ex4, ex12 = ex8 * ex4;
  const double sumex = 1.0 + (1.0 - std::pow(ex, 19.0)) / (1.0 - ex) * std::sqrt(ex);
  const auto& ap = c.in.ap;
  m.apt = (g0(ap[1]) + (g0(ap[2]) * ex + g0(ap[3]) * ex2 + g0(ap[4]) * ex3 +
                        (g0(ap[5]) * ex4 + g0(ap[6]) * ex12) * (1.0 - ex8) / (1.0 - ex))) /
          sumex;
  return m;
}

/// G(L) of the upper thermosphere (GLOBE7; Hedin 1987 eq. A22 with the NRLMSISE-00 terms):
/// F10.7, time-independent, annual/semiannual, diurnal/semidiurnal/terdiurnal, magnetic,
/// longitudinal and UT terms, each multiplied by |SW(i)|, plus the constant P(31).
double globe7(const Ctx& c, P p) {
  const auto& pl = c.plg;
  const double tloc = c.in.lst_h, sec = c.in.ut_s, lon = c.in.lon_deg;
  const double cd14 = std::cos(kDr * (c.day - p(14)));
  const double cd18 = std::cos(2.0 * kDr * (c.day - p(18)));
  const double cd32 = std::cos(kDr * (c.day - p(32)));
  const double cd39 = std::cos(2.0 * kDr * (c.day - p(39)));
  const double df = c.df, dfa = c.dfa;
  double t[15] = {};
  // F10.7
  t[1] = p(20) * df * (1.0 + p(60) * dfa) + p(21) * df * df + p(22) * dfa + p(30) * dfa * dfa;
  const double f1 = 1.0 + (p(48) * dfa + p(20) * df + p(21) * df * df) * c.swc(1);
  const double f2 = 1.0 + (p(50) * dfa + p(20) * df + p(21) * df * df) * c.swc(1);
  // time independent
  t[2] = (p(2) * pl[3][1] + p(3) * pl[5][1] + p(23) * pl[7][1]) + (p(15) * pl[3][1]) * dfa * c.swc(1) + p(27) * pl[2][1];
  // symmetrical annual and semiannual, asymmetrical annual and semiannual
  t[3] = p(19) * cd32;
  t[4] = (p(16) + p(17) * pl[3][1]) * cd18;
  t[5] = f1 * (p(10) * pl[2][1] + p(11) * pl[4][1]) * cd14;
  t[6] = p(38) * pl[2][1] * cd39;
  if (c.sw(7) != 0) {  // diurnal
    const double t71 = p(12) * pl[3][2] * cd14 * c.swc(5);
    const double t72 = p(13) * pl[3][2] * cd14 * c.swc(5);
    t[7] = f2 * ((p(4) * pl[2][2] + p(5) * pl[4][2] + p(28) * pl[6][2] + t71) * c.ctloc +
                 (p(7) * pl[2][2] + p(8) * pl[4][2] + p(29) * pl[6][2] + t72) * c.stloc);
  }
  if (c.sw(8) != 0) {  // semidiurnal
    const double t81 = (p(24) * pl[4][3] + p(36) * pl[6][3]) * cd14 * c.swc(5);
    const double t82 = (p(34) * pl[4][3] + p(37) * pl[6][3]) * cd14 * c.swc(5);
    t[8] = f2 * ((p(6) * pl[3][3] + p(42) * pl[5][3] + t81) * c.c2tloc +
                 (p(9) * pl[3][3] + p(43) * pl[5][3] + t82) * c.s2tloc);
  }
  if (c.sw(14) != 0) {  // terdiurnal
    t[14] = f2 * ((p(40) * pl[4][4] + (p(94) * pl[5][4] + p(47) * pl[7][4]) * cd14 * c.swc(5)) * c.s3tloc +
                  (p(41) * pl[4][4] + (p(95) * pl[5][4] + p(49) * pl[7][4]) * cd14 * c.swc(5)) * c.c3tloc);
  }
  // magnetic activity: daily Ap, or the Ap history (switch 9 = -1)
  const Magnetic m = magnetic(c, p);
  const bool history = c.s.ap_history();
  if (!history && c.sw(9) != 0) {
    t[9] = m.apdf * (p(33) + p(46) * pl[3][1] + p(35) * pl[5][1] +
                     (p(101) * pl[2][1] + p(102) * pl[4][1] + p(103) * pl[6][1]) * cd14 * c.swc(5) +
                     (p(122) * pl[2][2] + p(123) * pl[4][2] + p(124) * pl[6][2]) * c.swc(7) * std::cos(kHr * (tloc - p(125))));
  } else if (history && p(52) != 0 && c.sw(9) != 0) {
    t[9] = m.apt * (p(51) + p(97) * pl[3][1] + p(55) * pl[5][1] +
                    (p(126) * pl[2][1] + p(127) * pl[4][1] + p(128) * pl[6][1]) * cd14 * c.swc(5) +
                    (p(129) * pl[2][2] + p(130) * pl[4][2] + p(131) * pl[6][2]) * c.swc(7) * std::cos(kHr * (tloc - p(132))));
  }
  if (c.sw(10) != 0 && lon > -1000.0) {
    if (c.sw(11) != 0) {  // longitudinal
      t[11] = (1.0 + p(81) * dfa * c.swc(1)) *
              ((p(65) * pl[3][2] + p(66) * pl[5][2] + p(67) * pl[7][2] + p(104) * pl[2][2] + p(105) * pl[4][2] +
                p(106) * pl[6][2] + c.swc(5) * (p(110) * pl[2][2] + p(111) * pl[4][2] + p(112) * pl[6][2]) * cd14) *
                   c.coslon +
               (p(91) * pl[3][2] + p(92) * pl[5][2] + p(93) * pl[7][2] + p(107) * pl[2][2] + p(108) * pl[4][2] +
                p(109) * pl[6][2] + c.swc(5) * (p(113) * pl[2][2] + p(114) * pl[4][2] + p(115) * pl[6][2]) * cd14) *
                   c.sinlon);
    }
    if (c.sw(12) != 0) {  // UT and mixed UT/longitude
      t[12] = (1.0 + p(96) * pl[2][1]) * (1.0 + p(82) * dfa * c.swc(1)) * (1.0 + p(120) * pl[2][1] * c.swc(5) * cd14) *
              ((p(69) * pl[2][1] + p(70) * pl[4][1] + p(71) * pl[6][1]) * std::cos(kSr * (sec - p(72))));
      t[12] += c.swc(11) * (p(77) * pl[4][3] + p(78) * pl[6][3] + p(79) * pl[8][3]) *
               std::cos(kSr * (sec - p(80)) + 2.0 * kDgtr * lon) * (1.0 + p(138) * dfa * c.swc(1));
    }
    if (c.sw(13) != 0) {  // UT/longitude/magnetic activity
      if (!history) {
        t[13] = m.apdf * c.swc(11) * (1.0 + p(121) * pl[2][1]) *
                    ((p(61) * pl[3][2] + p(62) * pl[5][2] + p(63) * pl[7][2]) * std::cos(kDgtr * (lon - p(64)))) +
                m.apdf * c.swc(11) * c.swc(5) * (p(116) * pl[2][2] + p(117) * pl[4][2] + p(118) * pl[6][2]) * cd14 *
                    std::cos(kDgtr * (lon - p(119))) +
                m.apdf * c.swc(12) * (p(84) * pl[2][1] + p(85) * pl[4][1] + p(86) * pl[6][1]) * std::cos(kSr * (sec - p(76)));
      } else if (p(52) != 0) {
        t[13] = m.apt * c.swc(11) * (1.0 + p(133) * pl[2][1]) *
                    ((p(53) * pl[3][2] + p(99) * pl[5][2] + p(68) * pl[7][2]) * std::cos(kDgtr * (lon - p(98)))) +
                m.apt * c.swc(11) * c.swc(5) * (p(134) * pl[2][2] + p(135) * pl[4][2] + p(136) * pl[6][2]) * cd14 *
                    std::cos(kDgtr * (lon - p(137))) +
                m.apt * c.swc(12) * (p(56) * pl[2][1] + p(57) * pl[4][1] + p(58) * pl[6][1]) * std::cos(kSr * (sec - p(59)));
      }
    }
  }
  double g = p(31);
  for (int i = 1; i <= 14; ++i) g += std::abs(c.sw(i)) * t[i];
  return g;
}

/// G(L) of the lower atmosphere (GLOB7S, MSISE-90 form). Its magnetic term uses the Ap
/// functions `m` of the parameter set evaluated last by globe7 in the original's call order.
double glob7s(const Ctx& c, P p, const Magnetic& m) {
  const auto& pl = c.plg;
  const double cd14 = std::cos(kDr * (c.day - p(14)));
  const double cd18 = std::cos(2.0 * kDr * (c.day - p(18)));
  const double cd32 = std::cos(kDr * (c.day - p(32)));
  const double cd39 = std::cos(2.0 * kDr * (c.day - p(39)));
  double t[15] = {};
  t[1] = p(22) * c.dfa;
  t[2] = p(2) * pl[3][1] + p(3) * pl[5][1] + p(23) * pl[7][1] + p(27) * pl[2][1] + p(15) * pl[4][1] + p(60) * pl[6][1];
  t[3] = (p(19) + p(48) * pl[3][1] + p(30) * pl[5][1]) * cd32;
  t[4] = (p(16) + p(17) * pl[3][1] + p(31) * pl[5][1]) * cd18;
  t[5] = (p(10) * pl[2][1] + p(11) * pl[4][1] + p(21) * pl[6][1]) * cd14;
  t[6] = p(38) * pl[2][1] * cd39;
  if (c.sw(7) != 0) {
    const double t71 = p(12) * pl[3][2] * cd14 * c.swc(5);
    const double t72 = p(13) * pl[3][2] * cd14 * c.swc(5);
    t[7] = (p(4) * pl[2][2] + p(5) * pl[4][2] + t71) * c.ctloc + (p(7) * pl[2][2] + p(8) * pl[4][2] + t72) * c.stloc;
  }
  if (c.sw(8) != 0) {
    const double t81 = (p(24) * pl[4][3] + p(36) * pl[6][3]) * cd14 * c.swc(5);
    const double t82 = (p(34) * pl[4][3] + p(37) * pl[6][3]) * cd14 * c.swc(5);
    t[8] = (p(6) * pl[3][3] + p(42) * pl[5][3] + t81) * c.c2tloc + (p(9) * pl[3][3] + p(43) * pl[5][3] + t82) * c.s2tloc;
  }
  if (c.sw(14) != 0) t[14] = p(40) * pl[4][4] * c.s3tloc + p(41) * pl[4][4] * c.c3tloc;
  // Magnetic activity (GLOB7S of the official NRL source, version of 10/26/99): daily Ap
  // APDF (P(33) + P(46) P2 SWC(2)); Ap history P(51) APT + P(97) P2 APT SWC(2). The daily
  // term has its own coefficients P(33), P(46), not the history ones P(51), P(97); with
  // Ap = 4 (APDF = 0) the difference is invisible.
  if (c.sw(9) == 1) t[9] = m.apdf * (p(33) + p(46) * pl[3][1] * c.swc(2));
  if (c.sw(9) == -1) t[9] = p(51) * m.apt + p(97) * pl[3][1] * m.apt * c.swc(2);
  if (c.sw(10) != 0 && c.sw(11) != 0 && c.in.lon_deg > -1000.0) {
    t[11] = (1.0 + pl[2][1] * (p(81) * c.swc(5) * std::cos(kDr * (c.day - p(82))) +
                               p(86) * c.swc(6) * std::cos(2.0 * kDr * (c.day - p(87)))) +
             p(84) * c.swc(3) * std::cos(kDr * (c.day - p(85))) + p(88) * c.swc(4) * std::cos(2.0 * kDr * (c.day - p(89)))) *
            ((p(65) * pl[3][2] + p(66) * pl[5][2] + p(67) * pl[7][2] + p(75) * pl[2][2] + p(76) * pl[4][2] + p(77) * pl[6][2]) *
                 c.coslon +
             (p(91) * pl[3][2] + p(92) * pl[5][2] + p(93) * pl[7][2] + p(78) * pl[2][2] + p(79) * pl[4][2] + p(80) * pl[6][2]) *
                 c.sinlon);
  }
  double g = 0;
  for (int i = 1; i <= 14; ++i) g += std::abs(c.sw(i)) * t[i];
  return g;
}

// ---------------------------------------------------------------------------------------
// Cubic spline in geopotential height (clamped ends), its value and its integral
// ---------------------------------------------------------------------------------------

/// A clamped cubic spline through n <= 5 nodes (x ascending), with second derivatives.
struct Spline {
  int n = 0;
  double x[5] = {}, y[5] = {}, y2[5] = {};

  /// Nodes and end slopes yp1, ypn; second derivatives from the tridiagonal system of the
  /// continuity conditions (standard clamped spline).
  Spline(const double* xs, const double* ys, int count, double yp1, double ypn) : n(count) {
    double h[5] = {}, diag[5] = {}, upper[5] = {}, rhs[5] = {};
    for (int i = 0; i < n; ++i) x[i] = xs[i], y[i] = ys[i];
    for (int i = 0; i + 1 < n; ++i) h[i] = x[i + 1] - x[i];
    diag[0] = 2.0 * h[0];
    upper[0] = h[0];
    rhs[0] = 6.0 * ((y[1] - y[0]) / h[0] - yp1);
    for (int i = 1; i + 1 < n; ++i) {
      diag[i] = 2.0 * (h[i - 1] + h[i]);
      upper[i] = h[i];
      rhs[i] = 6.0 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
    }
    diag[n - 1] = 2.0 * h[n - 2];
    rhs[n - 1] = 6.0 * (ypn - (y[n - 1] - y[n - 2]) / h[n - 2]);
    // forward elimination (sub-diagonal element of row i is h[i-1])
    for (int i = 1; i < n; ++i) {
      const double f = h[i - 1] / diag[i - 1];
      diag[i] -= f * upper[i - 1];
      rhs[i] -= f * rhs[i - 1];
    }
    y2[n - 1] = rhs[n - 1] / diag[n - 1];
    for (int i = n - 2; i >= 0; --i) y2[i] = (rhs[i] - upper[i] * y2[i + 1]) / diag[i];
  }

  /// Value at xv (the end intervals extend beyond the nodes).
  double value(double xv) const {
    int lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const int k = (hi + lo) / 2;
      if (x[k] > xv) hi = k; else lo = k;
    }
    const double hh = x[hi] - x[lo];
    const double a = (x[hi] - xv) / hh, b = (xv - x[lo]) / hh;
    return a * y[lo] + b * y[hi] + ((a * a * a - a) * y2[lo] + (b * b * b - b) * y2[hi]) * hh * hh / 6.0;
  }

  /// Integral from x[0] to xv: the exact integral of the cubic on each interval.
  double integral(double xv) const {
    double sum = 0;
    for (int lo = 0, hi = 1; xv > x[lo] && hi < n; ++lo, ++hi) {
      const double xx = hi < n - 1 ? std::min(xv, x[hi]) : xv;
      const double hh = x[hi] - x[lo];
      const double a = (x[hi] - xx) / hh, b = (xx - x[lo]) / hh;
      const double a2 = a * a, b2 = b * b;
      sum += ((1.0 - a2) * y[lo] / 2.0 + b2 * y[hi] / 2.0 +
              ((-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * y2[lo] + (b2 * b2 / 4.0 - b2 / 2.0) * y2[hi]) * hh * hh / 6.0) *
             hh;
    }
    return sum;
  }
};

/// Geopotential height difference between z and zl [km] (Hedin 1987 eq. A4).
double zeta(double z, double zl, double re) { return (z - zl) * (re + zl) / (re + z); }

/// Lower-thermosphere temperature nodes: ZN1(1..5) and TN1(2..5), TGN1(2).
struct ThermoNodes {
  double zn[5] = {};
  double tn[5] = {};  // tn[0] is replaced by the Bates temperature at zn[0]
  double tgn_bottom = 0;
};

/// Temperature and density result of one profile evaluation.
struct Profile {
  double density = 0;  ///< density at the altitude (units of dlb)
  double t_k = 0;      ///< temperature at the altitude [K]
};

/// Temperature and density profile of the thermosphere (DENSU): Bates profile above zn[0]
/// (Hedin 1987 eqs. A3-A5), spline of 1/T in geopotential height from zn[0] down to zn[4]
/// (Hedin 1991), density by the hydrostatic integral with thermal diffusion alpha.
/// xm = 0 gives only the temperature.
Profile densu(const Gravity& g, double alt, double dlb, double tinf, double tlb, double xm, double alpha, double zlb,
              double s2, const ThermoNodes& nodes) {
  const double re = g.re_km;
  const double za = nodes.zn[0];
  const double zg2 = zeta(std::max(alt, za), zlb, re);
  const double tt = tinf - (tinf - tlb) * std::exp(-s2 * zg2);  // Bates temperature
  Profile r{tt, tt};
  double t1 = tt, x = 0, zgdif = 0;
  std::optional<Spline> sp;
  if (alt < za) {
    const double dta = (tinf - tt) * s2 * std::pow((re + zlb) / (re + za), 2);  // gradient at za
    double tn[5];
    for (int k = 0; k < 5; ++k) tn[k] = nodes.tn[k];
    tn[0] = tt;
    const double z = std::max(alt, nodes.zn[4]);
    const double z1 = nodes.zn[0], z2 = nodes.zn[4];
    const double t2 = tn[4];
    zgdif = zeta(z2, z1, re);
    double xs[5], ys[5];
    for (int k = 0; k < 5; ++k) xs[k] = zeta(nodes.zn[k], z1, re) / zgdif, ys[k] = 1.0 / tn[k];
    const double yd1 = -dta / (t1 * t1) * zgdif;
    const double yd2 = -nodes.tgn_bottom / (t2 * t2) * zgdif * std::pow((re + z2) / (re + z1), 2);
    sp.emplace(xs, ys, 5, yd1, yd2);
    x = zeta(z, z1, re) / zgdif;
    r.t_k = 1.0 / sp->value(x);
    r.density = r.t_k;
  }
  if (xm == 0) return r;
  // density above za (Hedin 1987 eq. A5/A11)
  const double glb = g.gsurf_cm_s2 / std::pow(1.0 + zlb / re, 2);
  const double gamma = xm * glb / (s2 * kRgas * tinf);
  double expl = std::exp(-s2 * gamma * zg2);
  if (expl > 50.0 || tt <= 0) expl = 50.0;
  r.density = dlb * std::pow(tlb / tt, 1.0 + alpha + gamma) * expl;
  if (alt >= za) return r;
  // density below za: integral of 1/T over the spline
  const double glb1 = g.gsurf_cm_s2 / std::pow(1.0 + nodes.zn[0] / re, 2);
  const double gamm = xm * glb1 * zgdif / kRgas;
  double e = gamm * sp->integral(x);
  if (e > 50.0 || r.t_k <= 0) e = 50.0;
  r.density *= std::pow(t1 / r.t_k, 1.0 + alpha) * std::exp(-e);
  return r;
}

/// Lower-atmosphere nodes: ZN2/TN2/TGN2 (72.5..32.5 km) and ZN3/TN3/TGN3 (32.5..0 km).
struct LowerNodes {
  double tn2[4] = {}, tgn2[2] = {};
  double tn3[5] = {}, tgn3[2] = {};
};

/// One spline layer of the lower atmosphere (part of DENSM, Hedin 1991): temperature at z and
/// the factor (T1/Tz) exp(-integral) that multiplies the density at the layer top.
Profile lower_layer(const Gravity& g, double z, double xm, const double* zn, const double* tn, const double* tgn, int n) {
  const double re = g.re_km;
  const double z1 = zn[0], z2 = zn[n - 1], t1 = tn[0], t2 = tn[n - 1];
  const double zgdif = zeta(z2, z1, re);
  double xs[5], ys[5];
  for (int k = 0; k < n; ++k) xs[k] = zeta(zn[k], z1, re) / zgdif, ys[k] = 1.0 / tn[k];
  const double yd1 = -tgn[0] / (t1 * t1) * zgdif;
  const double yd2 = -tgn[1] / (t2 * t2) * zgdif * std::pow((re + z2) / (re + z1), 2);
  const Spline sp(xs, ys, n, yd1, yd2);
  const double x = zeta(z, z1, re) / zgdif;
  Profile r;
  r.t_k = 1.0 / sp.value(x);
  const double glb = g.gsurf_cm_s2 / std::pow(1.0 + z1 / re, 2);
  const double gamm = xm * glb * zgdif / kRgas;
  const double e = std::min(gamm * sp.integral(x), 50.0);
  r.density = (t1 / r.t_k) * std::exp(-e);
  return r;
}

/// Density and temperature below 72.5 km (DENSM) from the density d0 at 72.5 km.
Profile densm(const Gravity& g, double alt, double d0, double xm, const LowerNodes& ln) {
  const double zn2[4] = {kZn2[0], kZn2[1], kZn2[2], kZn2[3]};
  const Profile upper = lower_layer(g, std::max(alt, kZn2[3]), xm, zn2, ln.tn2, ln.tgn2, 4);
  Profile r{d0 * upper.density, upper.t_k};
  if (alt > kZn3[0]) return r;
  const Profile lower = lower_layer(g, alt, xm, kZn3, ln.tn3, ln.tgn3, 5);
  return {r.density * lower.density, lower.t_k};
}

/// Turbopause correction: combination of diffusive and fully mixed densities (DNET,
/// Hedin 1987 eq. A13).
double dnet(double dd, double dm, double zhm, double xmm, double xm) {
  const double a = zhm / (xmm - xm);
  if (!(dm > 0 && dd > 0)) {
    if (dd == 0 && dm == 0) dd = 1.0;
    if (dm == 0) return dd;
    if (dd == 0) return dm;
  }
  const double ylog = a * std::log(dm / dd);
  if (ylog < -10.0) return dd;
  if (ylog > 10.0) return dm;
  return dd * std::pow(1.0 + std::exp(ylog), 1.0 / a);
}

/// Chemistry/dissociation correction (CCOR, Hedin 1987 eq. A20): exp(r / (1 + e^((z-zh)/h1))).
double ccor(double alt, double r, double h1, double zh) {
  const double e = (alt - zh) / h1;
  if (e > 70.0) return 1.0;
  if (e < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + std::exp(e)));
}

/// Correction with two scale lengths (CCOR2, Picone et al. 2002 for O and O2).
double ccor2(double alt, double r, double h1, double zh, double h2) {
  const double e1 = (alt - zh) / h1, e2 = (alt - zh) / h2;
  if (e1 > 70.0 || e2 > 70.0) return 1.0;
  if (e1 < -70.0 && e2 < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + 0.5 * (std::exp(e1) + std::exp(e2))));
}

/// Pressure scale height [km] (SCALH).
double scale_height(const Gravity& g, double alt, double xm, double temp) {
  const double gz = g.gsurf_cm_s2 / std::pow(1.0 + alt / g.re_km, 2);
  return kRgas * temp / (gz * xm);
}

/// Densities in cgs (cm^-3, g/cm^3), indexed as the original's D(1..9) minus one.
struct Thermosphere {
  double d[9] = {};   ///< He, O, N2, O2, Ar, rho, H, N, hot O
  double tinf = 0, talt = 0;
  double dm28 = 0;    ///< fully mixed N2 density at the altitude [cm^-3]
  ThermoNodes nodes;  ///< lower-thermosphere nodes (for the lower atmosphere)
};

}  // namespace

// ---------------------------------------------------------------------------------------
// Switches
// ---------------------------------------------------------------------------------------

Nrlmsise00Switches::Nrlmsise00Switches() {
  for (int i = 1; i <= 23; ++i) value_[i] = 1, sw_[i] = 1, swc_[i] = 1;
}

Nrlmsise00Switches Nrlmsise00Switches::with(int index, int value) const {
  const std::string key = "nrlmsise00 switch " + std::to_string(index);
  if (index < 1 || index > 23)
    throw InputError({"", 0, key}, "unknown switch index " + std::to_string(index) + " (expected 1..23)");
  const bool ok = value == 0 || value == 1 || value == 2 || (index == 9 && value == -1);
  if (!ok)
    throw InputError({"", 0, key}, "unknown switch value " + std::to_string(value) +
                                       (index == 9 ? " (expected -1, 0, 1 or 2)" : " (expected 0, 1 or 2)"));
  Nrlmsise00Switches s = *this;
  s.value_[index] = value;
  s.sw_[index] = std::fmod(static_cast<double>(value), 2.0);
  s.swc_[index] = (std::abs(value) == 1 || std::abs(value) == 2) ? 1.0 : 0.0;
  return s;
}

// ---------------------------------------------------------------------------------------
// Loading
// ---------------------------------------------------------------------------------------

Nrlmsise00 Nrlmsise00::load(const std::filesystem::path& file) {
  const auto t = read_tables(file);
  auto c = std::make_shared<Coefficients>();
  fill(c->pt, t, {"PT1", "PT2", "PT3"});
  const char* species = "ABCDEFGHI";
  for (int j = 0; j < 9; ++j) {
    const std::string pre = std::string("P") + species[j];
    fill(c->pd[j], t, {pre + "1", pre + "2", pre + "3"});
  }
  fill(c->ps, t, {"PJ1", "PJ2", "PJ3"});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 25; ++i) c->pdl[j][i] = t.at("PK1").values[j * 25 + i];
  const char* ptl_names[4] = {"PL", "PM", "PN", "PO"};
  for (int j = 0; j < 4; ++j) fill(c->ptl[j], t, {std::string(ptl_names[j]) + "1", std::string(ptl_names[j]) + "2"});
  const char* pma_names[10] = {"PP", "PQ", "PR", "PS", "PU", "PV", "PW", "PX", "PY", "PZ"};
  for (int j = 0; j < 10; ++j) fill(c->pma[j], t, {std::string(pma_names[j]) + "1", std::string(pma_names[j]) + "2"});
  fill(c->ptm, t, {"PTM"});
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 10; ++i) c->pdm[j][i] = t.at("PDM").values[j * 10 + i];
  fill(c->pavgm, t, {"PAVGM"});
  // GLOB7S checks its parameter-set marker P(100) = 2 (the MSISE-90 lower-atmosphere sets).
  auto check_set = [&](const std::array<double, 100>& p, const std::string& name) {
    if (p[99] != 2.0 && p[99] != 0.0)
      throw InputError({file.string(), t.at(name).line}, "table " + name + ": P(100) = " + std::to_string(p[99]) +
                                                              ", expected 2 (lower-atmosphere parameter set)");
  };
  for (int j = 0; j < 4; ++j) check_set(c->ptl[j], std::string(ptl_names[j]) + "2");
  for (int j = 0; j < 10; ++j) check_set(c->pma[j], std::string(pma_names[j]) + "2");
  return Nrlmsise00(std::move(c));
}

Nrlmsise00 Nrlmsise00::load_default() {
  return load(default_data_dir().file("nrlmsise00/nrlmsise00_coefficients.txt"));
}

// ---------------------------------------------------------------------------------------
// Evaluation
// ---------------------------------------------------------------------------------------

namespace {

/// Temperatures of the thermosphere (first part of GTS7): exospheric temperature Tinf, lower
/// boundary temperature TLB and the Bates shape S = G0/(Tinf - TLB) (Hedin 1987 eqs. A3, A8),
/// and the lower-thermosphere spline nodes (Hedin 1991), which vary only below 300 km.
struct ThermoTemperatures {
  double tinf = 0, tlb = 0, s = 0;  ///< [K], [K], [1/km]
  ThermoNodes nodes;
};
ThermoTemperatures thermo_temperatures(const Coeffs& c, const Ctx& x, double alt) {
  const P pt{c.pt.data()}, ps{c.ps.data()}, ptlb{c.pd[kTlb].data()};
  auto ptm = [&](int i) { return c.ptm[i - 1]; };
  ThermoTemperatures r;
  ThermoNodes& n = r.nodes;
  const double za = c.pdl[1][15];  // PDL(16,2)
  const double zn1[5] = {za, 110.0, 100.0, 90.0, 72.5};
  for (int k = 0; k < 5; ++k) n.zn[k] = zn1[k];
  r.tinf = alt > za ? ptm(1) * pt(1) * (1.0 + x.sw(16) * globe7(x, pt)) : ptm(1) * pt(1);
  const double g0 = alt > zn1[4] ? ptm(4) * ps(1) * (1.0 + x.sw(19) * globe7(x, ps)) : ptm(4) * ps(1);
  r.tlb = ptm(2) * (1.0 + x.sw(17) * globe7(x, ptlb)) * ptlb(1);
  r.s = g0 / (r.tinf - r.tlb);
  // Nodes: mean times 1/(1 - G(L)); the magnetic term of GLOB7S uses the Ap functions of the
  // TLB set (the last globe7 call before them in the original).
  const P ptl1{c.ptl[0].data()}, ptl2{c.ptl[1].data()}, ptl3{c.ptl[2].data()}, ptl4{c.ptl[3].data()};
  const P pma9{c.pma[8].data()};
  const bool vary = alt < 300.0;
  const Magnetic m = vary ? magnetic(x, ptlb) : Magnetic{};
  auto g7s = [&](P p) { return vary ? glob7s(x, p, m) : 0.0; };
  n.tn[1] = ptm(7) * ptl1(1) / (1.0 - x.sw(18) * g7s(ptl1));
  n.tn[2] = ptm(3) * ptl2(1) / (1.0 - x.sw(18) * g7s(ptl2));
  n.tn[3] = ptm(8) * ptl3(1) / (1.0 - x.sw(18) * g7s(ptl3));
  n.tn[4] = ptm(5) * ptl4(1) / (1.0 - x.sw(18) * x.sw(20) * g7s(ptl4));
  n.tgn_bottom = ptm(9) * pma9(1) * (1.0 + x.sw(18) * x.sw(20) * g7s(pma9)) * n.tn[4] * n.tn[4] /
                 std::pow(ptm(5) * ptl4(1), 2);
  return r;
}

/// The thermosphere part (GTS7) at alt >= 72.5 km, in cgs. With all_species false only N2
/// (as the original below 62.5 km, where it asks GTS7 for N2 alone).
Thermosphere gts7(const Coeffs& c, const Ctx& x, double alt, bool all_species) {
  Thermosphere r;
  const P pt{c.pt.data()};
  auto pd = [&](int j) { return P{c.pd[j].data()}; };
  auto pdm = [&](int i, int j) { return c.pdm[j][i - 1]; };         // PDM(i, species j)
  auto pdl = [&](int i, int j) { return c.pdl[j - 1][i - 1]; };     // PDL(i, j)
  auto ptm = [&](int i) { return c.ptm[i - 1]; };
  const ThermoTemperatures temps = thermo_temperatures(c, x, alt);
  const double tinf = temps.tinf, tlb = temps.tlb, s = temps.s;
  r.tinf = tinf;
  r.nodes = temps.nodes;
  const ThermoNodes& n = r.nodes;
  const double zlb = ptm(6);
  const Gravity& g = x.g;
  const double z = alt;
  const double xmm = pdm(5, mN2);
  const bool mixing = x.sw(15) != 0;
  auto diffusive = [&](double dlb, double xm, double alpha) { return densu(g, z, dlb, tinf, tlb, xm, alpha, zlb, s, n); };
  auto at = [&](double zz, double dlb, double xm, double alpha) { return densu(g, zz, dlb, tinf, tlb, xm, alpha, zlb, s, n).density; };

  // N2 (Hedin 1987 eqs. A10-A13); the turbopause height varies with latitude and season.
  const double g28 = x.sw(21) * globe7(x, pd(kN2));
  const double zhf = pdl(25, 2) * (1.0 + x.sw(5) * pdl(25, 1) * std::sin(kDgtr * x.in.lat_deg) * std::cos(kDr * (x.day - pt(14))));
  const double db28 = pdm(1, mN2) * std::exp(g28) * pd(kN2)(1);
  const Profile p28 = diffusive(db28, 28.0, kAlphaN2);
  r.d[2] = p28.density;
  r.talt = p28.t_k;
  const double zh28 = pdm(3, mN2) * zhf;
  const double zhm28 = pdm(4, mN2) * pdl(6, 2);
  const double b28 = at(zh28, db28, 28.0 - xmm, kAlphaN2 - 1.0);
  // The mixed N2 density at the altitude also seeds the lower atmosphere (computed here even
  // with switch 15 off, where the original would use a value left from an earlier call).
  if ((mixing && z <= kAltlN2) || z <= kZn2[0]) r.dm28 = at(z, b28, xmm, kAlphaN2);
  if (mixing && z <= kAltlN2) r.d[2] = dnet(r.d[2], r.dm28, zhm28, xmm, 28.0);
  if (!all_species) return r;

  // A minor species: the diffusive profile from its lower-boundary density, joined below its
  // mixing height to the mixed profile (Hedin 1987, eq. A11-A13); b is the mixed profile's
  // boundary density, which the species' corrections below use.
  struct Species {
    double density;
    double b;
    bool mixed;
  };
  auto species = [&](Pdm m, Pd k, double mass, double alpha, double mixing_height) {
    const double db = pdm(1, m) * std::exp(x.sw(21) * globe7(x, pd(k))) * pd(k)(1);
    Species sp{diffusive(db, mass, alpha).density, 0.0, mixing && z <= mixing_height};
    if (sp.mixed) {
      sp.b = at(pdm(3, m), db, mass - xmm, alpha - 1.0);
      sp.density = dnet(sp.density, at(z, sp.b, xmm, 0.0), zhm28, xmm, mass);
    }
    return sp;
  };
  // He
  if (Species he = species(mHe, kHe, 4.0, kAlphaHe, kAltlHe); he.mixed)
    r.d[0] = he.density * ccor(z, std::log(b28 * pdm(2, mHe) / he.b), pdm(6, mHe) * pdl(2, 2), pdm(5, mHe) * pdl(1, 2));
  else
    r.d[0] = he.density;
  // O: departure from diffusive equilibrium with F10.7 dependence (Picone et al. 2002)
  if (Species o = species(mO, kO, 16.0, kAlphaO, kAltlO); o.mixed) {
    const double rl = pdm(2, mO) * pdl(17, 2) * (1.0 + x.sw(1) * pdl(24, 1) * (x.in.f107a_sfu - 150.0));
    o.density *= ccor2(z, rl, pdm(6, mO) * pdl(4, 2), pdm(5, mO) * pdl(3, 2), pdm(6, mO) * pdl(5, 2));
    r.d[1] = o.density * ccor(z, pdm(4, mO) * pdl(15, 2), pdm(8, mO) * pdl(14, 2), pdm(7, mO) * pdl(13, 2));  // chemistry
  } else {
    r.d[1] = o.density;
  }
  // O2: mixing ratio at ground and general departure from diffusive equilibrium
  {
    Species o2 = species(mO2, kO2, 32.0, kAlphaO2, kAltlO2);
    if (o2.mixed)
      o2.density *= ccor(z, std::log(b28 * pdm(2, mO2) / o2.b), pdm(6, mO2) * pdl(8, 2), pdm(5, mO2) * pdl(7, 2));
    if (mixing) {
      const double rc32 = pdm(4, mO2) * pdl(24, 2) * (1.0 + x.sw(1) * pdl(24, 1) * (x.in.f107a_sfu - 150.0));
      o2.density *= ccor2(z, rc32, pdm(8, mO2) * pdl(23, 2), pdm(7, mO2) * pdl(22, 2), pdm(8, mO2) * pdl(23, 1));
    }
    r.d[3] = o2.density;
  }
  // Ar
  if (Species ar = species(mAr, kAr, 40.0, kAlphaAr, kAltlAr); ar.mixed)
    r.d[4] = ar.density * ccor(z, std::log(b28 * pdm(2, mAr) / ar.b), pdm(6, mAr) * pdl(10, 2), pdm(5, mAr) * pdl(9, 2));
  else
    r.d[4] = ar.density;
  // H
  if (Species h = species(mH, kH, 1.0, kAlphaH, kAltlH); h.mixed) {
    const double rl = std::log(b28 * pdm(2, mH) * std::abs(pdl(18, 2)) / h.b);
    h.density *= ccor(z, rl, pdm(6, mH) * pdl(12, 2), pdm(5, mH) * pdl(11, 2));
    r.d[6] = h.density * ccor(z, pdm(4, mH) * pdl(21, 2), pdm(8, mH) * pdl(20, 2), pdm(7, mH) * pdl(19, 2));  // chemistry
  } else {
    r.d[6] = h.density;
  }
  // N
  if (Species nn = species(mN, kN, 14.0, kAlphaN, kAltlN); nn.mixed) {
    const double rl = std::log(b28 * pdm(2, mN) * std::abs(pdl(3, 1)) / nn.b);
    nn.density *= ccor(z, rl, pdm(6, mN) * pdl(2, 1), pdm(5, mN) * pdl(1, 1));
    r.d[7] = nn.density * ccor(z, pdm(4, mN) * pdl(6, 1), pdm(8, mN) * pdl(5, 1), pdm(7, mN) * pdl(4, 1));  // chemistry
  } else {
    r.d[7] = nn.density;
  }
  // Anomalous (hot) O (Picone et al. 2002 sec. 2.3): isothermal at THO with a scale-height
  // transition near ZMHO.
  {
    const double db16h = pdm(1, mHotO) * std::exp(x.sw(21) * globe7(x, pd(kHotO))) * pd(kHotO)(1);
    const double tho = pdm(10, mHotO) * pdl(7, 1);
    const double dd = densu(g, z, db16h, tho, tho, 16.0, kAlphaHotO, zlb, s, n).density;
    const double zsht = pdm(6, mHotO), zmho = pdm(5, mHotO);
    const double zsho = scale_height(g, zmho, 16.0, tho);
    r.d[8] = dd * std::exp(-zsht / zsho * (std::exp(-(z - zmho) / zsht) - 1.0));
  }
  r.d[5] = kAmuG * (4.0 * r.d[0] + 16.0 * r.d[1] + 28.0 * r.d[2] + 32.0 * r.d[3] + 40.0 * r.d[4] + r.d[6] + 14.0 * r.d[7]);
  return r;
}

/// GTD7 in cgs: the thermosphere at max(alt, 72.5 km), and below 72.5 km the lower
/// atmosphere profiles (Hedin 1991) with a linear transition to full mixing below 62.5 km.
Thermosphere gtd7_cgs(const Coeffs& c, const Nrlmsise00Input& in, const Nrlmsise00Switches& sw) {
  GRACELOOP_REQUIRE(std::isfinite(in.alt_km) && in.alt_km >= 0.0,
                    "NRLMSISE-00 altitude must be >= 0 km, got " + std::to_string(in.alt_km));
  GRACELOOP_REQUIRE(in.day_of_year >= 1 && in.day_of_year <= 366,
                    "day of year must be 1..366, got " + std::to_string(in.day_of_year));
  GRACELOOP_REQUIRE(std::isfinite(in.ut_s) && std::isfinite(in.lat_deg) && std::isfinite(in.lon_deg) &&
                        std::isfinite(in.lst_h) && std::isfinite(in.f107_sfu) && std::isfinite(in.f107a_sfu),
                    "NRLMSISE-00 inputs must be finite");
  for (double a : in.ap) GRACELOOP_REQUIRE(std::isfinite(a), "Ap must be finite");
  const Ctx x(in, sw);
  const double alt = in.alt_km;
  if (alt >= kZn2[0]) return gts7(c, x, alt, true);

  const Thermosphere ts = gts7(c, x, kZn2[0], alt >= kZmix);
  auto pma = [&](int j) { return P{c.pma[j - 1].data()}; };
  auto pavgm = [&](int i) { return c.pavgm[i - 1]; };
  auto pdm = [&](int i, int j) { return c.pdm[j][i - 1]; };
  // GLOB7S here uses the Ap functions left by the original's last globe7 calls in GTS7: the
  // daily function of the last species set (N2 below 62.5 km, anomalous O above) and the
  // history function of the last set with P(52) != 0 (N2 below 62.5 km, N above).
  const bool n2_only = alt < kZmix;
  Magnetic m;
  if (sw.ap_history())
    m = magnetic(x, P{c.pd[n2_only ? kN2 : kN].data()});
  else
    m = magnetic(x, P{c.pd[n2_only ? kN2 : kHotO].data()});
  LowerNodes ln;
  ln.tgn2[0] = ts.nodes.tgn_bottom;
  ln.tn2[0] = ts.nodes.tn[4];
  ln.tn2[1] = pma(1)(1) * pavgm(1) / (1.0 - x.sw(20) * glob7s(x, pma(1), m));
  ln.tn2[2] = pma(2)(1) * pavgm(2) / (1.0 - x.sw(20) * glob7s(x, pma(2), m));
  ln.tn2[3] = pma(3)(1) * pavgm(3) / (1.0 - x.sw(20) * x.sw(22) * glob7s(x, pma(3), m));
  ln.tgn2[1] = pavgm(9) * pma(10)(1) * (1.0 + x.sw(20) * x.sw(22) * glob7s(x, pma(10), m)) * ln.tn2[3] * ln.tn2[3] /
               std::pow(pma(3)(1) * pavgm(3), 2);
  ln.tn3[0] = ln.tn2[3];
  if (alt < kZn3[0]) {
    ln.tgn3[0] = ln.tgn2[1];
    ln.tn3[1] = pma(4)(1) * pavgm(4) / (1.0 - x.sw(22) * glob7s(x, pma(4), m));
    ln.tn3[2] = pma(5)(1) * pavgm(5) / (1.0 - x.sw(22) * glob7s(x, pma(5), m));
    ln.tn3[3] = pma(6)(1) * pavgm(6) / (1.0 - x.sw(22) * glob7s(x, pma(6), m));
    ln.tn3[4] = pma(7)(1) * pavgm(7) / (1.0 - x.sw(22) * glob7s(x, pma(7), m));
    ln.tgn3[1] = pma(8)(1) * pavgm(8) * (1.0 + x.sw(22) * glob7s(x, pma(8), m)) * ln.tn3[4] * ln.tn3[4] /
                 std::pow(pma(7)(1) * pavgm(7), 2);
  }
  const double dmc = alt > kZmix ? 1.0 - (kZn2[0] - alt) / (kZn2[0] - kZmix) : 0.0;
  const double xmm = pdm(5, mN2);
  const double dz28 = ts.d[2];
  Thermosphere r;
  r.tinf = ts.tinf;
  const Profile p = densm(x.g, alt, ts.dm28, xmm, ln);
  r.d[2] = p.density * (1.0 + (ts.d[2] / ts.dm28 - 1.0) * dmc);
  auto mixed = [&](double ds, int j) { return r.d[2] * pdm(2, j) * (1.0 + (ds / (dz28 * pdm(2, j)) - 1.0) * dmc); };
  r.d[0] = mixed(ts.d[0], mHe);
  r.d[3] = mixed(ts.d[3], mO2);
  r.d[4] = mixed(ts.d[4], mAr);
  r.d[5] = kAmuG * (4.0 * r.d[0] + 28.0 * r.d[2] + 32.0 * r.d[3] + 40.0 * r.d[4]);
  r.talt = p.t_k;
  return r;
}

/// cgs to SI: number densities cm^-3 -> m^-3, mass density g/cm^3 -> kg/m^3.
Nrlmsise00Output to_si(const Thermosphere& t, double rho_g_cm3) {
  Nrlmsise00Output o;
  o.he_m3 = t.d[0] * 1e6;
  o.o_m3 = t.d[1] * 1e6;
  o.n2_m3 = t.d[2] * 1e6;
  o.o2_m3 = t.d[3] * 1e6;
  o.ar_m3 = t.d[4] * 1e6;
  o.h_m3 = t.d[6] * 1e6;
  o.n_m3 = t.d[7] * 1e6;
  o.anomalous_o_m3 = t.d[8] * 1e6;
  o.rho_kg_m3 = rho_g_cm3 * 1e3;
  o.t_exo_k = t.tinf;
  o.t_alt_k = t.talt;
  return o;
}

}  // namespace

Nrlmsise00Output Nrlmsise00::gtd7(const Nrlmsise00Input& in, const Nrlmsise00Switches& sw) const {
  const Thermosphere t = gtd7_cgs(*c_, in, sw);
  return to_si(t, t.d[5]);
}

Nrlmsise00Output Nrlmsise00::gtd7d(const Nrlmsise00Input& in, const Nrlmsise00Switches& sw) const {
  const Thermosphere t = gtd7_cgs(*c_, in, sw);
  // Effective mass density including anomalous O (GTD7D; Picone et al. 2002 sec. 2.3).
  const double rho = kAmuG * (4.0 * t.d[0] + 16.0 * t.d[1] + 28.0 * t.d[2] + 32.0 * t.d[3] + 40.0 * t.d[4] + t.d[6] +
                              14.0 * t.d[7] + 16.0 * t.d[8]);
  return to_si(t, rho);
}

}  // namespace graceloop::atmosphere
