// The pair from mean elements (lib/dynamics/orbit_family, scenario section `orbit`): the
// derived state against Kozai's first-order theory, the mean elements re-derived by an
// independent propagation, the pair's geometry, the scenario keys, and the paper's state.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dynamics/orbit_family.hpp"
#include "dynamics/scenario.hpp"

namespace graceloop::dynamics {
namespace {

constexpr double deg = std::numbers::pi / 180.0;
constexpr double R_eq = constants::earth_equatorial_radius_grs80_m;

/// Osculating semi-major axis by vis-viva [m].
double semi_major_axis(const OrbitState& s, double gm) { return 1.0 / (2.0 / s.r_m.norm() - s.v_m_s.squaredNorm() / gm); }

// Guards the osculating-to-mean relation against Kozai 1959 (AJ 64, 367), first order in J2 for
// a circular mean orbit: a - a_mean = 3/2 J2 R^2 / a_mean sin^2(i) cos(2u), 9.6 km at 490 km
// polar. At u = 0, 45, 90 and 135 deg and i = 89 and 70 deg the derived state's osculating a
// agrees to 30 m (the first-order theory leaves O(J2) of the 9.6 km term, ~10-20 m, and the
// time average differs from Kozai's mean by as much; measured 22 m).
TEST(OrbitFamily, OsculatingSemiMajorAxisFollowsKozai) {
  const ZonalField f;
  const double a = R_eq + 490e3;
  double worst = 0;
  for (double i_deg : {89.0, 70.0})
    for (double u_deg : {0.0, 45.0, 90.0, 135.0}) {
      const OrbitState s = state_for_mean(a, i_deg * deg, 0.3, u_deg * deg, f);
      const double kozai = 1.5 * f.j2 * f.radius_m * f.radius_m / a * std::pow(std::sin(i_deg * deg), 2) * std::cos(2 * u_deg * deg);
      EXPECT_NEAR(semi_major_axis(s, f.gm_m3_s2) - a, kozai, 30.0) << "i " << i_deg << " u " << u_deg;
      worst = std::max(worst, std::abs(semi_major_axis(s, f.gm_m3_s2) - a - kozai));
    }
  std::printf("osculating a against Kozai's short-period term: worst %.2f m\n", worst);
}

// Guards the mean elements themselves with a second propagation written here: RK4 at 1 s (not
// the library's 5 s) of point mass plus J2, averaged by the rectangle rule over one draconic
// period (u back to its start): the mean a is the requested height plus the equatorial radius
// to 0.5 m, the mean inclination the requested one to 1e-6 rad, and the osculating
// eccentricity stays below 2e-3 (J2's forced oscillation), i.e. the orbit is circular in the mean.
TEST(OrbitFamily, MeanElementsReDerivedByAnotherPropagation) {
  const ZonalField f;
  const double a = R_eq + 400e3, inc = 70.0 * deg;
  OrbitState s = state_for_mean(a, inc, 1.0, 0.5, f);
  auto acc = [&f](const Eigen::Vector3d& r) {
    const double rn = r.norm(), zr = r.z() / rn;
    const double c = -1.5 * f.j2 * f.gm_m3_s2 * std::pow(f.radius_m, 2) / std::pow(rn, 5);
    Eigen::Vector3d a_j2(c * r.x() * (1 - 5 * zr * zr), c * r.y() * (1 - 5 * zr * zr), c * r.z() * (3 - 5 * zr * zr));
    return Eigen::Vector3d(-f.gm_m3_s2 / std::pow(rn, 3) * r + a_j2);
  };
  auto u_of = [](const OrbitState& x) {
    const Eigen::Vector3d h = x.r_m.cross(x.v_m_s), n = Eigen::Vector3d::UnitZ().cross(h).normalized();
    return std::atan2(x.r_m.dot(h.normalized().cross(n)), x.r_m.dot(n));
  };
  const double h = 1.0, u0 = u_of(s);
  double sum_a = 0, sum_i = 0, t = 0, max_e = 0, turned = 0, u_prev = u0;
  while (turned < 2 * std::numbers::pi) {
    const Eigen::Vector3d hv = s.r_m.cross(s.v_m_s);
    sum_a += h * semi_major_axis(s, f.gm_m3_s2);
    sum_i += h * std::acos(hv.z() / hv.norm());
    const Eigen::Vector3d e = ((s.v_m_s.squaredNorm() - f.gm_m3_s2 / s.r_m.norm()) * s.r_m - s.r_m.dot(s.v_m_s) * s.v_m_s) / f.gm_m3_s2;
    max_e = std::max(max_e, e.norm());
    const Eigen::Vector3d r = s.r_m, v = s.v_m_s;
    const Eigen::Vector3d k1r = v, k1v = acc(r);
    const Eigen::Vector3d k2r = v + h / 2 * k1v, k2v = acc(r + h / 2 * k1r);
    const Eigen::Vector3d k3r = v + h / 2 * k2v, k3v = acc(r + h / 2 * k2r);
    const Eigen::Vector3d k4r = v + h * k3v, k4v = acc(r + h * k3r);
    s = {r + h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r), v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)};
    t += h;
    const double u = u_of(s);
    turned += std::remainder(u - u_prev, 2 * std::numbers::pi);
    u_prev = u;
  }
  std::printf("re-derived mean: a %+.3f m, i %+.2e rad, max e %.2e, period %.2f s\n", sum_a / t - a, sum_i / t - inc, max_e, t);
  EXPECT_NEAR(sum_a / t, a, 0.5);
  EXPECT_NEAR(sum_i / t, inc, 1e-6);
  EXPECT_LT(max_e, 2e-3);
  EXPECT_NEAR(t, mean_elements(state_for_mean(a, inc, 1.0, 0.5, f), f).period_s, 1.5);
}

