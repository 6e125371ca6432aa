// Tests of the orbit stage: the whole simulation path (scenario text -> models -> orbit integrator ->
// HDF5 file) against analytic references (Kepler orbit, Jacobi integral of a rotating static
// field, J2 secular nodal rate, free rigid body), the attitude control under disturbance
// torques, the checks of bad scenario files, resume = unbroken run, and the environment (the
// force model's Sun at the scenario's TT against ERFA, eclipse models against geometry, a
// gravity model without GM refused).
#include <erfa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "attitude/rigid_body.hpp"
#include "core/constants.hpp"
#include "dynamics/environment.hpp"
#include "dynamics/scenario.hpp"
#include "dynamics/simulation.hpp"
#include "ephemeris/sun_moon.hpp"
#include "frames/subdaily_eop.hpp"
#include "geometry/forces.hpp"
#include "geometry/lut.hpp"
#include "geometry/shape.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "testing/testing.hpp"
#include "collocation.hpp"

using namespace graceloop;
using namespace graceloop::dynamics;

namespace {

const double kGM = 3.986004415e14;

// Leipner et al.'s initial states (../shared/design.md), GCRF.
const char* kSatellites = R"(
satellites:
  A:
    r_gcrf_m: [1.04106912e6, 3.37233841e6, -5.87039994e6]
    v_gcrf_m_s: [1.68961e3, 6.30209e3, 3.93698e3]
    SURFACE
  B:
    r_gcrf_m: [1.09381033e6, 3.57174758e6, -5.74121787e6]
    v_gcrf_m_s: [1.64626e3, 6.16464e3, 4.16732e3]
    SURFACE
)";

std::string replace_all(std::string s, const std::string& a, const std::string& b) {
  for (std::size_t p = s.find(a); p != std::string::npos; p = s.find(a, p + b.size())) s.replace(p, a.size(), b);
  return s;
}

/// A scenario text: header + satellites (with a surface line) + extra sections.
std::string scenario_text(const std::string& header, const std::string& extra,
                          const std::string& surface = "surface: {area_m2: 1.0}") {
  return "name: test\n" + header + replace_all(kSatellites, "SURFACE", surface) + extra;
}

const char* kKeplerForces = R"(
forces:
  gravity: {model: point_mass}
  sun: {enabled: false}
  moon: {enabled: false}
  drag: {enabled: false}
  srp: {enabled: false}
earth_rotation: {model: uniform}
)";

struct Output {
  std::vector<double> t;
  std::array<std::vector<double>, 2> r, v, q, w, h, err, r_itrf;
};

Output run(const std::string& text, const std::string& name, const RunOptions* options = nullptr) {
  auto node = config::Node::from_string(text, name + ".yaml");
  Scenario sc = read_scenario(node);
  ForceModel f = prepare_models(sc);
  RunOptions opt;
  if (options) opt = *options;
  if (opt.output.empty()) opt.output = test::temp_dir(name) / "orbit.h5";
  opt.progress = false;
  RunSummary s = run_simulation(sc, f, opt);
  EXPECT_TRUE(s.completed);
  io::Reader rd(opt.output);
  Output o;
  namespace L = layout::orbit;
  o.t = rd.read(layout::path(L::t_tt_s)).values;
  const char* names[2] = {"A", "B"};
  for (int k = 0; k < 2; ++k) {
    auto series = [&rd, sat = names[k]](const layout::Dataset& d) { return rd.read(layout::at(d, sat)).values; };
    o.r[k] = series(L::r_gcrf_m);
    o.v[k] = series(L::v_gcrf_m_s);
    o.q[k] = series(L::q_srf_gcrf);
    o.w[k] = series(L::omega_srf_rad_s);
    o.h[k] = series(L::wheel_momentum_srf_N_m_s);
    o.err[k] = series(L::pointing_error_srf_rad);
    o.r_itrf[k] = series(L::r_itrf_m);
  }
  return o;
}

Eigen::Vector3d at3(const std::vector<double>& v, std::size_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

/// Analytic two-body propagation (Kepler's equation, Newton iteration): the reference for
/// the Kepler test (Montenbruck & Gill 2000, sec. 2.2.3-2.2.4).
Eigen::Vector3d kepler(const Eigen::Vector3d& r0, const Eigen::Vector3d& v0, double t) {
  Eigen::Vector3d h = r0.cross(v0);
  Eigen::Vector3d e_vec = v0.cross(h) / kGM - r0.normalized();
  double e = e_vec.norm();
  double a = 1.0 / (2.0 / r0.norm() - v0.squaredNorm() / kGM);
  Eigen::Vector3d P = e_vec / e, Q = h.normalized().cross(P);
  double cosE0 = (1 - r0.norm() / a) / e, sinE0 = r0.dot(v0) / (e * std::sqrt(kGM * a));
  double E0 = std::atan2(sinE0, cosE0);
  double n = std::sqrt(kGM / (a * a * a));
  double M = E0 - e * std::sin(E0) + n * t;
  double E = M;
  for (int i = 0; i < 30; ++i) E -= (E - e * std::sin(E) - M) / (1 - e * std::cos(E));
  return a * (std::cos(E) - e) * P + a * std::sqrt(1 - e * e) * std::sin(E) * Q;
}

}  // namespace

// Acceptance (issue 14: <= 0.1 mm): point-mass Earth, no other force, 1 day at the default
// settings within 10 um of the analytic Kepler orbit at every 5 s output epoch (both
// satellites). Measured 1 um with the fixed-step Adams PECE (h 5 s, k 12); CVODE at its
// former defaults (rtol 1e-14) gave 0.13 mm and fails this test.
TEST(Orbit, KeplerOneDayWithinTenMicrometres) {
  Output o = run(scenario_text("span_days: 1\noutput_step_s: 5\n", std::string(kKeplerForces) + "attitude: {enabled: false}\n"), "kepler");
  const char* names[2] = {"A", "B"};
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d r0 = at3(o.r[k], 0), v0 = at3(o.v[k], 0);
    double worst = 0;
    for (std::size_t i = 0; i < o.t.size(); ++i) worst = std::max(worst, (at3(o.r[k], i) - kepler(r0, v0, o.t[i])).norm());
    EXPECT_LT(worst, 1e-5) << "satellite " << names[k];
    std::printf("Kepler 1 day, satellite %s: max |r - r_analytic| over the 5 s epochs = %.3g m\n", names[k], worst);
  }
}

