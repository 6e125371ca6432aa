// Scenario reading and model preparation (see scenario.hpp).
#include "dynamics/scenario.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

#include "core/constants.hpp"
#include "core/datadir.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/inertia.hpp"
#include "frames/eop.hpp"
#include "geometry/lut.hpp"
#include "dynamics/orbit_family.hpp"
#include "geometry/shape.hpp"
#include "time/leap_seconds.hpp"

namespace graceloop::dynamics {

namespace {

Eigen::Vector3d vector3(const config::Node& n, const std::string& key, const std::string& unit, const std::string& what,
                        std::optional<Eigen::Vector3d> fallback = std::nullopt) {
  std::vector<double> v;
  if (fallback)
    v = n.get<std::vector<double>>(key, {(*fallback)[0], (*fallback)[1], (*fallback)[2]}, unit, what);
  else
    v = n.require<std::vector<double>>(key, unit, what);
  if (n.documenting()) return Eigen::Vector3d::Zero();
  if (v.size() != 3) n.fail(key, "expected 3 values [x, y, z], got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d read_inertia(const config::Node& n, const std::optional<Eigen::Matrix3d>& shape) {
  Eigen::Matrix3d d = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(constants::standard_shape::inertia_kg_m2);
  if (shape) d = *shape;
  auto I = n.child_or_empty("inertia_kg_m2", "inertia tensor about the centre of mass, SRF axes (default: the shape's, else Leipner et al.'s standard shape)");
  double xx = I.get<double>("xx", d(0, 0), "kg m^2", "Ixx", config::positive);
  double yy = I.get<double>("yy", d(1, 1), "kg m^2", "Iyy", config::positive);
  double zz = I.get<double>("zz", d(2, 2), "kg m^2", "Izz", config::positive);
  double xy = I.get<double>("xy", d(0, 1), "kg m^2", "Ixy (tensor element)");
  double xz = I.get<double>("xz", d(0, 2), "kg m^2", "Ixz");
  double yz = I.get<double>("yz", d(1, 2), "kg m^2", "Iyz");
  I.finish();
  Eigen::Matrix3d m;
  m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  if (!n.documenting())
    if (auto problem = inertia_problem(m)) n.fail("inertia_kg_m2", "is not a physical inertia tensor: " + *problem);
  return m;
}

SurfaceModel from_table(std::shared_ptr<const geometry::ForceTable> table) {
  auto convert = [](const geometry::ForceCoefficients& c) {
    return SurfaceCoefficients{c.force_srf_m2, c.torque_srf_m3, c.projected_area_m2};
  };
  SurfaceModel m;
  m.name = "lut " + table->shape_name();
  m.drag = [table, convert](const Eigen::Vector3d& d) { return convert(table->drag(d)); };
  m.srp = [table, convert](const Eigen::Vector3d& d) { return convert(table->srp(d)); };
  return m;
}

/// The surface model a SurfaceSpec states: the work reading the scenario leaves undone.
SurfaceModel build_surface(const SurfaceSpec& spec) {
  using Kind = SurfaceSpec::Kind;
  if (spec.kind == Kind::cannonball) return SurfaceModel::cannonball(spec.area_m2, spec.c_r, spec.cp_offset_m);
  if (spec.kind == Kind::table) return from_table(std::make_shared<const geometry::ForceTable>(geometry::ForceTable::load(spec.file)));
  const geometry::RayTracedForces model(geometry::load_shape(spec.file), spec.lut.sample_spacing_m);
  return from_table(std::make_shared<const geometry::ForceTable>(geometry::ForceTable::build_logged(model, spec.lut)));
}

std::filesystem::path relative_to(const config::Node& n, const std::string& f) {
  std::filesystem::path p(f);
  if (p.is_absolute()) return p;
  return std::filesystem::path(n.file()).parent_path() / p;
}

/// Refuses an initial state that is not a satellite in a bound low orbit: the distance from
/// the geocentre between 100 km above the equatorial radius and 100 000 km, and negative
/// two-body energy v^2/2 - GM/r (GM of EGM2008, radius of GRS80); NaN and infinity fail too.
void check_initial_state(const config::Node& n, const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& v_gcrf_m_s) {
  constexpr double gm_m3_s2 = constants::gm_earth_egm2008_m3_s2, radius_m = constants::earth_equatorial_radius_grs80_m;
  const double r = r_gcrf_m.norm(), v = v_gcrf_m_s.norm();
  if (!(r >= radius_m + 100e3 && r <= 1e8))
    n.fail("r_gcrf_m", "|r| = " + std::to_string(r) + " m, expected a distance between " + std::to_string(radius_m + 100e3) +
                           " m (100 km altitude) and 1e8 m");
  const double energy = 0.5 * v * v - gm_m3_s2 / r;
  if (!(energy < 0))
    n.fail("v_gcrf_m_s", "|v| = " + std::to_string(v) + " m/s at |r| = " + std::to_string(r) +
                             " m is not a bound orbit (v^2/2 - GM/r = " + std::to_string(energy) +
                             " J/kg, expected < 0; escape speed " + std::to_string(std::sqrt(2 * gm_m3_s2 / r)) + " m/s)");
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// Refuses a scenario whose orbit implies more work than the limits (scenario.hpp), counted
/// from the span, steps and rates before anything runs; names the key whose term dominates.
void check_work(const Scenario& sc, const config::Node& root, const config::Node& integrator, const config::Node& attitude,
                const config::Node& controller) {
  const std::string span = " over " + number_text(sc.span_s / time::seconds_per_day) + " d";
  const double per_step = sc.integrator.method == "adams" ? 2.0 / sc.integrator.step_s : 0.0, per_row = 1.0 / sc.output_step_s;
  const double evaluations = sc.span_s * (per_step + per_row);
  if (evaluations > max_force_evaluations) {
    const std::string problem = "the orbit needs about " + number_text(evaluations) + " force-model evaluations (" +
                                (per_step > 0 ? "2 per " + number_text(sc.integrator.step_s) + " s step and " : "") + "1 per " +
                                number_text(sc.output_step_s) + " s output" + span + "); at most " +
                                number_text(max_force_evaluations) + " are accepted (about 9 h of one core; docs/faults.md)";
    if (per_step > per_row) integrator.fail("step_s", problem);
    root.fail("output_step_s", problem);
  }
  if (!sc.attitude.enabled) return;
  const double rate_hz = sc.satellites[0].pid.rate_hz, substeps = sc.attitude.substeps;
  const double steps = 2.0 * sc.span_s * rate_hz * substeps;
  if (steps > max_attitude_steps) {
    const std::string problem = "the attitude needs about " + number_text(steps) + " RK4 steps (2 satellites x " +
                                number_text(rate_hz) + " Hz x " + number_text(substeps) + " substeps" + span +
                                "); at most " + number_text(max_attitude_steps) +
                                " are accepted (about 8 h of one core; docs/faults.md)";
    if (substeps > rate_hz) attitude.fail("substeps", problem);
    controller.fail("rate_hz", problem);
  }
}

/// The section orbit, when given: the pair's states from mean elements (orbit_family.hpp).
std::optional<std::array<OrbitState, 2>> read_mean_orbit(const config::Node& root, const time::TimeUTC& epoch_utc) {
  if (!root.documenting() && !root.has("orbit")) return std::nullopt;
  const auto o = root.child_or_empty("orbit", "the pair by mean elements instead of the satellites' r_gcrf_m and v_gcrf_m_s "
                                              "(dynamics/orbit_family.hpp: time averages over a draconic revolution in the J2 field, "
                                              "true equator of date)");
  MeanOrbit m;
  m.height_m = o.get<double>("height_m", m.height_m, "m", "mean semi-major axis minus the equatorial radius (GRS80 6378137 m)",
                             config::within(150e3, 3000e3, "a low Earth orbit"));
  m.inclination_deg = o.get<double>("inclination_deg", m.inclination_deg, "deg", "mean inclination to the true equator of date",
                                    config::within(1, 179, "an inclined orbit has a node"));
  m.raan_deg = o.get<double>("raan_deg", m.raan_deg, "deg", "right ascension of the ascending node from the CIO at the epoch (osculating)");
  m.arg_latitude_deg = o.get<double>("arg_latitude_deg", m.arg_latitude_deg, "deg", "argument of latitude of A at the epoch (osculating)");
  m.separation_m = o.get<double>("separation_m", m.separation_m, "m", "along-track arc from A (leading) back to B at the mean radius",
                                 config::within(1, 2000e3, "a pair in one orbit"));
  o.finish();
  if (root.documenting()) return std::nullopt;
  const auto pair = pair_states_gcrf(m, time::to_tt(epoch_utc));
  spdlog::info("orbit: mean height {:.1f} km, inclination {:.4f} deg, separation {:.1f} km: A r_gcrf_m [{:.3f}, {:.3f}, {:.3f}], B r_gcrf_m [{:.3f}, "
               "{:.3f}, {:.3f}]",
               m.height_m / 1e3, m.inclination_deg, m.separation_m / 1e3, pair[0].r_m.x(), pair[0].r_m.y(), pair[0].r_m.z(), pair[1].r_m.x(),
               pair[1].r_m.y(), pair[1].r_m.z());
  return pair;
}

SatelliteConfig read_satellite(const config::Node& n, const std::string& name, const config::Node& attitude_node,
                               const std::optional<OrbitState>& derived) {
  SatelliteConfig s;
  s.name = name;
  s.body.name = name;
  const std::string shape = n.get<std::string>("shape", "", "", "shape file (configs/shapes/*.yaml, relative to the scenario file): its LUT is built at start-up; empty: 'lut' or the simple 'surface'");
  const std::string lut = n.get<std::string>("lut", "", "", "force lookup table from `graceloop lut build` (HDF5, relative to the scenario file); mass, inertia and c_D default to its shape's");
  s.surface.lut.resolution_deg = n.get<double>("lut_resolution_deg", s.surface.lut.resolution_deg, "deg",
                                               "grid step of the LUT built from 'shape' (must divide 180)", geometry::resolution_problem);
  if (!shape.empty() && !lut.empty()) n.fail("lut", "give either 'shape' or 'lut', not both");
  // What the shape or table states of the body: mass properties and c_D (the defaults below).
  std::optional<geometry::TableBody> stated;
  if (!n.documenting() && !lut.empty()) {
    s.surface.kind = SurfaceSpec::Kind::table;
    s.surface.file = relative_to(n, lut);
    if (!std::filesystem::exists(s.surface.file))
      n.fail("lut", "file " + s.surface.file.string() + " does not exist (build it with `graceloop lut build`)");
    stated = geometry::read_table_body(s.surface.file);
  }
  if (!n.documenting() && !shape.empty()) {
    s.surface.kind = SurfaceSpec::Kind::shape;
    s.surface.file = relative_to(n, shape);
    if (!std::filesystem::exists(s.surface.file)) n.fail("shape", "file " + s.surface.file.string() + " does not exist");
    const geometry::Shape body = geometry::load_shape(s.surface.file);
    stated = geometry::TableBody{body.name(), body.mass(), body.drag_coefficient()};
  }
  s.surface_source = s.surface.file.string();
  const double mass0 = stated ? stated->mass.mass_kg : constants::standard_shape::mass_kg;
  const double cd0 = stated && stated->drag_coefficient > 0 ? stated->drag_coefficient : constants::standard_shape::c_d;
  s.body.c_d = n.get<double>("c_d", cd0, "1", "drag coefficient (default: the shape's, else the standard shape's 2.25)", config::positive);
  s.body.mass_kg = n.get<double>("mass_kg", mass0, "kg", "mass (default: the shape's, else Leipner et al.'s standard shape)", config::positive);
  s.body.inertia_kg_m2 = read_inertia(n, stated ? std::optional<Eigen::Matrix3d>(stated->mass.inertia_kg_m2) : std::nullopt);
  auto surf = n.child_or_empty("surface", "simple surface model used when neither shape nor lut is given");
  const std::string model = surf.get<std::string>("model", "cannonball", "", "cannonball", config::one_of({"cannonball"}));
  const double area = surf.get<double>("area_m2", 1.0, "m^2", "cross-sectional area", config::positive);
  const double c_r = surf.get<double>("c_r", 1.3, "1", "radiation pressure coefficient", config::non_negative);
  const Eigen::Vector3d cp = vector3(surf, "cp_offset_m", "m", "centre of pressure relative to the centre of mass, SRF", Eigen::Vector3d::Zero());
  surf.finish();
  if (s.surface.kind == SurfaceSpec::Kind::cannonball) {
    s.surface.area_m2 = area;
    s.surface.c_r = c_r;
    s.surface.cp_offset_m = cp;
    s.surface_source = model;
  }
  if (derived) {
    // The state the section orbit gives is the default (and so recorded in the resolved
    // config); a given state must be that one (a resolved config read again).
    const Eigen::Vector3d r = vector3(n, "r_gcrf_m", "m", "initial position in GCRF", derived->r_m);
    const Eigen::Vector3d v = vector3(n, "v_gcrf_m_s", "m/s", "initial velocity in GCRF", derived->v_m_s);
    if ((r - derived->r_m).norm() > 1e-3) n.fail("r_gcrf_m", "differs from the state the scenario's section orbit gives; give one of them");
    if ((v - derived->v_m_s).norm() > 1e-6) n.fail("v_gcrf_m_s", "differs from the state the scenario's section orbit gives; give one of them");
    s.r0_gcrf_m = derived->r_m;
    s.v0_gcrf_m_s = derived->v_m_s;
  } else {
    s.r0_gcrf_m = vector3(n, "r_gcrf_m", "m", "initial position in GCRF (Leipner et al.'s table; or the scenario's section orbit)");
    s.v0_gcrf_m_s = vector3(n, "v_gcrf_m_s", "m/s", "initial velocity in GCRF");
  }
  if (!n.documenting()) check_initial_state(n, s.r0_gcrf_m, s.v0_gcrf_m_s);
  const auto platform = n.child_or_empty("platform", "free flight or drag compensation (platform/platform.hpp, docs/orbit.md)");
  s.platform = platform::read_settings(platform);
  if (!n.documenting() && s.platform.propellant_kg >= s.body.mass_kg)
    platform.fail("propellant_kg", "value " + std::to_string(s.platform.propellant_kg) + " kg is not less than the satellite's mass " +
                                       std::to_string(s.body.mass_kg) + " kg");
  n.finish();
  s.pid = attitude::read_pid_settings(attitude_node, s.body.inertia_kg_m2);
  return s;
}


/// The central field, then each registered kind from its section forces.<name>.
void read_forces(const config::Node& f, Scenario& sc) {
  ForceSections sections = ForceSections::read(f);
  f.finish();
  sc.gravity = std::move(sections.gravity);
  sc.forces = std::move(sections.forces);
  sc.corrections = std::move(sections.corrections);
  if (sections.shadow) sc.shadow = *sections.shadow;
}

}  // namespace

Scenario read_scenario(const std::filesystem::path& file) { return read_scenario(config::Node::load_file(file.string())); }

Scenario read_scenario(const config::Node& root) {
  Scenario sc;
  sc.file = root.file();
  sc.name = root.require<std::string>("name", "", "scenario name (output file names and logs)", config::plain_name);
  sc.epoch_location = root.location("epoch_utc");
  std::string epoch = root.get<std::string>("epoch_utc", "2008-01-08T00:00:00", "", "start epoch (UTC, ISO 8601)");
  sc.epoch_utc = root.documenting() ? time::TimeUTC() : time::parse_utc(epoch, sc.file.string() + ": epoch_utc");
  sc.span_location = root.location("span_days");
  sc.span_s = root.get<double>("span_days", default_span_days, "d", "simulated span (at most 3660 d)",
                               [](const double& v) -> std::optional<std::string> {
                                 if (!(v > 0 && v <= 3660)) return "must be > 0 and <= 3660 d (ten years)";
                                 return std::nullopt;
                               }) * time::seconds_per_day;
  sc.output_step_s = root.get<double>("output_step_s", default_output_step_s, "s", "output sampling step", config::positive);

  auto att = root.child_or_empty("attitude", "attitude dynamics and LoS control");
  sc.attitude.enabled = att.get<bool>("enabled", true, "", "integrate the attitude (off: exact LoS reference attitude)");
  auto ctrl = att.child_or_empty("controller", "PID controller of the LoS pointing");
  auto torques = att.child_or_empty("torques", "disturbance torques");
  for (const ForceKind& kind : force_kinds())
    if (!kind.torque_description.empty() && !torques.get<bool>(std::string(kind.name), true, "", std::string(kind.torque_description)))
      sc.attitude.torques_off.emplace_back(kind.name);
  sc.attitude.gravity_gradient_torque = torques.get<bool>("gravity_gradient", true, "", "gravity-gradient torque");
  torques.finish();
  sc.attitude.couple_to_orbit = att.get<bool>("couple_to_orbit", true, "", "orbit drag/SRP use the latest pointing error (else the pure LoS reference)");
  sc.attitude.unload_threshold_N_m_s = att.get<double>("unload_threshold_N_m_s", 4.0, "N m s",
      "wheel momentum |h_w| at which a tick dumps it to zero (ideal thruster impulse; counted); 0: never", config::non_negative);
  sc.attitude.substeps = att.get<int>("substeps", 1, "1",
                                      "RK4 steps per controller period; span x rate_hz x substeps x 2 satellites at most 4e9 "
                                      "(about 8 h of one core; the ten-year default needs 6.3e8; docs/faults.md)",
                                      config::positive_int);
  sc.attitude.initial_error_rad = vector3(att, "initial_error_rad", "rad", "initial pointing error (SRF rotation vector)", Eigen::Vector3d::Zero());
  sc.attitude.initial_rate_offset_rad_s = vector3(att, "initial_rate_offset_rad_s", "rad/s", "initial rate minus the LoS reference rate (SRF)", Eigen::Vector3d::Zero());

  auto sats = root.child("satellites", "the two satellites A and B");
  const std::optional<std::array<OrbitState, 2>> pair = read_mean_orbit(root, sc.epoch_utc);
  sc.satellites[0] = read_satellite(sats.child("A", "satellite A (leading)"), "A", ctrl, pair ? std::optional((*pair)[0]) : std::nullopt);
  sc.satellites[1] = read_satellite(sats.child("B", "satellite B"), "B", ctrl, pair ? std::optional((*pair)[1]) : std::nullopt);
  sats.finish();
  ctrl.finish();
  att.finish();
  sc.attitude.controller_period_s = 1.0 / sc.satellites[0].pid.rate_hz;

  read_forces(root.child_or_empty("forces", "force models"), sc);

  auto rot = root.child_or_empty("earth_rotation", "GCRF <-> ITRF rotation");
  sc.rotation = RotationConfig::read(rot);
  rot.finish();

  auto in = root.child_or_empty("integrator", "orbit integrator settings (docs/orbit.md)");
  sc.integrator.method = in.get<std::string>("method", "adams", "",
                                             "adams (fixed-step Adams-Bashforth-Moulton PECE) or cvode (SUNDIALS CVODE, variable step and order)",
                                             config::one_of({"adams", "cvode"}));
  sc.integrator.step_s = in.get<double>(
      "step_s", 5.0, "s",
      "adams: fixed step, 0.1..30 s (at 5 s the truncation error is already below round-off, docs/orbit.md, so smaller "
      "steps only cost; the error grows as h^13: 0.1 m after half a day at 30 s, 64 m at 60 s); with the span at most "
      "1e9 force evaluations, 2 per step and 1 per output row (about 9 h of one core; docs/faults.md)",
      config::within(0.1, 30.0, "s"));
  sc.integrator.order = in.get<int>("order", 12, "1", "adams: back values k (predictor order k, corrector k + 1; 2..16)",
                                    config::positive_int);
  if (sc.integrator.order < 2 || sc.integrator.order > 16)
    in.fail("order", "value " + std::to_string(sc.integrator.order) + " must be in 2..16");
  sc.integrator.relative_tolerance = in.get<double>("relative_tolerance", 1e-14, "1", "cvode: rtol", config::positive);
  double atol_r = in.get<double>("absolute_position_m", 1e-8, "m", "cvode: atol of positions", config::positive);
  double atol_v = in.get<double>("absolute_velocity_m_s", 1e-11, "m/s", "cvode: atol of velocities", config::positive);
  sc.integrator.max_order = in.get<int>("max_order", 12, "1", "cvode: Adams maximum order (1..12)", config::positive_int);
  sc.integrator.max_step_s = in.get<double>("max_step_s", 0.0, "s", "cvode: maximum internal step (0: no limit)", config::non_negative);
  in.finish();
  if (sc.integrator.max_order > 12) in.fail("max_order", "value " + std::to_string(sc.integrator.max_order) + " must be <= 12");
  sc.integrator.absolute_tolerance.clear();
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 3; ++i) sc.integrator.absolute_tolerance.push_back(atol_r);
    for (int i = 0; i < 3; ++i) sc.integrator.absolute_tolerance.push_back(atol_v);
  }