// Guards the pair: B trails A by the separation along the track (the chord 2 a sin(s/2a) to
// 0.5 %, B behind A's velocity), both in GCRF at the mean height, and the rotation from the
// true equator of date is ERFA's (orthonormal, ~0.05 deg from the identity in 2008).
TEST(OrbitFamily, PairTrailsBySeparation) {
  const MeanOrbit o{490e3, 89.0, 20.0, 30.0, 220e3};
  const auto tt = time::to_tt(time::parse_utc("2008-01-08T00:00:00"));
  const auto p = pair_states_gcrf(o, tt);
  const double a = R_eq + o.height_m;
  EXPECT_NEAR((p[0].r_m - p[1].r_m).norm(), 2 * a * std::sin(o.separation_m / (2 * a)), 0.005 * o.separation_m);
  EXPECT_LT((p[1].r_m - p[0].r_m).dot(p[0].v_m_s), 0.0);
  const Eigen::Matrix3d q = gcrf_to_cirs(tt);
  EXPECT_LT((q * q.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  const double tilt = std::acos(q(2, 2)) / deg;
  EXPECT_GT(tilt, 0.02);
  EXPECT_LT(tilt, 0.1);
}

std::string scenario(const std::string& orbit, const std::string& state_a = "") {
  return "name: family\nepoch_utc: '2008-01-08T00:00:00'\nspan_days: 0.1\noutput_step_s: 10\n" + orbit +
         "satellites:\n  A:\n    surface: {area_m2: 1.0}\n" + state_a + "  B:\n    surface: {area_m2: 1.0}\n"
         "forces:\n  gravity: {model: point_mass}\n  sun: {enabled: false}\n  moon: {enabled: false}\n  drag: {enabled: false}\n"
         "  srp: {enabled: false}\nearth_rotation: {model: uniform}\nattitude: {enabled: false}\n";
}

// Guards the scenario keys: the section orbit gives both satellites' states (those of
// pair_states_gcrf), records them in the resolved config, accepts them given again, and
// refuses a different state or a height outside the range, naming the key.
TEST(OrbitFamily, ScenarioSectionGivesTheStates) {
  const std::string orbit = "orbit: {height_m: 400000, inclination_deg: 70, separation_m: 100000}\n";
  const Scenario sc = read_scenario(config::Node::from_string(scenario(orbit), "family.yaml"));
  const auto p = pair_states_gcrf({400e3, 70.0, 0.0, 0.0, 100e3}, time::to_tt(sc.epoch_utc));
  EXPECT_EQ(sc.satellites[0].r0_gcrf_m, p[0].r_m);
  EXPECT_EQ(sc.satellites[1].v0_gcrf_m_s, p[1].v_m_s);
  EXPECT_NE(sc.resolved_yaml.find("r_gcrf_m"), std::string::npos);
  auto text = [](const Eigen::Vector3d& v) {
    char b[200];
    std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
    return std::string(b);
  };
  const std::string again = "    r_gcrf_m: " + text(p[0].r_m) + "\n    v_gcrf_m_s: " + text(p[0].v_m_s) + "\n";
  EXPECT_EQ(read_scenario(config::Node::from_string(scenario(orbit, again), "again.yaml")).satellites[0].r0_gcrf_m, p[0].r_m);
  const std::string other = "    r_gcrf_m: [7.0e6, 0, 0]\n    v_gcrf_m_s: [0, 7.5e3, 0]\n";
  try {
    read_scenario(config::Node::from_string(scenario(orbit, other), "other.yaml"));
    ADD_FAILURE() << "a state different from the section orbit's was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r_gcrf_m"), std::string::npos) << e.what();
  }
  try {
    read_scenario(config::Node::from_string(scenario("orbit: {height_m: 50000}\n"), "low.yaml"));
    ADD_FAILURE() << "a 50 km orbit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("orbit.height_m"), std::string::npos) << e.what();
  }
}

// Guards what docs/orbit.md states about Leipner et al.'s initial states (shared/design.md):
// in the mean they are a pair at 461.8 km (their osculating height at the epoch is 490 km),
// inclination 89.01 deg, with a mean eccentricity of 2.5e-3 (not the circular orbit a family
// member has).
TEST(OrbitFamily, PaperStateInTheMean) {
  const auto tt = time::to_tt(time::parse_utc("2008-01-08T00:00:00"));
  const Eigen::Matrix3d q = gcrf_to_cirs(tt);
  const OrbitState a{q * Eigen::Vector3d(1.04106912e6, 3.37233841e6, -5.87039994e6), q * Eigen::Vector3d(1.68961e3, 6.30209e3, 3.93698e3)};
  const OrbitState b{q * Eigen::Vector3d(1.09381033e6, 3.57174758e6, -5.74121787e6), q * Eigen::Vector3d(1.64626e3, 6.16464e3, 4.16732e3)};
  const MeanElements ma = mean_elements(a), mb = mean_elements(b);
  std::printf("paper A: mean height %.1f km, inclination %.4f deg, e (%.2e, %.2e); B: %.1f km, %.4f deg\n", (ma.a_m - R_eq) / 1e3,
              ma.inclination_rad / deg, ma.ex, ma.ey, (mb.a_m - R_eq) / 1e3, mb.inclination_rad / deg);
  EXPECT_NEAR((ma.a_m - R_eq) / 1e3, 461.8, 0.1);
  EXPECT_NEAR(ma.inclination_rad / deg, 89.01, 0.01);
  EXPECT_NEAR(std::hypot(ma.ex, ma.ey), 2.5e-3, 0.1e-3);
  EXPECT_NEAR(mb.a_m, ma.a_m, 100.0);
}

}  // namespace
}  // namespace graceloop::dynamics