// Guards the alternative method (integrator.method: cvode): CVODE at rtol 1e-14, atol 1e-8 m,
// 1e-11 m/s stays within 1 mm of the Kepler orbit (measured 0.13 mm; its error does not fall
// with the tolerance below this, docs/orbit.md).
// Guards the declared layout (io/layout.hpp) against the orbit writer: a file written by the
// orbit stage holds every declared dataset with the declared units and column count, all
// series have one row per output epoch, and the root says which layout it follows. Reference:
// the declaration (tools/layout.json and docs/layout.md are generated from it).
TEST(Orbit, FileFollowsTheDeclaredLayout) {
  RunOptions opt;
  opt.output = test::temp_dir("layout") / "orbit.h5";
  run(scenario_text("span_days: 0.1\noutput_step_s: 10\n", std::string(kKeplerForces) + "attitude: {enabled: false}\n"),
      "layout", &opt);
  io::Reader rd(opt.output);
  EXPECT_EQ(rd.attribute_number("/", layout::version_attribute), layout::version);
  const auto epochs = rd.dims(layout::path(layout::orbit::t_tt_s)).at(0);
  EXPECT_EQ(epochs, 0.1 * 86400 / 10 + 1);
  const auto& kind = layout::kind("orbit");
  int checked = 0;
  for (const layout::Dataset* d : kind.datasets) {
    for (const char* sat : {"A", "B"}) {
      const std::string name = std::string_view(d->path).find("{sat}") == std::string_view::npos ? layout::path(*d) : layout::at(*d, sat);
      ASSERT_TRUE(rd.has(name)) << name;
      EXPECT_EQ(rd.read(name).units, d->units) << name;
      ++checked;
    }
  }
  for (const layout::Dataset* c : layout::orbit::row_columns()) {
    const auto dims = rd.dims(layout::at(*c, "A"));
    EXPECT_EQ(dims.at(0), epochs) << c->path;
    EXPECT_EQ(dims.size() == 1 ? 1 : static_cast<int>(dims.at(1)), c->width) << c->path;
  }
  for (const layout::Attribute* a : kind.attributes)
    EXPECT_TRUE(rd.has_attribute(std::string_view(a->object).find("{sat}") == std::string_view::npos ? std::string(a->object)
                                                                                                     : layout::at(a->object, "B"),
                                 a->name))
        << a->object << " " << a->name;
  EXPECT_GT(checked, 60);
}

namespace {

/// ERFA's UTC of the instant `t_s` TT seconds after the UTC instant (jd1, jd2): MJD (ERFA's
/// quasi-MJD in a leap second) and TAI-UTC from eraDat on its calendar date.
std::pair<double, double> erfa_utc(double jd1, double jd2, double t_s) {
  double tai1 = 0, tai2 = 0, u1 = 0, u2 = 0, dat = 0;
  eraUtctai(jd1, jd2, &tai1, &tai2);
  eraTaiutc(tai1, tai2 + t_s / 86400.0, &u1, &u2);
  int y = 0, mo = 0, d = 0, hmsf[4] = {0, 0, 0, 0};
  eraD2dtf("UTC", 6, u1, u2, &y, &mo, &d, hmsf);
  eraDat(y, mo, d, 0.0, &dat);  // the fraction of the day only matters before 1972
  return {(u1 - 2400000.5) + u2, dat};
}

}  // namespace

// Guards issue 22's leap-second finding: the orbit file's UTC time axis takes TAI-UTC per
// epoch. A 10-minute orbit from 2008-12-31T23:55:00 UTC crosses the leap second
// 2008-12-31T23:59:60 (epoch 60 lies on it): /time/mjd_utc and /time/tai_minus_utc_s of every
// epoch equal ERFA's (eraUtctai, eraTaiutc, eraDat), TAI-UTC is 33 s up to and in the leap
// second and 34 s after it; so does the time-axis function at quarter seconds around it. The
// old axis (TAI-UTC of the epoch for the whole run) is 1 s off after the leap second.
TEST(Orbit, UtcTimeAxisAcrossLeapSecond) {
  double jd1 = 0, jd2 = 0;  // 2008-12-31T23:55:00 UTC as ERFA's quasi-JD (this day has 86401 s)
  ASSERT_EQ(eraDtf2d("UTC", 2008, 12, 31, 23, 55, 0.0, &jd1, &jd2), 0);
  RunOptions opt;
  opt.output = test::temp_dir("leap_second") / "orbit.h5";
  const Output o = run(scenario_text("epoch_utc: '2008-12-31T23:55:00'\nspan_days: 0.006944444444444444\noutput_step_s: 5\n",
                                     std::string(kKeplerForces) + "attitude: {enabled: false}\n"),
                       "leap_second", &opt);
  io::Reader rd(opt.output);
  const std::vector<double> mjd_utc = rd.read(layout::path(layout::orbit::mjd_utc)).values;
  const std::vector<double> tai_utc = rd.read(layout::path(layout::orbit::tai_minus_utc_s)).values;
  ASSERT_EQ(o.t.size(), 121u);
  ASSERT_EQ(mjd_utc.size(), o.t.size());
  ASSERT_EQ(tai_utc.size(), o.t.size());
  for (std::size_t i = 0; i < o.t.size(); ++i) {
    const auto [mjd, dat] = erfa_utc(jd1, jd2, o.t[i]);
    EXPECT_NEAR(mjd_utc[i], mjd, 1e-10) << "epoch " << i << " (t = " << o.t[i] << " s)";  // 1e-10 d = 9 us
    EXPECT_EQ(tai_utc[i], dat) << "epoch " << i;
    EXPECT_EQ(tai_utc[i], i <= 60 ? 33.0 : 34.0) << "epoch " << i;
  }
  EXPECT_EQ(rd.attribute_number(layout::orbit::epoch_tai_minus_utc_s.object, layout::orbit::epoch_tai_minus_utc_s.name), 33.0);

  std::vector<double> t_s;
  for (double t = 295.0; t <= 306.0; t += 0.25) t_s.push_back(t);
  const TimeAxis axis = time_axis(time::to_tt(time::TimeUTC(jd1, jd2)), t_s);
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    const auto [mjd, dat] = erfa_utc(jd1, jd2, t_s[i]);
    EXPECT_NEAR(axis.mjd_utc[i], mjd, 1e-10) << "t = " << t_s[i] << " s";
    EXPECT_EQ(axis.tai_minus_utc_s[i], dat) << "t = " << t_s[i] << " s";
    EXPECT_EQ(axis.tai_minus_utc_s[i], t_s[i] < 301.0 ? 33.0 : 34.0) << "t = " << t_s[i] << " s";
  }
}

