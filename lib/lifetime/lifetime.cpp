// Mission lifetime (see lifetime.hpp).
#include "lifetime/lifetime.hpp"

#include <erfa.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "atmosphere/space_weather.hpp"
#include "core/datadir.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "attitude/pointing.hpp"
#include "dynamics/forces.hpp"
#include "dynamics/gravitation.hpp"
#include "dynamics/integrator.hpp"
#include "frames/geodetic.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "io/provenance.hpp"
#include "platform/platform.hpp"

namespace graceloop::lifetime {

namespace {

constexpr double julian_year_s = 365.25 * 86400.0;
using namespace dynamics;

}  // namespace

double Run::years() const { return end_t_s / julian_year_s; }

std::string reason_name(Reason r) {
  switch (r) {
    case Reason::floor: return "floor";
    case Reason::max_years: return "max_years";
    case Reason::propellant: return "propellant";
  }
  return "?";
}

Settings Settings::read(const config::Node& n) {
  Settings s;
  s.floor_height_m = n.get<double>("floor_height_m", s.floor_height_m, "m", "the run ends when a revolution's mean geodetic height is below it",
                                   config::within(80e3, 2000e3, "a height in the atmosphere"));
  s.max_years = n.get<double>("max_years", s.max_years, "a", "the longest run (Julian years of 365.25 d)", config::within(1e-3, 100, "years"));
  s.step_s = n.get<double>("step_s", s.step_s, "s", "step of the fixed-step Adams propagator", config::within(1, 60, "s"));
  s.gravity_degree = n.get<int>("gravity_degree", s.gravity_degree, "1", "degree and order of the scenario's field the propagator uses",
                                config::int_within(0, 360, "a degree"));
  s.c_d_factors = n.get<std::vector<double>>("c_d_factors", s.c_d_factors, "1",
                                             "sensitivity runs at c_D times each factor (c_D is uncertain by tens of per cent)");
  s.srp = n.get<bool>("srp", s.srp, "", "include the scenario's solar radiation pressure");
  s.satellites = n.get<std::vector<std::string>>("satellites", s.satellites, "", "the satellites run, by name (A, B), in this order");
  n.finish();
  for (double f : s.c_d_factors)
    if (!(f > 0) || f == 1.0) n.fail("c_d_factors", fmt::format("value {:g} must be > 0 and not 1 (the nominal run)", f));
  if (s.satellites.empty()) n.fail("satellites", "the list is empty: expected one or both of A, B");
  for (std::size_t i = 0; i < s.satellites.size(); ++i) {
    const std::string& name = s.satellites[i];
    if (name != "A" && name != "B") n.fail("satellites", "value '" + name + "' is not a satellite: expected A or B");
    if (std::find(s.satellites.begin(), s.satellites.begin() + static_cast<long>(i), name) != s.satellites.begin() + static_cast<long>(i))
      n.fail("satellites", "value '" + name + "' is named twice");
  }
  return s;
}

double span_limit_s(const Scenario& sc, const Settings& s) {
  double span = s.max_years * julian_year_s;
  const YAML::Node drag = YAML::Load(sc.resolved_yaml)["forces"]["drag"];
  const bool msis = drag && drag["enabled"].as<bool>(true) && drag["density"].as<std::string>("nrlmsise00") == "nrlmsise00";
  if (!msis) return span;
  const auto sw = atmosphere::SpaceWeather::load(data_file(drag["space_weather_file"].as<std::string>()));
  // To the file's last day, less the force model's margin and a day.
  const double last = (static_cast<double>(sw.last_mjd()) - sc.epoch_utc.mjd()) * 86400.0 - force_margin_s - 86400.0;
  if (last < span)
    spdlog::warn("lifetime {}: the space weather file {} ends {:.2f} years after the epoch: runs stop there (reason max_years)", sc.name,
                 sw.file(), last / julian_year_s);
  return std::min(span, last);
}

namespace {

/// The Earth Rotation Angle at the epoch (UT1 taken as UTC) [rad].
double era_at(const time::TimeUTC& utc) { return eraEra00(utc.jd1(), utc.jd2()); }

/// The central field of a lifetime: the scenario's to gravity_degree, held at the epoch.
GravityConfig reduced_gravity(const Scenario& sc, const Settings& s) {
  GravityConfig g = sc.gravity;
  g.degree = std::min(g.degree, s.gravity_degree);
  g.time_variable = "epoch";
  g.correction_step_s = 0;
  return g;
}

/// The Earth rotation of a lifetime: the scenario's when uniform, else uniform from the ERA of
/// the epoch.
RotationConfig reduced_rotation(const Scenario& sc) {
  if (sc.rotation.model == "uniform") return sc.rotation;
  RotationConfig r;
  r.model = "uniform";
  r.theta0_rad = era_at(sc.epoch_utc);
  return r;
}

/// The scenario's force model reduced to what a lifetime needs (lifetime.hpp), for satellite k
/// at c_D x factor; its virtual partner fills the other slot, without a surface.
ForceModel reduced_model(const Scenario& sc, const Settings& s, const Span& span, int k, double factor) {
  const Gravitation& grav = span.gravitation();
  std::vector<std::unique_ptr<const ForceTerm>> terms;
  if (sc.gravity.enabled) terms.push_back(central_field_term(grav.field(), {}, true, 0, grav.instants()));
  for (const auto& [name, build] : sc.forces)
    if (name == "drag" || (s.srp && name == "srp")) terms.push_back(build(grav.context()));
  std::array<SatelliteBody, 2> bodies;
  bodies[k] = span.bodies()[k];
  bodies[k].c_d *= factor;
  bodies[1 - k] = bodies[k];
  bodies[1 - k].name = "partner";
  bodies[1 - k].surface = SurfaceModel{};
  return ForceModel(grav.epoch(), grav.rotation(), grav.field(), std::move(terms), sc.shadow, bodies, grav.sun_moon());
}

/// Where the virtual partner of satellite k is: on k's orbit, `angle_rad` of arc behind it
/// (k = 0, the leading A) or ahead of it (k = 1), as the scenario's pair starts.
Eigen::Vector3d partner_position(int k, const Eigen::Vector3d& r, const Eigen::Vector3d& v, double angle_rad) {
  const Eigen::Vector3d h = r.cross(v).normalized();
  return Eigen::AngleAxisd(k == 0 ? -angle_rad : angle_rad, h) * r;
}

/// The SRF x axis of satellite k at the nominal attitude (LoS to its partner), GCRF.
Eigen::Vector3d attitude_x_gcrf(const PairState& ps, int k) {
  return attitude::los_frame(ps.r_gcrf_m[k], ps.r_gcrf_m[1 - k]).row(0).transpose();
}

/// Mean geodetic height per revolution, ascending node to ascending node (trapezoids).
class Revolutions {
 public:
  /// Adds a sample; true when a revolution completed with it.
  bool add(double t, double z, double vz, double h) {
    bool done = false;
    if (have_ && started_) integral_ += 0.5 * (h + h_) * (t - t_);
    if (have_ && z_ < 0 && z >= 0 && vz > 0) {
      if (started_ && t > start_) {
        mid_t_.push_back(0.5 * (start_ + t));
        mean_h_.push_back(integral_ / (t - start_));
        done = true;
      }
      started_ = true;
      start_ = t;
      integral_ = 0;
    }
    have_ = true;
    t_ = t, z_ = z, h_ = h;
    return done;
  }
  const std::vector<double>& mid_t() const { return mid_t_; }
  const std::vector<double>& mean_h() const { return mean_h_; }

