// `graceloop gravity`: the gravity-field probe (a contract other checks rely on). Evaluates an
// ICGEM model at an epoch at one Earth-fixed point (JSON: potential, acceleration, gradient
// tensor) or at the points of a file (one line "V ax ay az Txx Txy Txz Tyy Tyz Tzz" per point,
// SI units, %.17g). With --tides, the tides of the epoch are added to the model's coefficients
// (the orbit's own models, forces.solid_earth_tides, ocean_tides, pole_tides, at that instant,
// with the data directory's Earth orientation and ERFA's Sun and Moon); --tides-only prints
// their part alone (the field with them minus the field without them, which by linearity is
// the field of their coefficients).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "command.hpp"
#include "core/datadir.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "dynamics/force_term.hpp"
#include "ephemeris/sun_moon.hpp"
#include "frames/earth_rotation.hpp"
#include "gravity/field.hpp"
#include "time/time.hpp"

namespace {

using namespace graceloop;

/// "YYYY-MM-DDThh:mm:ss[.fff]" (UTC) -> MJD in TT via ERFA (eraDtf2d, eraUtctai, eraTaitt).
/// A stand-in until lib/time provides the epoch types.
/// The --epoch option (ISO UTC) as MJD in TT, the epoch the ICGEM time-variable terms take.
double parse_epoch_mjd_tt(const std::string& text) { return time::to_tt(time::parse_utc(text, "--epoch")).mjd(); }

std::filesystem::path model_path(const std::string& model) {
  if (std::filesystem::exists(model)) return model;
  return default_data_dir().file(model);  // a path relative to the data directory
}

struct Point {
  Eigen::Vector3d r_itrf_m;
  int line;  ///< line in the points file
};

std::vector<Point> read_points(const std::string& file) {
  require_regular_input(file, "a points file", input_limit::text_table);
  std::ifstream in(file);
  if (!in) throw InputError({file}, "cannot open the points file");
  std::vector<Point> out;
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ss(line);
    Eigen::Vector3d p;
    std::string extra;
    if (!(ss >> std::ws).good() && ss.eof()) continue;  // blank line
    if (!(ss >> p.x() >> p.y() >> p.z()) || (ss >> extra) || !p.allFinite())
      throw InputError({file, ln}, "'" + line + "': expected three numbers x y z (Earth-fixed, m)");
    out.push_back({p, ln});
  }
  return out;
}

/// The tides named in `list` ("solid_earth,ocean,pole") at the UTC epoch, as coefficients in
/// the model's GM and R, from the registered correction kinds of the orbit.
gravity::Coefficients tides_at(const std::string& list, const std::string& ocean_file, const gravity::IcgemModel& model,
                               const std::string& epoch_text) {
  const dynamics::Epoch epoch(time::parse_utc(epoch_text, "--epoch"));
  frames::EarthOrientation eo(frames::EopSeries::read_finals2000a(data_file("eop/finals2000A.all")));
  dynamics::PairInstant x;
  x.epoch = &epoch;
  x.rotation = eo.exact(epoch.utc);
  x.r_sun_gcrf_m = ephemeris::sun(epoch.tt).r_gcrf_m;
  x.r_moon_gcrf_m = ephemeris::moon(epoch.tt).r_gcrf_m;
  const auto& h = model.header();
  // the tides to their full degree (the probe's field takes the higher of the two)
  const dynamics::ForceBuildContext context{epoch, 0.0, h.gm_m3_s2, h.radius_m, 2190, h.tide_system, nullptr, {"command line", 0, "--tides"}};
  gravity::Coefficients sum;
  sum.gm_m3_s2 = h.gm_m3_s2, sum.radius_m = h.radius_m, sum.c = {0.0}, sum.s = {0.0};
  std::stringstream names(list);
  for (std::string name; std::getline(names, name, ',');) {
    const std::string kind_name = name == "solid_earth" ? "solid_earth_tides" : name == "ocean" ? "ocean_tides" : name == "pole" ? "pole_tides" : "";
    if (kind_name.empty()) throw InputError({"command line", 0, "--tides"}, "'" + name + "'; expected a list of solid_earth, ocean, pole");
    std::string yaml = "enabled: true";
    if (name == "ocean") yaml += "\nfile: '" + ocean_file + "'";
    for (const dynamics::ForceKind& kind : dynamics::force_kinds()) {
      if (kind.name != kind_name) continue;
      sum = gravity::plus(sum, kind.read(config::Node::from_string(yaml, "--tides " + name)).correction(context)->at(x));
    }
  }
  return sum;
}