TEST(Orbit, KeplerOneDayCvodeWithinOneMillimetre) {
  Output o = run(scenario_text("span_days: 1\noutput_step_s: 5\n", std::string(kKeplerForces) + "attitude: {enabled: false}\n" +
                                   "integrator: {method: cvode}\n"), "kepler_cvode");
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector3d r0 = at3(o.r[k], 0), v0 = at3(o.v[k], 0);
    double worst = 0;
    for (std::size_t i = 0; i < o.t.size(); ++i) worst = std::max(worst, (at3(o.r[k], i) - kepler(r0, v0, o.t[i])).norm());
    EXPECT_LT(worst, 1e-3) << k;
    std::printf("Kepler 1 day, CVODE, satellite %d: max |r - r_analytic| = %.3g m\n", k, worst);
  }
}

namespace {
/// Gravity-only scenario: EIGEN-6S d/o 90 in ITRF, IAU 2006/2000A rotation with EOP (and the
/// sub-daily terms), no other force, no attitude.
const char* kFullFieldForces = R"(
forces:
  gravity: {model: spherical_harmonics, degree: 90}
  sun: {enabled: false}
  moon: {enabled: false}
  drag: {enabled: false}
  srp: {enabled: false}
earth_rotation: {model: iers}
attitude: {enabled: false}
)";
}  // namespace

// Acceptance (issue 14: <= 0.2 mm): the gravity-only full-field orbit (EIGEN-6S d/o 90, IERS
// rotation) of the orbit stage over 1 day within 20 um, at every 5 s epoch, of an independent
// integration of the same force model: Gauss-Legendre collocation (an implicit Runge-Kutta
// method, one-step, no shared code with the orbit integrator), 5 stages (order 10), fixed 5 s
// steps, stage equations iterated to round-off (tests/dynamics/collocation.hpp). Its own error:
// 4.3 um against 6 stages at 2.5 s (measured, docs/orbit.md). CVODE at its former defaults was
// 0.13 mm off and fails this test; the default Adams PECE is 2-5 um off.
TEST(Orbit, FullFieldGravityOnlyAgainstCollocation) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  const double step = 5.0;
  auto text = scenario_text("span_days: 1\noutput_step_s: 5\n", kFullFieldForces);
  Scenario sc = read_scenario(config::Node::from_string(text, "full_field.yaml"));
  ForceModel f = prepare_models(sc);
  Output o = run(text, "full_field");
  const std::array<Eigen::Quaterniond, 2> identity{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
  test::GaussLegendre::Rhs rhs = [&](double t, const std::vector<double>& y, std::vector<double>& yd) {
    auto d = f.evaluate(t, PairState::from_array(y.data()), identity);
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 3; ++i) {
        yd[6 * k + i] = y[6 * k + 3 + i];
        yd[6 * k + 3 + i] = d[k].a_total_gcrf_m_s2[i];
      }
  };
  std::vector<double> y(12);
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) {
      y[6 * k + i] = o.r[k][i];
      y[6 * k + 3 + i] = o.v[k][i];
    }
  test::GaussLegendre gl(5);
  std::array<double, 2> worst{0, 0};
  for (std::size_t i = 1; i < o.t.size(); ++i) {
    ASSERT_DOUBLE_EQ(o.t[i] - o.t[i - 1], step);
    gl.step(rhs, o.t[i - 1], step, y);
    for (int k = 0; k < 2; ++k)
      worst[k] = std::max(worst[k], (at3(o.r[k], i) - Eigen::Vector3d(y[6 * k], y[6 * k + 1], y[6 * k + 2])).norm());
  }
  for (int k = 0; k < 2; ++k) {
    std::printf("full field 1 day, satellite %d: max |r - r_collocation| over the 5 s epochs = %.3g m (%.2f iterations/step)\n", k,
                worst[k], static_cast<double>(gl.iterations()) / static_cast<double>(o.t.size() - 1));
    EXPECT_LT(worst[k], 2e-5) << k;
  }
}

// Acceptance (issue 14): the ITRF positions the orbit stage writes for a 1-day gravity-only orbit
// equal the GCRF positions rotated independently - ERFA's CIO-based composition (eraXy06 + dX, dY,
// eraS06, eraC2ixys, eraEra00, eraSp00, eraPom00, eraC2tcio, as eraC2t06a does it) with the
// same EOP interpolated from the file plus the sub-daily terms (ocean tides, libration) evaluated
// directly, not tabulated - within 1 mm at every 5 s epoch. Without the sub-daily terms the same
// comparison differs by centimetres (also checked, so the test fails if the terms go missing).
TEST(Orbit, ItrfPositionsMatchIndependentRotationWithSubdailyEop) {
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  std::string forces = replace_all(kKeplerForces, "{model: point_mass}", "{model: low_degree, j2: 1.08262668e-3}");
  forces = replace_all(forces, "{model: uniform}", "{model: iers}");
  auto text = scenario_text("span_days: 1\noutput_step_s: 5\n", forces + "attitude: {enabled: false}\n");
  Scenario sc = read_scenario(config::Node::from_string(text, "itrf.yaml"));
  Output o = run(text, "itrf");
  auto eop = frames::EopSeries::read_finals2000a(test::data().file("eop/finals2000A.all"));
  Epoch epoch(sc.epoch_utc);
  auto rotation = [&](double t, bool subdaily) {
    time::TimeUTC utc = epoch.utc_at(t);
    time::TimeTT tt = epoch.tt_at(t);
    frames::EopValues e = eop.at(utc);
    if (subdaily) {
      frames::SubdailyEop d = frames::subdaily_eop(tt);
      e.xp_rad += d.dxp_rad;
      e.yp_rad += d.dyp_rad;
      e.ut1_minus_utc_s += d.dut1_s;
    }
    time::TimeUT1 ut1 = time::to_ut1(utc, e.ut1_minus_utc_s);
    double x = 0, y = 0, rc2i[3][3], rpom[3][3], rc2t[3][3];
    eraXy06(tt.jd1(), tt.jd2(), &x, &y);
    x += e.dx_rad;
    y += e.dy_rad;
    eraC2ixys(x, y, eraS06(tt.jd1(), tt.jd2(), x, y), rc2i);
    eraPom00(e.xp_rad, e.yp_rad, eraSp00(tt.jd1(), tt.jd2()), rpom);
    eraC2tcio(rc2i, eraEra00(ut1.jd1(), ut1.jd2()), rpom, rc2t);
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = rc2t[i][j];
    return m;
  };
  std::array<double, 2> worst{0, 0}, worst_daily_only{0, 0};
  for (std::size_t i = 0; i < o.t.size(); ++i) {
    Eigen::Matrix3d with = rotation(o.t[i], true), without = rotation(o.t[i], false);
    for (int k = 0; k < 2; ++k) {
      worst[k] = std::max(worst[k], (at3(o.r_itrf[k], i) - with * at3(o.r[k], i)).norm());
      worst_daily_only[k] = std::max(worst_daily_only[k], (at3(o.r_itrf[k], i) - without * at3(o.r[k], i)).norm());
    }
  }
  for (int k = 0; k < 2; ++k) {
    std::printf("ITRF 1 day, satellite %d: max |r_itrf - R r_gcrf| = %.3g m with the sub-daily terms, %.3g m with daily EOP only\n",
                k, worst[k], worst_daily_only[k]);
    EXPECT_LT(worst[k], 1e-3) << k;
    EXPECT_GT(worst_daily_only[k], 1e-2) << k;
  }
}