 private:
  bool have_ = false, started_ = false;
  double t_ = 0, z_ = 0, h_ = 0, start_ = 0, integral_ = 0;
  std::vector<double> mid_t_, mean_h_;
};

}  // namespace

Span::Span(const Scenario& sc, const Settings& s, double span_s)
    : span_s_(span_s),
      gravitation_(std::make_unique<const Gravitation>(reduced_gravity(sc, s), reduced_rotation(sc), sc.epoch_utc, span_s, sc.epoch_location)),
      bodies_(build_bodies(sc)) {}

Span::~Span() = default;

Run propagate(const Scenario& sc, const Settings& s, const Span& span, int k, double factor, bool progress) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double span_s = span.span_s();
  const ForceModel f = reduced_model(sc, s, span, k, factor);
  const SatelliteConfig& sat = sc.satellites[k];
  const Eigen::Vector3d r_other = sc.satellites[1 - k].r0_gcrf_m;
  const double angle = 2.0 * std::asin(std::min(1.0, (sat.r0_gcrf_m - r_other).norm() / (2.0 * sat.r0_gcrf_m.norm())));
  platform::Settings p = sat.platform;
  p.thruster.noise_N_rthz = 0;
  p.control_period_s = s.step_s;
  p.bandwidth_hz = std::min(p.bandwidth_hz, 0.25 / s.step_s);
  platform::State state = platform::initial_state(sat.body.mass_kg);
  const std::array<Eigen::Quaterniond, 2> nominal{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};