app::Registration reg("gravity", "Evaluate an ICGEM gravity field: potential, acceleration, gradient tensor",
                      [](CLI::App& cmd) -> app::Action {
  struct Options {
    std::string model, epoch, itrf, points, tides, ocean_tides = "tides/fes2004_Cnm-Snm.dat";
    int max_degree = -1;
    bool tides_only = false;
  };
  auto o = std::make_shared<Options>();
  cmd.add_option("--model", o->model, "ICGEM .gfc file (a path, or relative to the data directory)")->required();
  cmd.add_option("--max-degree", o->max_degree, "Maximum degree (default: the model's; above it is an error)");
  cmd.add_option("--epoch", o->epoch, "Epoch of the time-variable terms, ISO UTC, e.g. 2008-01-08T00:00:00")->required();
  auto* one = cmd.add_option("--itrf", o->itrf, "One Earth-fixed point x,y,z [m]: prints JSON");
  auto* many = cmd.add_option("--points", o->points, "File of Earth-fixed points 'x y z' [m] per line");
  auto* tides = cmd.add_option("--tides", o->tides,
                               "Add the tides of the epoch: a list of solid_earth (IERS 2010 sec. 6.2), ocean (sec. 6.3), pole (sec. 6.4, "
                               "6.5), e.g. solid_earth,ocean");
  cmd.add_option("--ocean-tides", o->ocean_tides, "Ocean-tide model in the IERS format, used to its full degree (default: the data "
                                                  "directory's FES2004)");
  cmd.add_flag("--tides-only", o->tides_only, "Print the tidal part alone (the field with the tides minus the field without them)")
      ->needs(tides);
  one->excludes(many);
  many->excludes(one);
  return [o, one, many](const parallel::Comm& world) {
    if (one->count() == 0 && many->count() == 0)
      throw InputError({"command line", 0, "--itrf"}, "give --itrf X,Y,Z or --points FILE");
    const double mjd_tt = parse_epoch_mjd_tt(o->epoch);
    const auto path = model_path(o->model);
    const auto model = gravity::IcgemModel::read(path, o->max_degree);
    gravity::Coefficients cf = model.at_epoch_mjd_tt(mjd_tt);
    if (!o->tides.empty()) {
      const gravity::Coefficients tide = tides_at(o->tides, data_file(o->ocean_tides).string(), model, o->epoch);
      if (o->tides_only) std::fill(cf.c.begin(), cf.c.end(), 0.0), std::fill(cf.s.begin(), cf.s.end(), 0.0);
      cf = gravity::plus(cf, tide);
    }
    const gravity::SphericalHarmonicField field(cf);
    auto check_point = [&](const Eigen::Vector3d& p, const InputLocation& where) {
      if (!(p.norm() >= 0.5 * field.radius_m()) || p.norm() < field.min_radius_m())
        throw InputError(where, "point is at radius " + std::to_string(p.norm()) + " m; expected a point outside " +
                                    "half the reference radius " + std::to_string(field.radius_m()) + " m");
    };
    if (world.rank() != 0) return 0;
    if (one->count() > 0) {
      const auto t = app::parse_triple(o->itrf, "--itrf");
      const Eigen::Vector3d p(t[0], t[1], t[2]);
      check_point(p, {"command line", 0, "--itrf"});
      const auto g = field.gravity_gradient(p);
      nlohmann::json j;
      j["model"] = path.string();
      j["max_degree"] = field.degree();
      j["epoch"] = o->epoch;
      if (!o->tides.empty()) j["tides"] = o->tides_only ? o->tides + " (only)" : o->tides;
      j["itrf_m"] = {p.x(), p.y(), p.z()};
      j["potential_m2_s2"] = g.potential_m2_s2;
      j["acceleration_m_s2"] = {g.acceleration_itrf_m_s2.x(), g.acceleration_itrf_m_s2.y(), g.acceleration_itrf_m_s2.z()};
      j["gradient_1_s2"] = nlohmann::json::array();
      for (int i = 0; i < 3; ++i)
        j["gradient_1_s2"].push_back({g.gradient_itrf_1_s2(i, 0), g.gradient_itrf_1_s2(i, 1), g.gradient_itrf_1_s2(i, 2)});
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    const auto points = read_points(o->points);
    for (const Point& pt : points) check_point(pt.r_itrf_m, {o->points, pt.line});
    for (const Point& pt : points) {
      const auto g = field.gravity_gradient(pt.r_itrf_m);
      const auto& a = g.acceleration_itrf_m_s2;
      const auto& t = g.gradient_itrf_1_s2;
      std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", g.potential_m2_s2, a.x(), a.y(), a.z(),
                  t(0, 0), t(0, 1), t(0, 2), t(1, 1), t(1, 2), t(2, 2));
    }
    return 0;
  };
});

}  // namespace