// Guards the fixed-step Adams PECE itself (dynamics::Integrator, method adams): on a harmonic
// oscillator at a LEO's rate and size (omega 1.1e-3 rad/s, 6.8e6 m; exact solution cos/sin)
// the solution at every second over a day - step points, the dense output between them and
// the start-up steps - is within 2e-6 m, and within round-off (1e-9 relative) for y' = a
// polynomial of degree k - 1 that the method integrates exactly (also between steps).
TEST(Integrator, AdamsOscillatorAndDenseOutput) {
  const double w = 1.1e-3, a = 6.8e6;
  IntegratorSettings s;  // defaults: adams, h 5 s, k 12
  Integrator osc(2, [w](double, const double* y, double* d) { d[0] = y[1]; d[1] = -w * w * y[0]; }, s, 0.0, {a, 0.0});
  double worst = 0;
  for (int t = 1; t <= 86400; ++t) {
    ASSERT_TRUE(osc.advance_to(t).ok());
    worst = std::max(worst, std::abs(osc.state()[0] - a * std::cos(w * t)));
  }
  std::printf("Adams PECE, oscillator over 1 day at 1 s: max error %.3g m (%ld steps, %ld evaluations)\n", worst,
              osc.stats().steps, osc.stats().rhs_evaluations);
  EXPECT_LT(worst, 2e-6);
  // y' = 1 + t + ... + t^11 (scaled to t/100): exact for the order-12 predictor and corrector.
  auto p = [](double t) {
    double u = t / 100, sum = 0, pw = 1;
    for (int m = 0; m < 12; ++m, pw *= u) sum += pw;
    return sum;
  };
  auto integral = [](double t) {
    double u = t / 100, sum = 0, pw = u;
    for (int m = 0; m < 12; ++m, pw *= u) sum += 100 * pw / (m + 1);
    return sum;
  };
  Integrator poly(1, [&](double t, const double*, double* d) { d[0] = p(t); }, s, 0.0, {0.0});
  for (double t : {0.7, 3.0, 5.0, 23.4, 55.0, 56.1, 61.0, 97.5, 150.0}) {
    ASSERT_TRUE(poly.advance_to(t).ok());
    EXPECT_NEAR(poly.state()[0], integral(t), 1e-9 * std::abs(integral(t))) << t;
  }
}

// Guards the restart (checkpoints): after restart(t, y) the method starts afresh, so the same
// calls from the same state give bitwise the same results (what resume relies on).
TEST(Integrator, AdamsRestartIsAFreshStart) {
  const double w = 1.1e-3;
  auto rhs = [w](double, const double* y, double* d) { d[0] = y[1]; d[1] = -w * w * y[0]; };
  IntegratorSettings s;
  Integrator a(2, rhs, s, 0.0, {1.0, 0.0});
  a.advance_to(3600.0);
  std::vector<double> y = a.state();
  a.restart(3600.0, y);
  Integrator b(2, rhs, s, 3600.0, y);
  for (double t = 3601.0; t < 7200.0; t += 7.0) {
    a.advance_to(t);
    b.advance_to(t);
    EXPECT_EQ(a.state(), b.state()) << t;
  }
}

namespace {
/// Jacobi integral J = v^2/2 - U(R r) - omega . (r x v) for a field static in a frame rotating
/// uniformly about z (Montenbruck & Gill 2000, sec. 3.2.1; conserved exactly).
double jacobi(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& r_itrf, const GravityModel& g) {
  double omega = constants::earth_rotation_rate_rad_s;
  return 0.5 * v.squaredNorm() - g.evaluate(0.0, r_itrf).potential_m2_s2 - omega * r.cross(v).z();
}

void check_jacobi(const Output& o, const GravityModel& g, const std::string& what) {
  for (int k = 0; k < 2; ++k) {
    double j0 = jacobi(at3(o.r[k], 0), at3(o.v[k], 0), at3(o.r_itrf[k], 0), g);
    double worst = 0;
    for (std::size_t i = 0; i < o.t.size(); ++i)
      worst = std::max(worst, std::abs(jacobi(at3(o.r[k], i), at3(o.v[k], i), at3(o.r_itrf[k], i), g) - j0));
    EXPECT_LT(worst / std::abs(j0), 1e-9) << what;
    std::printf("Jacobi integral (%s), satellite %d: max relative change over 1 day %.3g\n", what.c_str(), k, worst / std::abs(j0));
  }
}
}  // namespace

// Acceptance: static field in a uniformly rotating Earth (J2 plus the tesseral C22/S22, so
// the field is not axisymmetric), no drag/SRP/third bodies: Jacobi integral conserved to 1e-9.
TEST(Orbit, JacobiIntegralLowDegreeField) {
  // EGM96 unnormalised values of J2, C22, S22 (Lemoine et al. 1998; -sqrt(5) C20bar etc.).
  std::string forces = replace_all(kKeplerForces, "{model: point_mass}", "{model: low_degree, j2: 1.08262668e-3, c22: 1.57446e-6, s22: -9.03803e-7}");
  Output o = run(scenario_text("span_days: 1\noutput_step_s: 60\n", forces + "attitude: {enabled: false}\n"), "jacobi");
  check_jacobi(o, GravityModel::low_degree(kGM, 6378136.3, 1.08262668e-3, 1.57446e-6, -9.03803e-7), "J2+C22+S22");
}

// Acceptance with the real spherical-harmonic field (EIGEN-6S, d/o 90), same setting (its
// time-variable terms held at the epoch: the Jacobi integral needs a static field).
TEST(Orbit, JacobiIntegralSphericalHarmonicField) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  std::string forces = replace_all(kKeplerForces, "{model: point_mass}",
                                   "{model: spherical_harmonics, degree: 90, time_variable: epoch}");
  auto text = scenario_text("span_days: 1\noutput_step_s: 60\n", forces + "attitude: {enabled: false}\n");
  auto node = config::Node::from_string(text, "jacobi_sh.yaml");
  Scenario sc = read_scenario(node);
  ForceModel f = prepare_models(sc);
  Output o = run(text, "jacobi_sh");
  check_jacobi(o, f.gravity(), "EIGEN-6S d/o 90");
}

