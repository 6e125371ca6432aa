// `graceloop density`: the atmosphere probe. Evaluates NRLMSISE-00 (gtd7 and gtd7d) or
// Harris-Priester at one point and prints JSON (SI units), or NRLMSISE-00 over a batch file.
//
//   graceloop density --model nrlmsise00 --iyd 2008041 --sec S --alt-km H --lat-deg B
//                     --lon-deg L --lst-h T --f107a A --f107 F --ap P        one point, JSON
//   graceloop density --model nrlmsise00 --batch FILE    lines "iyd sec alt_km glat_deg
//                     glon_deg lst_h f107a f107 ap" (daily Ap, switch 9 from --switch) or
//                     "... f107 ap1 .. ap7 sw9" (the 7 Ap values and switch 9 per line);
//                     a '|' ends a line's inputs -> "He O N2 O2 Ar rho H N anomO Tinf Talt"
//   graceloop density --date ISO --lat-deg B --lon-deg L --alt-km H     indices from the
//                     space-weather file (data directory), local solar time from UT and L
//   graceloop density --model harris-priester --alt-km H [--date ISO --lat-deg --lon-deg]

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "atmosphere/harris_priester.hpp"
#include "atmosphere/nrlmsise00.hpp"
#include "atmosphere/probe.hpp"
#include "atmosphere/space_weather.hpp"
#include "command.hpp"
#include "core/datadir.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "ephemeris/sun_moon.hpp"
#include "frames/earth_rotation.hpp"
#include "frames/geodetic.hpp"
#include "time/time.hpp"

