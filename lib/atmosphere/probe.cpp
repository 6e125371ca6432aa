#include "atmosphere/probe.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace graceloop::atmosphere {

void check_point(const InputLocation& where, double iyd, double sec, double alt, double lat, double lst, double f107a,
                 double f107, double ap) {
  auto fail = [&](const std::string& what) { throw InputError(where, what); };
  const long day = static_cast<long>(iyd) % 1000;
  if (iyd != std::floor(iyd) || iyd < 0 || day < 1 || day > 366)
    fail("iyd " + std::to_string(iyd) + ": expected YYYYDDD (or YYDDD) with day 1..366");
  if (!(sec >= 0 && sec <= 86400)) fail("sec " + std::to_string(sec) + ": expected UT seconds of day 0..86400");
  if (!(alt >= 0)) fail("altitude " + std::to_string(alt) + " km: expected >= 0 km");
  if (!(lat >= -90 && lat <= 90)) fail("latitude " + std::to_string(lat) + " deg: expected -90..90");
  if (!(lst >= 0 && lst <= 24)) fail("local solar time " + std::to_string(lst) + " h: expected 0..24");
  if (!(f107a > 0) || !(f107 > 0)) fail("F10.7 values must be > 0 sfu");
  if (!(ap >= 0 && ap <= 400)) fail("Ap " + std::to_string(ap) + ": expected 0..400");
}

nlohmann::json nrlmsise_json(const Nrlmsise00Output& a, const Nrlmsise00Output& d) {
  nlohmann::json j;
  j["He"] = a.he_m3, j["O"] = a.o_m3, j["N2"] = a.n2_m3, j["O2"] = a.o2_m3, j["Ar"] = a.ar_m3;
  j["rho"] = a.rho_kg_m3, j["H"] = a.h_m3, j["N"] = a.n_m3, j["anomO"] = a.anomalous_o_m3;
  j["Tinf"] = a.t_exo_k, j["Talt"] = a.t_alt_k;
  j["rho_gtd7d"] = d.rho_kg_m3;
  j["units"] = {{"He", "m^-3"}, {"O", "m^-3"},      {"N2", "m^-3"},        {"O2", "m^-3"},
                {"Ar", "m^-3"}, {"rho", "kg/m^3"}, {"H", "m^-3"},         {"N", "m^-3"},
                {"anomO", "m^-3"}, {"Tinf", "K"},   {"Talt", "K"},         {"rho_gtd7d", "kg/m^3"}};
  j["notes"] = "rho: gtd7 total mass density without anomalous O; rho_gtd7d: with anomalous O (for drag)";
  return j;
}


namespace {

/// One batch line's inputs: 9 numbers (daily Ap; switch 9 as given on the command line) or
/// 16 numbers (the 7 Ap values and switch 9 of this line). A '|' ends the inputs (the rest,
/// e.g. reference outputs, is ignored).
struct BatchPoint {
  Nrlmsise00Input in;
  Nrlmsise00Switches sw;
};
BatchPoint parse_batch_line(const InputLocation& where, const std::string& line, const Nrlmsise00Switches& sw) {
  const std::string inputs = line.substr(0, line.find('|'));
  std::istringstream w(inputs);
  std::vector<double> v;
  std::string word;
  while (w >> word) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != word.size()) throw InputError(where, "'" + word + "' is not a number");
    v.push_back(x);
  }
  if (v.size() != 9 && v.size() != 16)
    throw InputError(where, "expected 9 numbers 'iyd sec alt_km glat_deg glon_deg lst_h f107a f107 ap' or 16 "
                            "'iyd sec alt_km glat_deg glon_deg lst_h f107a f107 ap1 .. ap7 sw9', got " +
                                std::to_string(v.size()) + " in '" + inputs + "'");
  check_point(where, v[0], v[1], v[2], v[3], v[5], v[6], v[7], v[8]);
  BatchPoint p{{}, sw};
  p.in.day_of_year = static_cast<int>(static_cast<long>(v[0]) % 1000);
  p.in.ut_s = v[1], p.in.alt_km = v[2], p.in.lat_deg = v[3], p.in.lon_deg = v[4], p.in.lst_h = v[5];
  p.in.f107a_sfu = v[6], p.in.f107_sfu = v[7];
  p.in.ap.fill(v[8]);
  if (v.size() == 16) {
    for (int i = 1; i < 7; ++i) {
      if (!(v[8 + i] >= 0 && v[8 + i] <= 400))
        throw InputError(where, "ap" + std::to_string(i + 1) + " " + std::to_string(v[8 + i]) + ": expected 0..400");
      p.in.ap[static_cast<std::size_t>(i)] = v[8 + i];
    }
    const double sw9 = v[15];
    if (!(sw9 == -1 || sw9 == 0 || sw9 == 1 || sw9 == 2))
      throw InputError(where, "sw9 " + std::to_string(sw9) + ": expected switch 9 value -1, 0, 1 or 2");
    p.sw = sw.with(9, static_cast<int>(sw9));
  }
  return p;
}

}  // namespace

void print_batch(const std::string& file, const Nrlmsise00& model, const Nrlmsise00Switches& sw) {
  require_regular_input(file, "a batch file of density points", input_limit::text_table);
  std::ifstream in(file);
  if (!in) throw InputError({file}, "cannot open the batch file");
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const BatchPoint p = parse_batch_line({file, lineno}, line, sw);
    const auto r = model.gtd7(p.in, p.sw);
    std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", r.he_m3, r.o_m3, r.n2_m3, r.o2_m3,
                r.ar_m3, r.rho_kg_m3, r.h_m3, r.n_m3, r.anomalous_o_m3, r.t_exo_k, r.t_alt_k);
  }
}

}  // namespace graceloop::atmosphere