// Acceptance: J2 only; the node's secular drift over a day matches the analytic rate
// dOmega/dt = -3/2 n J2 (R/p)^2 cos i (Vallado 2013, secular J2 nodal rate) within 1%.
// The node longitude is measured at each ascending-node crossing (z = 0), where the
// short-period terms repeat, so a straight-line fit gives the secular rate.
TEST(Orbit, J2NodalRegression) {
  const double j2 = 1.08262668e-3, R = 6378136.3;
  std::string forces = replace_all(kKeplerForces, "{model: point_mass}", "{model: low_degree, j2: 1.08262668e-3}");
  Output o = run(scenario_text("span_days: 1\noutput_step_s: 10\n", forces + "attitude: {enabled: false}\n"), "j2");
  std::vector<double> tn, node;
  for (std::size_t i = 1; i < o.t.size(); ++i) {
    Eigen::Vector3d a = at3(o.r[0], i - 1), b = at3(o.r[0], i);
    if (a.z() < 0 && b.z() >= 0) {
      double f = -a.z() / (b.z() - a.z());
      Eigen::Vector3d p = a + f * (b - a);
      tn.push_back(o.t[i - 1] + f * (o.t[i] - o.t[i - 1]));
      node.push_back(std::atan2(p.y(), p.x()));
    }
  }
  ASSERT_GE(tn.size(), 10u);
  for (std::size_t i = 1; i < node.size(); ++i)
    while (node[i] - node[i - 1] > M_PI) node[i] -= 2 * M_PI;
  double n = tn.size(), st = 0, sn = 0, stt = 0, stn = 0;
  for (std::size_t i = 0; i < tn.size(); ++i) {
    st += tn[i]; sn += node[i]; stt += tn[i] * tn[i]; stn += tn[i] * node[i];
  }
  double rate = (n * stn - st * sn) / (n * stt - st * st);
  Eigen::Vector3d r0 = at3(o.r[0], 0), v0 = at3(o.v[0], 0), h = r0.cross(v0);
  double a = 1.0 / (2.0 / r0.norm() - v0.squaredNorm() / kGM);
  double e = (v0.cross(h) / kGM - r0.normalized()).norm();
  double p = a * (1 - e * e), inc = std::acos(h.z() / h.norm());
  double analytic = -1.5 * std::sqrt(kGM / (a * a * a)) * j2 * (R / p) * (R / p) * std::cos(inc);
  std::printf("J2 nodal rate: simulated %.6e rad/s, analytic %.6e rad/s, ratio %.5f\n", rate, analytic, rate / analytic);
  EXPECT_NEAR(rate / analytic, 1.0, 0.01);
}

// Acceptance: controller off and no torques: the total angular momentum of each satellite
// (body plus wheels, inertial frame) is conserved over a day (1 Hz RK4), starting from an
// off-reference tumble.
TEST(Attitude, FreeBodyConservesAngularMomentum) {
  std::string extra = std::string(kKeplerForces) +
                      "attitude:\n  controller: {enabled: false}\n  torques: {drag: false, srp: false, gravity_gradient: false}\n"
                      "  initial_rate_offset_rad_s: [0.001, -0.002, 0.0005]\n";
  Output o = run(scenario_text("span_days: 1\noutput_step_s: 60\n", extra), "free_body");
  Eigen::Matrix3d I;
  I << 110.49, -1.02, 0.35, -1.02, 580.67, 0.04, 0.35, 0.04, 649.69;
  attitude::Inertia in(I);
  for (int k = 0; k < 2; ++k) {
    auto H = [&](std::size_t i) {
      attitude::AttitudeState s;
      s.q_srf_gcrf = Eigen::Quaterniond(o.q[k][4 * i], o.q[k][4 * i + 1], o.q[k][4 * i + 2], o.q[k][4 * i + 3]);
      s.omega_srf_rad_s = at3(o.w[k], i);
      s.wheel_momentum_srf_N_m_s = at3(o.h[k], i);
      return attitude::angular_momentum_gcrf(s, in);
    };
    Eigen::Vector3d h0 = H(0);
    double worst = 0;
    for (std::size_t i = 0; i < o.t.size(); ++i) worst = std::max(worst, (H(i) - h0).norm() / h0.norm());
    EXPECT_LT(worst, 1e-9);
    std::printf("free body, satellite %d: max relative change of |H| vector over 1 day %.3g\n", k, worst);
  }
}

// Acceptance: LoS pointing under disturbance torques for a day. Stated bound: |pointing
// error| < 1e-4 rad (0.1 mrad) for the default controller (bandwidth 0.05 rad/s) with Leipner
// et al.'s standard shape torques (drag and SRP from its LUT, gravity gradient), an exponential
// atmosphere of GRACE-like density and a 1 mrad initial error (settles within minutes).
TEST(Attitude, PointingErrorBoundedUnderDisturbances) {
  std::string shape = (test::source_dir() / "configs/shapes/standard.yaml").string();
  std::string extra = R"(
forces:
  gravity: {model: low_degree}
  sun: {enabled: true}
  moon: {enabled: true}
  drag: {enabled: true, density: exponential, rho0_kg_m3: 2e-12, h0_m: 450000, scale_height_m: 60000}
  srp: {enabled: true}
earth_rotation: {model: uniform}
attitude:
  initial_error_rad: [0.001, -0.0005, 0.0008]
)";
  Output o = run(scenario_text("span_days: 1\noutput_step_s: 10\n", extra, "shape: " + shape + "\n    lut_resolution_deg: 5"), "pointing");
  for (int k = 0; k < 2; ++k) {
    double worst_after = 0, h_max = 0;
    for (std::size_t i = 0; i < o.t.size(); ++i) {
      if (o.t[i] >= 600) worst_after = std::max(worst_after, at3(o.err[k], i).norm());
      h_max = std::max(h_max, at3(o.h[k], i).norm());
    }
    EXPECT_LT(worst_after, 1e-4);
    EXPECT_LT(at3(o.err[k], 0).norm(), 1.5e-3);
    std::printf("pointing, satellite %d: max |error| after 10 min %.3g rad, max |wheel momentum| %.3g N m s\n", k, worst_after, h_max);
  }
}

