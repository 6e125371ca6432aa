// The Earth's gravitation on its own (see gravitation.hpp).
#include "dynamics/gravitation.hpp"

#include <cmath>

#include "core/datadir.hpp"
#include "core/error.hpp"
#include "frames/eop.hpp"
#include "time/leap_seconds.hpp"

namespace graceloop::dynamics {

RotationConfig RotationConfig::read(const config::Node& n) {
  RotationConfig c;
  c.model = n.get<std::string>("model", "iers", "", "iers (IAU 2006/2000A with EOP) or uniform (R3(theta0 + omega t), for tests)",
                                           config::one_of({"iers", "uniform"}));
  c.eop_file = n.get<std::string>("eop_file", "eop/finals2000A.all", "", "IERS finals2000A file (data directory relative)");
  c.subdaily_eop = n.get<bool>("subdaily_eop", true, "",
                                           "add the sub-daily EOP terms to the daily series: ocean tides (Ray et al. 1994 "
                                           "orthoweights, IERS ORTHO_EOP) and libration (IERS Conventions 2010 Tables 5.1a/b); "
                                           "model iers only");
  c.leap_second_file = n.get<std::string>("leap_second_file", "eop/tai-utc.dat", "",
                                                      "USNO tai-utc.dat (data directory relative): TAI-UTC over the span must equal ERFA's");
  c.omega_rad_s = n.get<double>("omega_rad_s", constants::earth_rotation_rate_rad_s, "rad/s", "rate of the uniform model");
  c.theta0_rad = n.get<double>("theta0_rad", 0.0, "rad", "angle of the uniform model at the epoch");
  return c;
}

ForceSections ForceSections::read(const config::Node& f) {
  ForceSections s;
  auto g = f.child_or_empty("gravity", "Earth's gravity field");
  s.gravity = GravityConfig::read(g);
  g.finish();
  for (const ForceKind& kind : force_kinds()) {
    auto section = f.child_or_empty(std::string(kind.name), std::string(kind.description));
    ForceDescription d = kind.read(section);
    section.finish();
    if (d.shadow) s.shadow = *d.shadow;
    if (d.build) s.forces.emplace_back(std::string(kind.name), std::move(d.build));
    if (d.correction) s.corrections.emplace_back(std::string(kind.name), std::move(d.correction));
  }
  return s;
}

GravitationConfig GravitationConfig::read(const config::Node& root) {
  ForceSections f = ForceSections::read(root.child_or_empty("forces", "force models"));
  return {std::move(f.gravity), std::move(f.corrections), RotationConfig::read(root.child_or_empty("earth_rotation", "GCRF <-> ITRF rotation"))};
}

namespace {

/// TAI-UTC of the leap-second file at both ends of the span must equal ERFA's built-in table
/// (which the time scales use): a library older than the file would put UTC a second off.
void check_leap_seconds(const std::filesystem::path& file, const time::TimeUTC& start, const time::TimeUTC& end) {
  const auto table = time::read_tai_utc(file);
  for (const time::TimeUTC& t : {start, end}) {
    const double from_file = time::tai_minus_utc_s(table, t.mjd() + 2400000.5), from_erfa = time::tai_minus_utc_s(t);
    if (std::abs(from_file - from_erfa) > 1e-6)
      throw InputError({file.string()}, "TAI-UTC at " + time::iso(t) + " is " + std::to_string(from_file) +
                                            " s in this file but " + std::to_string(from_erfa) +
                                            " s in ERFA's built-in table (update liberfa, or the file)");
  }
}

/// InputError at epoch_utc unless the EOP series can be interpolated over [first, last], the
/// span with the force model's margins; the message names the span, the margin, the days the
/// interpolation needs and those the file has.
void check_eop_coverage(const frames::EopSeries& eop, const Epoch& epoch, double span_s, const InputLocation& where,
                        const time::TimeUTC& first, const time::TimeUTC& last) {
  if (eop.covers(first) && eop.covers(last)) return;
  const frames::EopSeries::Days need = frames::EopSeries::days_needed(first, last);
  const auto mjd = [](double d) { return std::to_string(std::lround(d)); };
  throw InputError(where, "the span " + time::iso(epoch.utc) + " to " + time::iso(epoch.utc_at(span_s)) +
                       " needs Earth orientation parameters (EOP) from " + time::iso(first) + " to " + time::iso(last) + " (" +
                       std::to_string(std::lround(force_margin_s)) + " s of force evaluations beyond either end), and its "
                       "4-point interpolation the daily values of MJD " + mjd(need.first_mjd) + " to " + mjd(need.last_mjd) +
                       " (one day beyond either end); " + eop.source().string() + " has MJD " + mjd(eop.first_mjd()) + " to " +
                       mjd(eop.last_mjd()));
}

EarthRotationModel build_rotation(const RotationConfig& r, const Epoch& epoch, double span_s, const InputLocation& where) {
  if (r.model != "iers") return EarthRotationModel::uniform(r.omega_rad_s, r.theta0_rad);
  auto eop = frames::EopSeries::read_finals2000a(data_file(r.eop_file));
  check_eop_coverage(eop, epoch, span_s, where, epoch.utc_at(-force_margin_s), epoch.utc_at(span_s + force_margin_s));
  check_leap_seconds(data_file(r.leap_second_file), epoch.utc, epoch.utc_at(span_s));
  auto eo = std::make_shared<const frames::EarthOrientation>(eop, epoch.utc_at(-3600.0), epoch.utc_at(span_s + 3600.0), r.subdaily_eop);
  return EarthRotationModel::iers(eo, epoch);
}

}  // namespace

Gravitation::Gravitation(const GravityConfig& gravity, const RotationConfig& rotation, const time::TimeUTC& epoch_utc, double span_s,
                         const InputLocation& where)
    : epoch_(epoch_utc),
      span_s_(span_s),
      where_(where),
      rotation_(build_rotation(rotation, epoch_, span_s, where)),
      sun_moon_(std::make_shared<const ephemeris::SunMoonTable>(epoch_.tt_at(-force_margin_s), epoch_.tt_at(span_s + force_margin_s))),
      field_(build_gravity(gravity, epoch_, -force_margin_s, span_s + force_margin_s)) {}

ForceBuildContext Gravitation::context() const {
  return {epoch_, span_s_, field_.gm_m3_s2, field_.radius_m, field_.max_correction_degree, field_.tide_system, sun_moon_, where_};
}

std::vector<std::unique_ptr<const FieldCorrection>> Gravitation::build(
    const std::vector<std::pair<std::string, CorrectionBuilder>>& builders) const {
  std::vector<std::unique_ptr<const FieldCorrection>> corrections;
  for (const auto& [name, build] : builders) corrections.push_back(build(context()));
  return corrections;
}

namespace {

PairInstant instant_of(const Epoch& epoch, const EarthRotationModel& rotation, const ephemeris::SunMoonTable& sun_moon, double t_s) {
  PairInstant x;
  x.t_s = t_s;
  x.epoch = &epoch;
  x.rotation = rotation.at(t_s);
  x.r_sun_gcrf_m = sun_moon.sun_gcrf_m(epoch.tt_at(t_s));
  x.r_moon_gcrf_m = sun_moon.moon_gcrf_m(epoch.tt_at(t_s));
  return x;
}

}  // namespace

PairInstant Gravitation::instant(double t_s) const { return instant_of(epoch_, rotation_, *sun_moon_, t_s); }

std::function<PairInstant(double)> Gravitation::instants() const {
  return [epoch = std::make_shared<const Epoch>(epoch_), rotation = rotation_, sun_moon = sun_moon_](double t_s) {
    return instant_of(*epoch, rotation, *sun_moon, t_s);
  };
}

gravity::Coefficients sum_at(const std::vector<std::unique_ptr<const FieldCorrection>>& corrections, const PairInstant& x,
                             const GravityModel& field) {
  gravity::Coefficients sum;
  sum.c = {0.0}, sum.s = {0.0};
  if (!corrections.empty()) sum = corrections.front()->at(x);
  for (std::size_t i = 1; i < corrections.size(); ++i) sum = gravity::plus(std::move(sum), corrections[i]->at(x));
  sum.gm_m3_s2 = field.gm_m3_s2, sum.radius_m = field.radius_m;
  return sum;
}

}  // namespace graceloop::dynamics