  auto pair_at = [&](const double* y) {
    PairState ps;
    ps.r_gcrf_m[k] = Eigen::Vector3d(y[0], y[1], y[2]);
    ps.v_gcrf_m_s[k] = Eigen::Vector3d(y[3], y[4], y[5]);
    ps.r_gcrf_m[1 - k] = partner_position(k, ps.r_gcrf_m[k], ps.v_gcrf_m_s[k], angle);
    ps.v_gcrf_m_s[1 - k] = ps.v_gcrf_m_s[k];
    return ps;
  };
  auto load = [&] {
    std::array<PlatformLoad, 2> l;
    l[k] = PlatformLoad::of(state, sat.body.mass_kg);
    return l;
  };
  auto rhs = [&](double t, const double* y, double* yd) {
    const auto a = f.accelerations(t, pair_at(y), nominal, load());
    for (int i = 0; i < 3; ++i) yd[i] = y[3 + i], yd[3 + i] = a[k][i];
  };
  auto control = [&](double t, const double* y, bool first) {
    if (!p.compensated()) return;
    const PairState ps = pair_at(y);
    const Eigen::Vector3d surface = f.surface_accelerations(t, ps, nominal)[k];
    platform::Measurement m;
    m.a_srf_m_s2 = state.reading_srf_m_s2(surface, sat.body.mass_kg);
    m.forward_sign = platform::forward_sign(attitude_x_gcrf(ps, k), ps.v_gcrf_m_s[k]);
    m.t_s = t;
    if (first) {  // settled on the first reading, which then holds that thrust
      state = platform::settled(p, state, m);
      m.a_srf_m_s2 = state.reading_srf_m_s2(surface, sat.body.mass_kg);
    }
    state = platform::control_step(p, state, m);
  };

  std::vector<double> y0{sat.r0_gcrf_m.x(), sat.r0_gcrf_m.y(), sat.r0_gcrf_m.z(), sat.v0_gcrf_m_s.x(), sat.v0_gcrf_m_s.y(), sat.v0_gcrf_m_s.z()};
  IntegratorSettings is;
  is.method = "adams";
  is.step_s = s.step_s;
  is.order = 12;
  Integrator integ(6, rhs, is, 0.0, y0);
  Run run;
  run.satellite = sat.name;
  run.c_d_factor = factor;
  Revolutions revs;
  Progress bar("lifetime " + sc.name + " " + sat.name + (factor != 1 ? " c_D x" + std::to_string(factor).substr(0, 4) : ""), span_s / julian_year_s,
               600.0);
  double impulse_Ns = 0;
  const long n_steps = static_cast<long>(std::floor(span_s / s.step_s));
  run.reason = Reason::max_years;
  run.end_t_s = static_cast<double>(n_steps) * s.step_s;
  for (long i = 0;; ++i) {
    const double t = static_cast<double>(i) * s.step_s;
    const double* y = integ.state().data();
    const Eigen::Vector3d r(y[0], y[1], y[2]);
    const frames::EarthRotation rot = f.rotation().at(t);
    const double h = frames::to_geodetic(rot.R_itrf_gcrf * r).height_m;
    if (revs.add(t, r.z(), y[5], h) && revs.mean_h().back() < s.floor_height_m) {
      run.reason = Reason::floor;
      run.end_t_s = t;
      break;
    }
    if (i >= n_steps) break;
    control(t, y, i == 0);
    if (state.empty_t_s >= 0) {
      run.reason = Reason::propellant;
      run.end_t_s = state.empty_t_s;
      break;
    }
    impulse_Ns += state.thrust_srf_N.norm() * s.step_s;
    const IntegratorStatus st = integ.advance_to(t + s.step_s);
    if (!st.ok())
      throw Error("lifetime " + sc.name + " " + sat.name + ": the propagator failed at t = " + std::to_string(integ.time()) + " s (height " +
                  std::to_string(h) + " m): " + st.message);
    if (progress) bar.update(t / julian_year_s);
    ++run.steps;
  }
  if (progress) bar.finish();
  run.revolution_t_s = revs.mid_t();
  run.mean_height_m = revs.mean_h();
  run.propellant_used_kg = state.propellant_used_kg;
  run.mean_thrust_N = run.end_t_s > 0 ? impulse_Ns / run.end_t_s : 0.0;
  run.wall_s = seconds_since(wall0);
  return run;
}