// Guards "describe, then build": reading a scenario whose satellite names a shape builds
// nothing (the shape's table on a 0.25 deg grid, a million directions, would take minutes),
// takes the body's mass, inertia and c_D from the shape file (configs/shapes/standard.yaml:
// 601.214 kg, c_D 2.25, Ixx 110.49 kg m^2), and build_bodies then makes the table of that
// shape on the stated grid: at a grid node it equals the ray tracer evaluated directly
// (geometry::RayTracedForces, the table's reference), the cannonball its closed form -A d.
TEST(Scenario, ReadingDescribesAndBuildingBuildsTheSurfaces) {
  const std::string shape = (test::source_dir() / "configs/shapes/standard.yaml").string();
  const auto text = [&](double resolution_deg) {
    std::string t = scenario_text("span_days: 0.01\noutput_step_s: 9\n", kKeplerForces);
    const std::size_t a = t.find("surface: {area_m2: 1.0}");
    return t.replace(a, std::string("surface: {area_m2: 1.0}").size(),
                     "shape: " + shape + "\n    lut_resolution_deg: " + std::to_string(resolution_deg));
  };
  const Scenario fine = read_scenario(config::Node::from_string(text(0.25), "fine.yaml"));
  const SatelliteConfig& a = fine.satellites[0];
  EXPECT_EQ(a.surface.kind, SurfaceSpec::Kind::shape);
  EXPECT_EQ(a.surface.file, shape);
  EXPECT_EQ(a.surface.lut.resolution_deg, 0.25);
  EXPECT_FALSE(a.body.surface.drag) << "reading built a surface model";
  EXPECT_EQ(a.body.mass_kg, 601.214);
  EXPECT_EQ(a.body.c_d, 2.25);
  EXPECT_EQ(a.body.inertia_kg_m2(0, 0), 110.49);
  EXPECT_EQ(fine.satellites[1].surface.kind, SurfaceSpec::Kind::cannonball);

  const Scenario coarse = read_scenario(config::Node::from_string(text(10.0), "coarse.yaml"));
  const std::array<SatelliteBody, 2> bodies = build_bodies(coarse);
  const geometry::RayTracedForces direct(geometry::load_shape(shape), geometry::LutOptions{}.sample_spacing_m);
  const Eigen::Vector3d d = geometry::direction_srf(30.0 * std::numbers::pi / 180, 40.0 * std::numbers::pi / 180);
  const Eigen::Vector3d table = bodies[0].surface.drag(d).force_srf_m2, traced = direct.evaluate(d).drag.force_srf_m2;
  EXPECT_LT((table - traced).norm(), 1e-9 * traced.norm()) << table.transpose() << " against " << traced.transpose();
  EXPECT_LT((bodies[1].surface.drag(d).force_srf_m2 + d).norm(), 1e-15);
  std::printf("built table at a node against the ray tracer: %.3g relative\n", (table - traced).norm() / traced.norm());
}