  auto ck = root.child_or_empty("checkpoint", "checkpoints (and integrator restarts) for --resume");
  sc.checkpoint_interval_s = ck.get<double>("interval_h", 24.0, "h", "simulated time between checkpoints; the integrator restarts there (0: never)",
                                            config::non_negative) * 3600.0;
  ck.finish();

  // Sections of other stages pass through unread.
  root.child_or_empty("noise", "read by the noise stage");
  root.child_or_empty("gfr", "read by the gravity-recovery stage");
  root.child_or_empty("lut", "read by the lut stage");
  root.child_or_empty("lifetime", "read by graceloop lifetime");
  root.finish();

  if (!root.documenting()) {
    check_work(sc, root, in, att, ctrl);
    double period = sc.attitude.enabled ? sc.attitude.controller_period_s : sc.output_step_s;
    auto multiple = [](double a, double b) { double r = a / b; return std::abs(r - std::round(r)) < 1e-9 && r >= 1 - 1e-9; };
    if (!multiple(sc.output_step_s, period))
      root.fail("output_step_s", fmt::format("value {:g} must be a whole multiple of the controller period {:g} s",
                                             sc.output_step_s, period));
    if (!multiple(sc.span_s, sc.output_step_s)) root.fail("span_days", "the span must be a whole multiple of output_step_s");
    if (sc.checkpoint_interval_s > 0 && !multiple(sc.checkpoint_interval_s, sc.output_step_s))
      ck.fail("interval_h", "must be a whole multiple of output_step_s");
    if (sc.satellites[0].pid.rate_hz != sc.satellites[1].pid.rate_hz) ctrl.fail("rate_hz", "both satellites share the rate");
    for (const SatelliteConfig& s : sc.satellites)
      if (s.platform.compensated() && !multiple(s.platform.control_period_s, period))
        sats.child(s.name, "").child("platform", "").fail(
            "control_period_s", fmt::format("value {:g} must be a whole multiple of the controller period {:g} s", s.platform.control_period_s, period));
  }
  sc.resolved_yaml = root.resolved_yaml();
  sc.config_hash = sha256_hex(sc.resolved_yaml);
  return sc;
}

std::array<SatelliteBody, 2> build_bodies(const Scenario& sc) {
  std::array<SatelliteBody, 2> bodies{sc.satellites[0].body, sc.satellites[1].body};
  bodies[0].surface = build_surface(sc.satellites[0].surface);
  const bool same = sc.satellites[1].surface == sc.satellites[0].surface;
  bodies[1].surface = same ? bodies[0].surface : build_surface(sc.satellites[1].surface);
  return bodies;
}

ForceModel prepare_models(const Scenario& sc) {
  const Gravitation g(sc.gravity, sc.rotation, sc.epoch_utc, sc.span_s, sc.epoch_location);
  std::vector<std::unique_ptr<const FieldCorrection>> corrections = g.build(sc.corrections);
  std::vector<std::unique_ptr<const ForceTerm>> terms;
  if (sc.gravity.enabled || !corrections.empty())
    terms.push_back(central_field_term(g.field(), std::move(corrections), sc.gravity.enabled, sc.gravity.correction_step_s, g.instants()));
  for (const auto& [name, build] : sc.forces) terms.push_back(build(g.context()));
  return ForceModel(g.epoch(), g.rotation(), g.field(), std::move(terms), sc.shadow, build_bodies(sc), g.sun_moon());
}

}  // namespace graceloop::dynamics