std::string summary_line(const Scenario& sc, const Run& nominal, const std::vector<Run>& sensitivity) {
  const Epoch epoch(sc.epoch_utc);
  std::string end = time::iso(epoch.utc_at(nominal.end_t_s), 0);
  if (!end.empty() && end.back() == 'Z') end.pop_back();
  std::string line = fmt::format("{} end_utc={} years={:.2f} reason={}", nominal.satellite, end,
                                 nominal.years(), reason_name(nominal.reason));
  for (const Run& r : sensitivity)
    line += fmt::format(" years_c_d_x{:.2f}={:.2f} reason_c_d_x{:.2f}={}", r.c_d_factor, r.years(), r.c_d_factor, reason_name(r.reason));
  return line;
}

std::string configuration(const Scenario& sc, const Settings& s, double span_s) {
  std::string factors;
  for (double f : s.c_d_factors) factors += fmt::format("{}{:.17g}", factors.empty() ? "" : ", ", f);
  std::string satellites;
  for (const std::string& name : s.satellites) satellites += (satellites.empty() ? "" : ", ") + name;
  return sc.resolved_yaml + fmt::format("# graceloop lifetime\nlifetime_run: {{floor_height_m: {:.17g}, max_years: {:.17g}, step_s: {:.17g}, "
                                        "gravity_degree: {}, c_d_factors: [{}], srp: {}, satellites: [{}], span_s: {:.17g}}}\n",
                                        s.floor_height_m, s.max_years, s.step_s, s.gravity_degree, factors, s.srp,
                                        satellites, span_s);
}

void write_lifetime_file(const std::filesystem::path& output, const Scenario& sc, const Settings& s, double span_s,
                         const std::vector<Run>& nominal, const std::vector<std::vector<Run>>& sensitivity) {
  namespace L = layout::lifetime;
  io::Writer w(output, io::make_provenance("lifetime", configuration(sc, s, span_s)));
  auto attr = [&w](const layout::Attribute& a, const auto& value) { w.attribute(a.object, a.name, value); };
  attr(L::scenario, sc.name);
  attr(L::floor_height_m, s.floor_height_m);
  attr(L::max_years, s.max_years);
  attr(L::step_s, s.step_s);
  attr(L::gravity_degree, static_cast<double>(s.gravity_degree));
  double wall_s = 0;
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    wall_s += nominal[i].wall_s;
    for (const Run& q : sensitivity[i]) wall_s += q.wall_s;
  }
  attr(L::wall_time_s, wall_s);
  const Epoch epoch(sc.epoch_utc);
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    const Run& r = nominal[i];
    const std::string& sat = r.satellite;
    auto whole = [&](const layout::Dataset& d, const std::vector<double>& v) { w.write(layout::at(d, sat), v, d.units, d.description); };
    whole(L::revolution_t_s, r.revolution_t_s);
    whole(L::mean_height_m, r.mean_height_m);
    const int k = sat == sc.satellites[0].name ? 0 : 1;
    whole(L::c_d, {sc.satellites[k].body.c_d});
    whole(L::end_t_s, {r.end_t_s});
    whole(L::years, {r.years()});
    whole(L::propellant_used_kg, {r.propellant_used_kg});
    whole(L::mean_thrust_N, {r.mean_thrust_N});
    std::vector<double> factors, years;
    std::string reasons;
    for (const Run& q : sensitivity[i]) {
      factors.push_back(q.c_d_factor);
      years.push_back(q.years());
      reasons += (reasons.empty() ? "" : ",") + reason_name(q.reason);
    }
    whole(L::sensitivity_c_d_factor, factors);
    whole(L::sensitivity_years, years);
    const std::string object = layout::at(L::reason.object, sat);
    w.attribute(object, L::reason.name, reason_name(r.reason));
    w.attribute(object, L::end_utc.name, time::iso(epoch.utc_at(r.end_t_s), 0));
    w.attribute(object, L::sensitivity_reasons.name, reasons);
  }
  w.commit();
}

}  // namespace graceloop::lifetime