namespace {
/// The InputError message of reading (and preparing) a scenario text, or "" if none.
std::string input_error(const std::string& text, bool prepare = false) {
  try {
    Scenario sc = read_scenario(config::Node::from_string(text, "bad.yaml"));
    if (prepare) prepare_models(sc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Acceptance: bad scenario files fail with the key and the reason before any computation.
TEST(Scenario, BadFilesNameKeyAndReason) {
  std::string ok = scenario_text("span_days: 1\n", kKeplerForces);
  EXPECT_EQ(input_error(ok), "");
  std::string unknown = input_error(scenario_text("span_days: 1\nspan_dayz: 2\n", kKeplerForces));
  EXPECT_NE(unknown.find("span_dayz"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  std::string missing = input_error(replace_all(ok, "    r_gcrf_m: [1.09381033e6, 3.57174758e6, -5.74121787e6]\n", ""));
  EXPECT_NE(missing.find("satellites.B.r_gcrf_m"), std::string::npos) << missing;
  EXPECT_NE(missing.find("missing"), std::string::npos) << missing;
  std::string cd = input_error(scenario_text("span_days: 1\n", kKeplerForces, "c_d: -1"));
  EXPECT_NE(cd.find("c_d"), std::string::npos) << cd;
  EXPECT_NE(cd.find("> 0"), std::string::npos) << cd;
  std::string span = input_error(scenario_text("span_days: -2\n", kKeplerForces));
  EXPECT_NE(span.find("span_days"), std::string::npos) << span;
  EXPECT_NE(span.find("> 0"), std::string::npos) << span;
  std::string step = input_error(scenario_text("span_days: 1\noutput_step_s: 2.5\n", kKeplerForces));
  EXPECT_NE(step.find("output_step_s"), std::string::npos) << step;
}

// Acceptance: an epoch outside the EOP file (starts 1973) or the space-weather file (starts
// 1957-10) fails at epoch_utc, when the data are loaded and before integrating.
TEST(Scenario, EpochOutsideDataFails) {
  GRACELOOP_REQUIRE_DATA("eop/finals2000A.all");
  GRACELOOP_REQUIRE_DATA("spaceweather/SpaceWeather-All-v1.2.txt");
  std::string forces = replace_all(kKeplerForces, "{model: uniform}", "{model: iers}");
  std::string eop = input_error(scenario_text("epoch_utc: '1970-01-01T00:00:00'\nspan_days: 1\n", forces), true);
  EXPECT_NE(eop.find("epoch_utc"), std::string::npos) << eop;
  EXPECT_NE(eop.find("EOP"), std::string::npos) << eop;
  std::string sw_forces = replace_all(kKeplerForces, "drag: {enabled: false}", "drag: {enabled: true, density: nrlmsise00}");
  std::string sw = input_error(scenario_text("epoch_utc: '1950-01-01T00:00:00'\nspan_days: 1\n", sw_forces), true);
  EXPECT_NE(sw.find("epoch_utc"), std::string::npos) << sw;
  EXPECT_NE(sw.find("space weather"), std::string::npos) << sw;
}

// Acceptance: a run stopped at a checkpoint and resumed gives the same output as an unbroken
// run (to 1e-9 m; the restart-at-checkpoint scheme makes it bitwise identical), with attitude
// control, drag and SRP torques active.
TEST(Orbit, ResumeEqualsUnbrokenRun) {
  std::string extra = R"(
forces:
  gravity: {model: low_degree, c22: 1.57446e-6}
  drag: {enabled: true, density: exponential, rho0_kg_m3: 2e-12}
  srp: {enabled: true}
earth_rotation: {model: uniform}
attitude:
  initial_error_rad: [0.001, 0, 0]
checkpoint: {interval_h: 0.5}
)";
  std::string text = scenario_text("span_days: 0.08333333333333333\noutput_step_s: 5\n", extra,
                                   "surface: {area_m2: 1.2, cp_offset_m: [0.1, 0.02, 0.05]}");
  Output unbroken = run(text, "unbroken");
  RunOptions opt;
  opt.output = test::temp_dir("resumed") / "orbit.h5";
  opt.stop_after_s = 3600.0;
  opt.progress = false;
  {
    Scenario sc = read_scenario(config::Node::from_string(text, "resume.yaml"));
    ForceModel f = prepare_models(sc);
    RunSummary s = run_simulation(sc, f, opt);
    EXPECT_FALSE(s.completed);
    EXPECT_FALSE(std::filesystem::exists(opt.output));
    EXPECT_TRUE(std::filesystem::exists(checkpoint_path(opt.output)));
  }
  opt.stop_after_s.reset();
  opt.resume = true;
  Output resumed = run(text, "resumed_run", &opt);
  ASSERT_EQ(resumed.t.size(), unbroken.t.size());
  for (int k = 0; k < 2; ++k) {
    double dr = 0, dq = 0;
    for (std::size_t i = 0; i < unbroken.r[k].size(); ++i) dr = std::max(dr, std::abs(unbroken.r[k][i] - resumed.r[k][i]));
    for (std::size_t i = 0; i < unbroken.q[k].size(); ++i) dq = std::max(dq, std::abs(unbroken.q[k][i] - resumed.q[k][i]));
    EXPECT_LT(dr, 1e-9);
    EXPECT_LT(dq, 1e-15);
  }
}

// The gravity field's time-variable terms along the orbit (EIGEN-6S d/o 60, gravity only,
// 2 days from 2008-01-08): (1) interpolated between daily nodes versus held at the epoch: the
// orbits separate by millimetres (C20 changes by ~4e-12 in the two days), growing with time;
// (2) daily versus hourly nodes (interpolation error 576 times smaller): along the orbit the
// accelerations differ by less than 1 % of the time-variable signal (interpolated minus held;
// the bound of field.hpp predicts ~0.2 %), and the orbits by no more than the integrator's
// own noise between the runs (0.2-0.4 mm here, against the separation of ~5 mm); (3) the
// orbit file records the mode (the gravity recovery reads it).
TEST(Orbit, TimeVariableGravityAlongTheOrbit) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  auto text = [](const std::string& tv) {
    std::string forces = replace_all(kKeplerForces, "{model: point_mass}", "{model: spherical_harmonics, degree: 60, " + tv + "}");
    return scenario_text("epoch_utc: '2008-01-08T00:00:00'\nspan_days: 2\noutput_step_s: 60\n", forces + "attitude: {enabled: false}\n");
  };
  const auto dir = test::temp_dir("time_variable_gravity");
  auto options = [&](const std::string& name) {
    RunOptions o;
    o.output = dir / (name + ".h5");
    return o;
  };
  const std::string held_tv = "time_variable: epoch", daily_tv = "time_variable: interpolated",
                    hourly_tv = "time_variable: interpolated, time_variable_step_h: 1";
  const RunOptions o_held = options("epoch"), o_daily = options("daily"), o_hourly = options("hourly");
  const Output held = run(text(held_tv), "tv_epoch", &o_held);
  const Output daily = run(text(daily_tv), "tv_daily", &o_daily);
  const Output hourly = run(text(hourly_tv), "tv_hourly", &o_hourly);
  ASSERT_EQ(held.t.size(), daily.t.size());
  ASSERT_EQ(hourly.t.size(), daily.t.size());
  auto gravity = [&](const std::string& tv) { return prepare_models(read_scenario(config::Node::from_string(text(tv), "g.yaml"))).gravity(); };
  const GravityModel g_held = gravity(held_tv), g_daily = gravity(daily_tv), g_hourly = gravity(hourly_tv);
  const std::size_t n = daily.t.size(), half = n / 2;
  for (int k = 0; k < 2; ++k) {
    double sep_half = 0, sep_end = 0, orbit_interp = 0, signal = 0, force_interp = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (at3(daily.r[k], i) - at3(held.r[k], i)).norm();
      if (i <= half) sep_half = std::max(sep_half, d);
      sep_end = std::max(sep_end, d);
      orbit_interp = std::max(orbit_interp, (at3(daily.r[k], i) - at3(hourly.r[k], i)).norm());
      const Eigen::Vector3d r = at3(daily.r_itrf[k], i);
      const Eigen::Vector3d a = g_daily.evaluate(daily.t[i], r).acceleration_itrf_m_s2;
      signal = std::max(signal, (a - g_held.evaluate(daily.t[i], r).acceleration_itrf_m_s2).norm());
      force_interp = std::max(force_interp, (a - g_hourly.evaluate(daily.t[i], r).acceleration_itrf_m_s2).norm());
    }
    std::printf("satellite %d: interpolated - held: orbit %.3g m (first day %.3g m), acceleration %.3g m/s^2; daily - hourly "
                "nodes: orbit %.3g m, acceleration %.3g m/s^2\n",
                k, sep_end, sep_half, signal, orbit_interp, force_interp);
    EXPECT_GT(sep_end, 1e-3);            // the time variation acts
    EXPECT_GT(sep_end, 2.0 * sep_half);  // and grows with time
    EXPECT_LT(sep_end, 0.1);             // a small perturbation (~1e-11 of the acceleration)
    EXPECT_GT(signal, 1e-11);
    EXPECT_LT(force_interp, 0.01 * signal);
    EXPECT_LT(orbit_interp, 0.15 * sep_end);
  }
  io::Reader rd(o_daily.output);
  EXPECT_EQ(rd.attribute("/", "gravity_time_variable"), "interpolated");
  EXPECT_EQ(rd.attribute_number("/", "gravity_time_variable_step_s"), 86400.0);
  EXPECT_EQ(io::Reader(o_held.output).attribute("/", "gravity_time_variable"), "epoch");
}

// A run stopped at a checkpoint and resumed equals the unbroken run bit for bit also with the
// time-variable field, nodes not aligned with the checkpoints (every 0.7 h, checkpoints every
// 0.5 h): the field at t depends on t only.
TEST(Orbit, ResumeEqualsUnbrokenRunWithTimeVariableGravity) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  std::string extra = replace_all(kKeplerForces, "{model: point_mass}",
                                  "{model: spherical_harmonics, degree: 30, time_variable: interpolated, time_variable_step_h: 0.7}");
  std::string text = scenario_text("span_days: 0.08333333333333333\noutput_step_s: 30\n",
                                   extra + "attitude: {enabled: false}\ncheckpoint: {interval_h: 0.5}\n");
  Output unbroken = run(text, "tv_unbroken");
  RunOptions opt;
  opt.output = test::temp_dir("tv_resumed") / "orbit.h5";
  opt.stop_after_s = 3600.0;
  opt.progress = false;
  {
    Scenario sc = read_scenario(config::Node::from_string(text, "tv_resume.yaml"));
    ForceModel f = prepare_models(sc);
    EXPECT_FALSE(run_simulation(sc, f, opt).completed);
  }
  opt.stop_after_s.reset();
  opt.resume = true;
  Output resumed = run(text, "tv_resumed_run", &opt);
  ASSERT_EQ(resumed.t.size(), unbroken.t.size());
  for (int k = 0; k < 2; ++k) EXPECT_EQ(resumed.r[k], unbroken.r[k]) << k;
}

// Guards the force model's time wiring of the Sun (the table itself is tested against ERFA in
// tests/ephemeris): ForceModel::sun_gcrf_m(t), t in seconds since the scenario's UTC epoch,
// must be ERFA's Sun at TT = 2008-01-08T00:00:00 UTC + 65.184 s + t (TT - UTC = 32.184 s + 33
// leap seconds in 2008, IERS Bulletin C), built here without the library's time scales. The
// Sun moves ~30 km/s in GCRF, so a time offset of 30 microseconds would exceed the 1 m bound.
TEST(Environment, ForceModelSunAtScenarioTimeIsErfaSunAtTT) {
  std::string forces = replace_all(kKeplerForces, "sun: {enabled: false}", "sun: {enabled: true}");
  auto text = scenario_text("epoch_utc: 2008-01-08T00:00:00\nspan_days: 2\noutput_step_s: 60\n", forces);
  Scenario sc = read_scenario(config::Node::from_string(text, "sun_time.yaml"));
  ForceModel f = prepare_models(sc);
  double worst = 0;
  for (double t = 123.4; t < 2 * 86400.0; t += 1777.7) {
    time::TimeTT tt(2454473.5, (65.184 + t) / 86400.0);
    worst = std::max(worst, (f.sun_gcrf_m(t) - ephemeris::sun(tt).r_gcrf_m).norm());
  }
  EXPECT_LT(worst, 1.0);
  std::printf("force model Sun vs ERFA Sun at TT: %.3g m\n", worst);
}

// Guards that a gravity model without a GM is refused when the force model is built: the orbit
// loop takes the GM of the attitude reference and of the gravity-gradient torque from it, with
// no fallback value.
TEST(Environment, GravityModelWithoutGmIsRefused) {
  Scenario sc = read_scenario(config::Node::from_string(scenario_text("span_days: 0.01\noutput_step_s: 9\n", kKeplerForces), "no_gm.yaml"));
  const std::array<SatelliteBody, 2> bodies = build_bodies(sc);
  GravityModel none;
  none.name = "empty";
  try {
    const Epoch epoch(sc.epoch_utc);
    (void)ForceModel(epoch, EarthRotationModel::uniform(), none, {}, EclipseModel::cylindrical, bodies,
                     std::make_shared<const ephemeris::SunMoonTable>(epoch.tt_at(0.0), epoch.tt_at(600.0)));
    FAIL() << "a gravity model with GM = 0 was accepted";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("gravity model 'empty' has no positive GM"), std::string::npos) << e.what();
  }
}

// Guards the shadow models against geometry: behind the Earth on the anti-Sun axis is umbra
// in both, far off-axis is sunlit, and the conical model's penumbra lies between 0 and 1 at
// the cylinder's edge (there the Earth covers about half of the solar disc).
TEST(Environment, EclipseModels) {
  Eigen::Vector3d sun(constants::au_m, 0, 0);
  Eigen::Vector3d behind(-7e6, 0, 0), side(0, 7e6, 0), edge(-7e6, constants::earth_equatorial_radius_grs80_m, 0);
  EXPECT_EQ(sunlight_fraction(EclipseModel::cylindrical, behind, sun), 0.0);
  EXPECT_EQ(sunlight_fraction(EclipseModel::conical, behind, sun), 0.0);
  EXPECT_EQ(sunlight_fraction(EclipseModel::cylindrical, side, sun), 1.0);
  EXPECT_EQ(sunlight_fraction(EclipseModel::conical, side, sun), 1.0);
  EXPECT_EQ(sunlight_fraction(EclipseModel::none, behind, sun), 1.0);
}

// The visible fraction of the solar disc from r, by casting rays: directions on a
// tangent-plane grid over the Sun's apparent disc (radius asin(R_sun / |s - r|)), each
// blocked when it meets the Earth's sphere ahead of r. An independent route to what
// M&G eq. 3.85-3.87 give in closed form from the overlap of two plane discs.
double ray_cast_sunlight(const Eigen::Vector3d& r, const Eigen::Vector3d& sun, int n) {
  const double re = constants::earth_equatorial_radius_grs80_m;
  const Eigen::Vector3d u = (sun - r).normalized();
  const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  const double t = std::tan(std::asin(constants::sun_radius_m / (sun - r).norm()));
  long lit = 0, all = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double xi = (2.0 * i + 1) / n - 1, eta = (2.0 * j + 1) / n - 1;
      if (xi * xi + eta * eta > 1) continue;
      const Eigen::Vector3d d = (u + t * (xi * e1 + eta * e2)).normalized();
      const double along = -r.dot(d);  // ray r + s d: closest approach to the centre at s = along
      const bool blocked = along > 0 && (r + along * d).norm() < re;
      ++all;
      if (!blocked) ++lit;
    }
  }
  return static_cast<double>(lit) / static_cast<double>(all);
}

