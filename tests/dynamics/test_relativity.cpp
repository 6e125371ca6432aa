// Tests of the relativistic corrections (lib/dynamics/forces/relativity.cpp, IERS Conventions
// 2010 eq. 10.12) against the secular effects general relativity predicts in closed form:
// Einstein's periapsis advance (Schwarzschild), the Lense-Thirring node rate, and the de Sitter
// (geodetic) precession of the geocentric frame, 19.2 mas/yr (Bertotti, Ciufolini & Bender
// 1987, Phys. Rev. Lett. 58, 1062). Each orbit: a point-mass Earth and one term only.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <spdlog/fmt/fmt.h>

#include <cmath>

#include "core/constants.hpp"
#include "dynamics/scenario.hpp"
#include "dynamics/simulation.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "testing/testing.hpp"

using namespace graceloop;
using namespace graceloop::dynamics;

namespace {

constexpr double kGM = constants::gm_earth_egm2008_m3_s2;
constexpr double kC2 = constants::speed_of_light_m_s * constants::speed_of_light_m_s;

/// An eccentric orbit (perigee 6900 km, e = 0.108, inclination 60 deg) for A, and B 0.03 rad
/// behind it on the same orbit; point-mass Earth, uniform rotation, one relativity term.
std::string scenario(const std::string& term) {
  const double i = M_PI / 3, v = 8000.0;
  auto state = [&](double phase) {
    const Eigen::Vector3d r(6.9e6 * std::cos(phase), 6.9e6 * std::sin(phase) * std::cos(i), 6.9e6 * std::sin(phase) * std::sin(i));
    const Eigen::Vector3d w(-v * std::sin(phase), v * std::cos(phase) * std::cos(i), v * std::cos(phase) * std::sin(i));
    return fmt::format("r_gcrf_m: [{:.17g}, {:.17g}, {:.17g}]\n    v_gcrf_m_s: [{:.17g}, {:.17g}, {:.17g}]", r.x(), r.y(), r.z(),
                       w.x(), w.y(), w.z());
  };
  return "name: relativity\nspan_days: 1\noutput_step_s: 10\nattitude: {enabled: false}\n"
         "satellites:\n  A:\n    surface: {area_m2: 1.0}\n    " + state(0.0) + "\n  B:\n    surface: {area_m2: 1.0}\n    " + state(-0.03) +
         "\nforces:\n  gravity: {model: point_mass}\n  sun: {enabled: false}\n  moon: {enabled: false}\n  drag: {enabled: false}\n"
         "  srp: {enabled: false}\n  relativity: {enabled: true, schwarzschild: " + std::string(term == "schwarzschild" ? "true" : "false") +
         ", lense_thirring: " + (term == "lense_thirring" ? "true" : "false") + ", de_sitter: " + (term == "de_sitter" ? "true" : "false") +
         "}\nearth_rotation: {model: uniform}\n";
}

struct Track {
  std::vector<double> t, r, v;  // satellite A, GCRF
};

Track fly(const std::string& term) {
  Scenario sc = read_scenario(config::Node::from_string(scenario(term), "relativity.yaml"));
  ForceModel f = prepare_models(sc);
  RunOptions opt;
  opt.output = test::temp_dir("relativity_" + term) / "orbit.h5";
  opt.progress = false;
  EXPECT_TRUE(run_simulation(sc, f, opt).completed);
  io::Reader rd(opt.output);
  namespace L = layout::orbit;
  return {rd.read(layout::path(L::t_tt_s)).values, rd.read(layout::at(L::r_gcrf_m, "A")).values,
          rd.read(layout::at(L::v_gcrf_m_s, "A")).values};
}

Eigen::Vector3d at3(const std::vector<double>& v, std::size_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

/// An angle of the osculating orbit at each perigee passage (r.v from - to +), linearly
/// interpolated between the bracketing samples: at the same phase every revolution, the
/// periodic part of the perturbation repeats and differences are the secular change.
template <class Angle>
std::vector<double> at_perigees(const Track& o, Angle angle) {
  std::vector<double> out;
  for (std::size_t i = 1; i < o.t.size(); ++i) {
    const double a = at3(o.r, i - 1).dot(at3(o.v, i - 1)), b = at3(o.r, i).dot(at3(o.v, i));
    if (!(a < 0 && b >= 0)) continue;
    const double f = -a / (b - a);
    out.push_back((1 - f) * angle(at3(o.r, i - 1), at3(o.v, i - 1)) + f * angle(at3(o.r, i), at3(o.v, i)));
  }
  return out;
}

/// Semi-major axis and eccentricity of the osculating Kepler orbit at the start.
std::pair<double, double> elements(const Track& o) {
  const Eigen::Vector3d r = at3(o.r, 0), v = at3(o.v, 0), h = r.cross(v);
  return {1.0 / (2.0 / r.norm() - v.squaredNorm() / kGM), (v.cross(h) / kGM - r.normalized()).norm()};
}

}  // namespace

// Guards the Schwarzschild term: the perigee advances by 6 pi GM/(c^2 a (1 - e^2)) per
// revolution (Einstein 1915; beta = gamma = 1), measured from the Laplace-Runge-Lenz vector at
// each perigee passage over a day (15 revolutions, 1.2e-8 rad each).
TEST(Relativity, SchwarzschildAdvancesThePerigeeAsEinsteinPredicts) {
  const Track o = fly("schwarzschild");
  const Eigen::Vector3d h0 = at3(o.r, 0).cross(at3(o.v, 0)).normalized();
  const Eigen::Vector3d p0 = at3(o.r, 0).normalized(), q0 = h0.cross(p0);
  const auto omega = at_perigees(o, [&](const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
    const Eigen::Vector3d e = v.cross(r.cross(v)) / kGM - r.normalized();
    return std::atan2(e.dot(q0), e.dot(p0));
  });
  ASSERT_GE(omega.size(), 10u);
  const auto [a, e] = elements(o);
  const double per_revolution = (omega.back() - omega.front()) / static_cast<double>(omega.size() - 1);
  const double einstein = 6 * M_PI * kGM / (kC2 * a * (1 - e * e));
  std::printf("perigee advance: simulated %.6e rad/rev, Einstein %.6e rad/rev, ratio %.6f\n", per_revolution, einstein,
              per_revolution / einstein);
  EXPECT_NEAR(per_revolution / einstein, 1.0, 1e-4);  // measured |ratio - 1| < 1e-6
}

// Guards the Lense-Thirring term: the node advances at 2 GM |J| / (c^2 a^3 (1 - e^2)^(3/2))
// (Lense & Thirring 1918; Ciufolini 1986 for an Earth satellite) for J along the GCRF z axis
// (uniform rotation), measured from the angular momentum vector at each perigee passage.
TEST(Relativity, LenseThirringTurnsTheNodeAtTheClosedFormRate) {
  const Track o = fly("lense_thirring");
  const auto node = at_perigees(o, [](const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
    const Eigen::Vector3d h = r.cross(v);
    return std::atan2(h.x(), -h.y());
  });
  ASSERT_GE(node.size(), 10u);
  const auto [a, e] = elements(o);
  // Time between the first and the last perigee: whole anomalistic periods of the Kepler orbit.
  const double period = 2 * M_PI * std::sqrt(a * a * a / kGM);
  const double rate = (node.back() - node.front()) / (static_cast<double>(node.size() - 1) * period);
  const double closed = 2 * kGM * 9.8e8 / (kC2 * a * a * a * std::pow(1 - e * e, 1.5));
  std::printf("Lense-Thirring node rate: simulated %.6e rad/s, closed form %.6e rad/s, ratio %.6f\n", rate, closed, rate / closed);
  EXPECT_NEAR(rate / closed, 1.0, 1e-4);  // measured |ratio - 1| < 1e-6
}

// Guards the de Sitter term and its Sun: the term is 2 Omega x v with the geodetic precession
// Omega = (1 + 2 gamma)/2 Rdot x (-GM_S R/(c^2 R^3)), which averages 19.2 mas/yr (Bertotti et al.
// 1987); Omega is taken from the term's acceleration for two velocities and averaged over the
// perihelion (January) and aphelion (July) values, which bracket the mean to 0.1 %.
TEST(Relativity, DeSitterPrecessionIs19MasPerYear) {
  std::string text = scenario("de_sitter");
  text.replace(text.find("span_days: 1"), 12, "span_days: 200");
  text.replace(text.find("output_step_s: 10"), 17, "output_step_s: 600");
  Scenario sc = read_scenario(config::Node::from_string(text, "desitter.yaml"));
  ForceModel f = prepare_models(sc);
  const std::array<Eigen::Quaterniond, 2> none{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
  auto omega_at = [&](double t) -> Eigen::Vector3d {
    PairState s;
    s.r_gcrf_m = {Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(7e6, 2e5, 0)};
    s.v_gcrf_m_s = {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
    const auto d = f.evaluate(t, s, none);
    const Eigen::Vector3d ax = d[0].term("relativity").a_gcrf_m_s2, ay = d[1].term("relativity").a_gcrf_m_s2;
    // a = 2 Omega x v: Omega x e_x = (0, Oz, -Oy), Omega x e_y = (-Oz, 0, Ox).
    return Eigen::Vector3d(ay.z(), -ax.z(), ax.y()) / 2;
  };
  const double mas_per_year = 180 / M_PI * 3600e3 * 365.25 * 86400;
  const double january = omega_at(0).norm() * mas_per_year, july = omega_at(182.6 * 86400).norm() * mas_per_year;
  std::printf("de Sitter precession: %.3f mas/yr (January), %.3f mas/yr (July), mean %.3f mas/yr\n", january, july,
              (january + july) / 2);
  EXPECT_NEAR((january + july) / 2, 19.2, 0.1);
  EXPECT_GT(january, july);  // faster and closer at perihelion
}