namespace {

using namespace graceloop;
using namespace graceloop::atmosphere;
using nlohmann::json;

constexpr double kDeg = std::numbers::pi / 180.0;

struct Options {
  std::string model = "nrlmsise00";
  std::string batch, date, coefficients, space_weather, f107_kind = "observed", ap_mode = "daily";
  double iyd = 0, sec = 0, alt_km = 0, lat_deg = 0, lon_deg = 0, lst_h = 0, f107a = 0, f107 = 0, ap = 0;
  std::string ap_array;
  std::vector<std::string> switches;
  double outside_f107 = 0, outside_ap = 0;
  double n = 2, lag_deg = 30, sun_ra_deg = 0, sun_dec_deg = 0, ra_deg = 0;
  std::map<std::string, CLI::Option*> opt;
  bool given(const std::string& name) const { return opt.at(name)->count() > 0; }
};

InputError bad(const std::string& key, const std::string& problem) { return InputError({"command line", 0, key}, problem); }

Nrlmsise00Switches parse_switches(const Options& o) {
  Nrlmsise00Switches sw;
  for (const auto& s : o.switches) {
    const auto eq = s.find('=');
    int index = 0, value = 0;
    std::size_t used = 0;
    try {
      if (eq == std::string::npos) throw std::invalid_argument(s);
      index = std::stoi(s.substr(0, eq), &used);
      if (used != eq) throw std::invalid_argument(s);
      value = std::stoi(s.substr(eq + 1), &used);
      if (used != s.size() - eq - 1) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      throw bad("--switch", "'" + s + "' is not INDEX=VALUE (e.g. 9=-1)");
    }
    sw = sw.with(index, value);
  }
  return sw;
}

std::array<double, 7> parse_ap_array(const std::string& text) {
  std::array<double, 7> a{};
  std::stringstream ss(text);
  std::string part;
  int i = 0;
  while (std::getline(ss, part, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (i >= 7 || used != part.size() || !(v >= 0 && v <= 400))
      throw bad("--ap-array", "'" + text + "': expected 7 comma-separated Ap values 0..400");
    a[static_cast<std::size_t>(i++)] = v;
  }
  if (i != 7) throw bad("--ap-array", "'" + text + "': expected 7 comma-separated Ap values");
  return a;
}

Nrlmsise00 load_model(const Options& o) {
  return o.coefficients.empty() ? Nrlmsise00::load_default() : Nrlmsise00::load(o.coefficients);
}

/// The UTC instant of an MJD(UTC) (the space-weather file's time axis).
time::TimeUTC utc_of(double mjd) { return time::TimeUTC::from_mjd(mjd); }

int run_nrlmsise(const Options& o) {
  Nrlmsise00Switches sw = parse_switches(o);
  const auto model = load_model(o);
  if (!o.batch.empty()) {
    for (const char* k : {"--iyd", "--sec", "--alt-km", "--date"})
      if (o.given(k)) throw bad(k, "not allowed with --batch (the batch file gives every input)");
    atmosphere::print_batch(o.batch, model, sw);
    return 0;
  }
  Nrlmsise00Input p;
  json input;
  const bool indices_given = o.given("--f107") || o.given("--f107a") || o.given("--ap") || o.given("--ap-array");
  if (!o.given("--alt-km") || !o.given("--lat-deg") || !o.given("--lon-deg"))
    throw bad("--alt-km", "a point needs --alt-km, --lat-deg and --lon-deg");
  if (!o.date.empty()) {
    for (const char* k : {"--iyd", "--sec", "--lst-h"})
      if (o.given(k)) throw bad(k, "not allowed with --date (the date gives the time)");
    const double mjd = mjd_from_iso(o.date);
    const time::DayOfYear c = time::day_of_year(utc_of(mjd));
    p.day_of_year = c.day_of_year;
    p.ut_s = c.seconds_of_day;
    input["iyd"] = c.year * 1000 + c.day_of_year;
    input["mjd_utc"] = mjd;
    if (!indices_given) {
      SpaceWeatherOptions so;
      so.f107 = o.f107_kind == "adjusted" ? F107Kind::adjusted : F107Kind::observed;
      if (o.given("--outside-f107") != o.given("--outside-ap"))
        throw bad("--outside-f107", "give both --outside-f107 and --outside-ap, or neither");
      if (o.given("--outside-f107")) so.outside = ConstantSpaceWeather{o.outside_f107, o.outside_ap};
      const auto sw_file = o.space_weather.empty() ? SpaceWeather::load_default() : SpaceWeather::load(o.space_weather);
      const auto idx = sw_file.at(mjd, so);
      p.f107_sfu = idx.f107_prev_day_sfu, p.f107a_sfu = idx.f107a_sfu, p.ap = idx.ap;
      if (o.ap_mode == "history") sw = sw.with(9, -1);
      input["space_weather"] = {{"file", sw_file.file()}, {"source", to_string(idx.source)}, {"f107_kind", o.f107_kind},
                                {"ap_mode", o.ap_mode}};
    }
    p.lst_h = std::fmod(p.ut_s / 3600.0 + o.lon_deg / 15.0 + 48.0, 24.0);
  } else {
    for (const char* k : {"--iyd", "--sec"})
      if (!o.given(k)) throw bad(k, "missing (or use --date ISO)");
    p.day_of_year = static_cast<int>(static_cast<long>(o.iyd) % 1000);
    p.ut_s = o.sec;
    p.lst_h = o.given("--lst-h") ? o.lst_h : std::fmod(o.sec / 3600.0 + o.lon_deg / 15.0 + 48.0, 24.0);
    input["iyd"] = static_cast<long>(o.iyd);
  }
  if (indices_given) {
    for (const char* k : {"--f107", "--f107a"})
      if (!o.given(k)) throw bad(k, "missing: give --f107a, --f107 and --ap (or, with --date, none of them)");
    if (!o.given("--ap") && !o.given("--ap-array")) throw bad("--ap", "missing: give --ap or --ap-array");
    p.f107_sfu = o.f107, p.f107a_sfu = o.f107a;
    if (o.given("--ap-array")) {
      p.ap = parse_ap_array(o.ap_array);
      if (o.given("--ap") && o.ap != p.ap[0]) throw bad("--ap", "differs from the first element of --ap-array");
      sw = sw.with(9, -1);
    } else {
      p.ap.fill(o.ap);
    }
  }
  p.alt_km = o.alt_km, p.lat_deg = o.lat_deg, p.lon_deg = o.lon_deg;
  atmosphere::check_point({"command line"}, o.date.empty() ? o.iyd : 1000.0 + p.day_of_year, p.ut_s, p.alt_km, p.lat_deg, p.lst_h,
              p.f107a_sfu, p.f107_sfu, p.ap[0]);
  input.update({{"day_of_year", p.day_of_year}, {"sec", p.ut_s}, {"alt_km", p.alt_km}, {"lat_deg", p.lat_deg},
                {"lon_deg", p.lon_deg}, {"lst_h", p.lst_h}, {"f107a", p.f107a_sfu}, {"f107", p.f107_sfu},
                {"ap", p.ap}, {"ap_history_mode", sw.ap_history()}});
  json out = atmosphere::nrlmsise_json(model.gtd7(p, sw), model.gtd7d(p, sw));
  out["model"] = "nrlmsise00";
  out["input"] = input;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

int run_harris_priester(const Options& o) {
  if (!o.batch.empty()) throw bad("--batch", "is for --model nrlmsise00");
  if (!o.given("--alt-km")) throw bad("--alt-km", "missing");
  if (!(o.alt_km >= HarrisPriester::min_height_km))
    throw bad("--alt-km", "altitude " + std::to_string(o.alt_km) + " km: Harris-Priester needs >= 100 km");
  const HarrisPriester hp(o.n, o.lag_deg);
  json out;
  out["model"] = "harris-priester";
  out["input"] = {{"alt_km", o.alt_km}, {"n", o.n}, {"lag_deg", o.lag_deg}};
  out["rho_min"] = hp.rho_min_kg_m3(o.alt_km);
  out["rho_max"] = hp.rho_max_kg_m3(o.alt_km);
  json units = {{"rho_min", "kg/m^3"}, {"rho_max", "kg/m^3"}};
  const bool sun_given = o.given("--sun-ra-deg") || o.given("--sun-dec-deg");
  if (sun_given && !(o.given("--sun-ra-deg") && o.given("--sun-dec-deg")))
    throw bad("--sun-ra-deg", "give both --sun-ra-deg and --sun-dec-deg");
  if (!o.date.empty() || sun_given) {
    if (!o.given("--lat-deg")) throw bad("--lat-deg", "missing (needed for the diurnal bulge)");
    if (!(o.lat_deg >= -90 && o.lat_deg <= 90)) throw bad("--lat-deg", "expected -90..90");
    // The point's right ascension: from --ra-deg, or from --lon-deg and the Earth's rotation
    // angle (GMST, UT1 ~ UTC) at --date.
    double ra_deg = o.ra_deg;
    Eigen::Vector3d sun;
    if (!o.date.empty()) {
      if (!o.given("--lon-deg")) throw bad("--lon-deg", "missing (with --date)");
      const double mjd = mjd_from_iso(o.date);
      const time::TimeTT tt = time::to_tt(utc_of(mjd));
      ra_deg = o.lon_deg + frames::gmst_rad(mjd, tt) / kDeg;  // UT1 ~ UTC (< 0.9 s)
      sun = ephemeris::sun(tt).r_gcrf_m.normalized();  // geocentric, ICRS axes
      out["input"]["date"] = o.date, out["input"]["lon_deg"] = o.lon_deg;
    } else if (!o.given("--ra-deg")) {
      throw bad("--ra-deg", "without --date, give the point's right ascension --ra-deg (same frame as the Sun's)");
    }
    if (sun_given)
      sun = {std::cos(o.sun_dec_deg * kDeg) * std::cos(o.sun_ra_deg * kDeg),
             std::cos(o.sun_dec_deg * kDeg) * std::sin(o.sun_ra_deg * kDeg), std::sin(o.sun_dec_deg * kDeg)};
    // the point on the ellipsoid (frames/geodetic.hpp) in a frame turned so that its x axis
    // points to RA 0
    const Eigen::Vector3d xyz = frames::from_geodetic({o.lat_deg * kDeg, ra_deg * kDeg, o.alt_km * 1e3});
    const auto d = hp.density(xyz, sun, o.alt_km);
    out["rho"] = d.rho_kg_m3;
    out["cos_psi"] = d.cos_psi;
    out["sun_ra_deg"] = std::fmod(std::atan2(sun.y(), sun.x()) / kDeg + 360.0, 360.0);
    out["sun_dec_deg"] = std::asin(sun.normalized().z()) / kDeg;
    out["input"]["lat_deg"] = o.lat_deg, out["input"]["ra_deg"] = std::fmod(ra_deg + 720.0, 360.0);
    units["rho"] = "kg/m^3", units["cos_psi"] = "1", units["sun_ra_deg"] = "deg", units["sun_dec_deg"] = "deg";
  }
  out["units"] = units;
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

app::Registration reg("density", "Atmosphere probe: NRLMSISE-00 (gtd7/gtd7d) or Harris-Priester density, JSON in SI",
                      [](CLI::App& cmd) -> app::Action {
  auto o = std::make_shared<Options>();
  auto add = [&](const std::string& name, auto& var, const std::string& help) { o->opt[name] = cmd.add_option(name, var, help); };
  add("--model", o->model, "nrlmsise00 (default) or harris-priester");
  o->opt["--model"]->check(CLI::IsMember({"nrlmsise00", "harris-priester"}));
  add("--iyd", o->iyd, "year and day of year YYYYDDD (only DDD matters in NRLMSISE-00)");
  add("--sec", o->sec, "UT seconds of the day [s]");
  add("--alt-km", o->alt_km, "geodetic altitude [km], >= 0");
  add("--lat-deg", o->lat_deg, "geodetic latitude [deg]");
  add("--lon-deg", o->lon_deg, "geodetic longitude, east [deg]");
  add("--lst-h", o->lst_h, "local apparent solar time [h] (default sec/3600 + lon/15)");
  add("--f107a", o->f107a, "81-day centred average F10.7 [sfu]");
  add("--f107", o->f107, "F10.7 of the previous day [sfu]");
  add("--ap", o->ap, "daily Ap [2 nT]");
  add("--ap-array", o->ap_array, "7 comma-separated Ap (daily, 3-h now, -3 h, -6 h, -9 h, avg 12-33 h, avg 36-57 h); sets switch 9 = -1");
  add("--switch", o->switches, "NRLMSISE-00 switch INDEX=VALUE (1..23; 0, 1, 2, and -1 for 9); repeatable");
  add("--batch", o->batch, "file of lines 'iyd sec alt_km glat_deg glon_deg lst_h f107a f107 ap' or '... f107 ap1 .. ap7 sw9' ('|' ends the inputs)");
  add("--date", o->date, "ISO 8601 UTC date-time; without --f107/--f107a/--ap the space-weather file gives them");
  add("--f107-kind", o->f107_kind, "with --date: observed (default) or adjusted F10.7");
  o->opt["--f107-kind"]->check(CLI::IsMember({"observed", "adjusted"}));
  add("--ap-mode", o->ap_mode, "with --date: daily (default) or history (7-element Ap, switch 9 = -1)");
  o->opt["--ap-mode"]->check(CLI::IsMember({"daily", "history"}));
  add("--outside-f107", o->outside_f107, "with --date: constant F10.7 [sfu] for dates outside the space-weather file");
  add("--outside-ap", o->outside_ap, "with --date: constant Ap [2 nT] for dates outside the space-weather file");
  add("--space-weather", o->space_weather, "space-weather file (default: data directory)");
  add("--coefficients", o->coefficients, "NRLMSISE-00 coefficient file (default: data directory)");
  add("--n", o->n, "Harris-Priester exponent n (2 low, 6 polar inclination)");
  add("--lag-deg", o->lag_deg, "Harris-Priester bulge lag [deg] (30)");
  add("--sun-ra-deg", o->sun_ra_deg, "Harris-Priester: Sun's right ascension [deg] (default: ERFA at --date)");
  add("--sun-dec-deg", o->sun_dec_deg, "Harris-Priester: Sun's declination [deg]");
  add("--ra-deg", o->ra_deg, "Harris-Priester without --date: the point's right ascension [deg]");
  return [o](const parallel::Comm& world) {
    if (world.rank() != 0) return 0;
    return o->model == "harris-priester" ? run_harris_priester(*o) : run_nrlmsise(*o);
  };
});

}  // namespace