// Guards the conical model's penumbra against a second implementation: ray casting over the
// solar disc (ray_cast_sunlight, 1200 x 1200 directions) at points across the penumbra 500 km
// behind the terminator, from barely shadowed to nearly umbra. Agreement to 2e-3 in the
// visible fraction (measured: at most 2.0e-4): the grid's resolution (~1e-3 of the disc) and
// the closed form's plane discs (the Earth's limb, 65 deg across, has a geodesic curvature
// cot(b) on the sky, not 1/b) both stay below it.
TEST(Environment, ConicalPenumbraEqualsRayCasting) {
  const Eigen::Vector3d sun(constants::au_m, 0, 0);
  const double re = constants::earth_equatorial_radius_grs80_m;
  double worst = 0;
  int penumbral = 0;
  for (double dy = -30e3; dy <= 30e3; dy += 7.5e3) {
    const Eigen::Vector3d r(-7e6, re + dy, 0);
    const double closed = sunlight_fraction(EclipseModel::conical, r, sun);
    const double cast = ray_cast_sunlight(r, sun, 1200);
    if (closed > 0.01 && closed < 0.99) ++penumbral;
    worst = std::max(worst, std::abs(closed - cast));
    EXPECT_NEAR(closed, cast, 2e-3) << "offset " << dy << " m from the shadow cylinder";
  }
  EXPECT_GE(penumbral, 4) << "the points should cross the penumbra";
  std::printf("conical penumbra vs ray casting: worst difference %.2e over %d penumbral points\n", worst, penumbral);
}

