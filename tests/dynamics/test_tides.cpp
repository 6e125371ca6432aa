// The tides in the orbit's force sum (lib/dynamics/forces/solid_earth_tides.cpp, the central
// field's corrections in forces/gravity.cpp): the field term with the solid Earth tide on
// against the tidal potential's closed form (a point-mass Earth: the corrections' own
// synthesis) and against the field of the summed coefficients (EIGEN-6S: the one-pass
// synthesis); the permanent tide's resolution from the field's tide system.
#include <gtest/gtest.h>

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dynamics/scenario.hpp"
#include "gravity/basis.hpp"
#include "gravity/field.hpp"
#include "testing/testing.hpp"
#include "tides/solid_earth.hpp"

using namespace graceloop;
using namespace graceloop::dynamics;

namespace {

constexpr double kGM = constants::gm_earth_egm2008_m3_s2;
constexpr double kR = constants::radius_earth_egm2008_m;

std::string scenario(const std::string& gravity, const std::string& tides, const std::string& rotation = "{model: uniform}") {
  return "name: tides\nspan_days: 1\nattitude: {enabled: false}\nsatellites:\n"
         "  A: {surface: {area_m2: 1.0}, r_gcrf_m: [6868000, 0, 0], v_gcrf_m_s: [0, 0, 7618]}\n"
         "  B: {surface: {area_m2: 1.0}, r_gcrf_m: [6867700, 0, -60000], v_gcrf_m_s: [66, 0, 7618]}\n"
         "forces:\n  gravity: " + gravity + "\n  sun: {enabled: false}\n  moon: {enabled: false}\n  drag: {enabled: false}\n"
         "  srp: {enabled: false}\n  solid_earth_tides: " + tides + "\nearth_rotation: " + rotation + "\n";
}

ForceModel model(const std::string& text) { return prepare_models(read_scenario(config::Node::from_string(text, "tides.yaml"))); }

const std::array<Eigen::Quaterniond, 2> kNoError{Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};

PairState state(double phase) {
  PairState s;
  s.r_gcrf_m = {6.868e6 * Eigen::Vector3d(std::cos(phase), 0.3 * std::sin(phase), 0.95 * std::sin(phase)),
                6.868e6 * Eigen::Vector3d(std::cos(phase - 0.01), 0.3 * std::sin(phase - 0.01), 0.95 * std::sin(phase - 0.01))};
  s.v_gcrf_m_s = {Eigen::Vector3d(0, 0, 7618), Eigen::Vector3d(0, 0, 7618)};
  return s;
}

/// Closed-form degree-2 and 3 tidal potential (Love numbers k2, k3) of the instant's Sun and
/// Moon at r (ITRF), as in tests/tides: sum k_n GM_j/r_j (R/r_j)^n (R/r)^(n+1) P_n(cos psi).
double closed_form(const PairInstant& x, const Eigen::Vector3d& r, double k2, double k3) {
  double u = 0;
  for (const auto& [gm, s_gcrf] : {std::pair{constants::gm_sun_m3_s2, x.r_sun_gcrf_m}, std::pair{constants::gm_moon_m3_s2, x.r_moon_gcrf_m}}) {
    const Eigen::Vector3d s = x.rotation.R_itrf_gcrf * s_gcrf;
    const double c = s.dot(r) / (s.norm() * r.norm()), rj = s.norm();
    u += k2 * gm / rj * std::pow(kR / rj, 2) * std::pow(kR / r.norm(), 3) * (3 * c * c - 1) / 2;
    u += k3 * gm / rj * std::pow(kR / rj, 3) * std::pow(kR / r.norm(), 4) * (5 * c * c * c - 3 * c) / 2;
  }
  return u;
}

}  // namespace

// Guards the correction's wiring (Sun and Moon rotated to ITRF, the instant's time, the GM
// ratio, the sum into the field's term) with a point-mass Earth: term with tides minus the
// point mass is the gradient of the closed-form tidal potential (k_2 = 0.3004, the mean of
// Table 6.3's k_2m, which spread by 1.2 %: 1.5 % tolerance; Step 2 and degree 4 off), and the
// field off leaves the tides alone.
TEST(SolidEarthTides, PointMassPlusTidesIsTheClosedFormTidalAcceleration) {
  const std::string tides = "{enabled: true, frequency_dependence: false, degree_4: false}";
  const ForceModel with = model(scenario("{model: point_mass}", tides));
  const ForceModel without = model(scenario("{model: point_mass}", "{enabled: false}"));
  const ForceModel alone = model(scenario("{model: point_mass, enabled: false}", tides));
  double worst = 0;
  for (double t : {0.0, 3600.0, 40000.0}) {
    const PairState s = state(t / 5000.0);
    const PairInstant x = with.instant(t, s, kNoError);
    const auto a = with.evaluate(t, s, kNoError), b = without.evaluate(t, s, kNoError), c = alone.evaluate(t, s, kNoError);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d tide = a[k].term("gravity").a_gcrf_m_s2 - b[k].term("gravity").a_gcrf_m_s2;
      const Eigen::Vector3d r = x.satellites[k].r_itrf_m;
      Eigen::Vector3d grad;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d h = 10.0 * Eigen::Vector3d::Unit(i);
        grad[i] = (closed_form(x, r + h, 0.3004, 0.093) - closed_form(x, r - h, 0.3004, 0.093)) / 20.0;
      }
      const Eigen::Vector3d want = x.rotation.R_itrf_gcrf.transpose() * grad;
      EXPECT_LT((tide - want).norm(), 0.015 * want.norm()) << "t " << t << " satellite " << k;
      worst = std::max(worst, (tide - want).norm() / want.norm());
      EXPECT_GT(want.norm(), 1e-8);
      EXPECT_LT((c[k].term("gravity").a_gcrf_m_s2 - tide).norm(), 1e-6 * want.norm());
    }
  }
  std::printf("tidal acceleration against the closed form with the mean k_2: worst relative difference %.2e\n", worst);
}

// Guards the one-pass synthesis in the orbit (WeightPrefix of EIGEN-6S d/o 30 with the tide's
// degrees 2-4, Step 2 on) and the instant's hold (two evaluations at one time, then another
// time): the field term equals the field of the file's coefficients plus the tide's computed
// here from the same instant, to 1e-13 relative.
TEST(SolidEarthTides, FieldTermIsTheFieldOfTheSummedCoefficients) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const std::string file = test::data().file("gravity/eigen-6s.gfc").string();
  const std::string gravity = "{file: '" + file + "', degree: 30, time_variable: epoch}";
  const ForceModel f = model(scenario(gravity, "{enabled: true}"));
  const auto icgem = gravity::IcgemModel::read(file, 30);
  const Epoch epoch(time::parse_utc("2008-01-08T00:00:00", "test"));
  const tides::SolidEarthTide tide(tides::SolidEarthTideSettings{}, icgem.header().gm_m3_s2, icgem.header().radius_m);
  EXPECT_EQ(icgem.header().tide_system, "tide_free");
  for (double t : {100.0, 100.0, 7300.0, 100.0}) {
    const PairState s = state(t / 3000.0);
    const PairInstant x = f.instant(t, s, kNoError);
    const auto got = f.evaluate(t, s, kNoError);
    const std::array<tides::TideRaisingBody, 2> bodies{
        tides::TideRaisingBody{constants::gm_sun_m3_s2, x.rotation.R_itrf_gcrf * x.r_sun_gcrf_m},
        tides::TideRaisingBody{constants::gm_moon_m3_s2, x.rotation.R_itrf_gcrf * x.r_moon_gcrf_m}};
    const gravity::Coefficients d = tide.at(bodies, tides::tide_arguments(epoch.tt_at(t), x.rotation.era_rad));
    gravity::Coefficients sum = icgem.at_epoch_mjd_tt(epoch.tt.mjd());
    for (std::size_t i = 0; i < d.c.size(); ++i) sum.c[i] += d.c[i], sum.s[i] += d.s[i];
    const gravity::SphericalHarmonicField want_field(sum);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d want =
          x.rotation.R_itrf_gcrf.transpose() * want_field.potential_acceleration(x.satellites[k].r_itrf_m).acceleration_itrf_m_s2;
      EXPECT_LT((got[k].term("gravity").a_gcrf_m_s2 - want).norm(), 1e-13 * want.norm()) << "t " << t;
    }
  }
}

// Guards the corrections interpolated between nodes (forces.gravity.correction_step_s: 60, the
// solid Earth tide on EIGEN-6S d/o 30 with its time-variable terms interpolated daily): at the
// nodes (t = 0, 120, 7200 s) the field term equals the per-instant one to 1e-15 of the field;
// between them (t = 30, 150, 7230 s, after and out of order) it differs from it by less than
// the bound of linear interpolation, h^2/8 (2 pi / 12 h)^2 = 2.1e-5 of the tidal acceleration
// for the semi-diurnal waves (doubled for the margin of the diurnal and the Moon's motion), and
// by more than zero (the interpolation does act); a step that does not divide the daily
// time-variable nodes is refused, naming the key.
TEST(SolidEarthTides, CorrectionsInterpolatedBetweenNodes) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const std::string file = test::data().file("gravity/eigen-6s.gfc").string();
  const std::string base = "{file: '" + file + "', degree: 30";
  const ForceModel every = model(scenario(base + "}", "{enabled: true}"));
  const ForceModel nodes = model(scenario(base + ", correction_step_s: 60}", "{enabled: true}"));
  const ForceModel none = model(scenario(base + "}", "{enabled: false}"));
  double worst = 0, moved = 0;
  for (double t : {0.0, 30.0, 120.0, 150.0, 7200.0, 7230.0, 30.0}) {
    const PairState s = state(t / 3000.0);
    const auto a = every.evaluate(t, s, kNoError), b = nodes.evaluate(t, s, kNoError), c = none.evaluate(t, s, kNoError);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d exact = a[k].term("gravity").a_gcrf_m_s2, got = b[k].term("gravity").a_gcrf_m_s2;
      const double tide = (exact - c[k].term("gravity").a_gcrf_m_s2).norm();
      if (std::fmod(t, 60.0) == 0.0) {
        EXPECT_LT((got - exact).norm(), 1e-15 * exact.norm()) << "node t " << t;
      } else {
        EXPECT_LT((got - exact).norm(), 4.2e-5 * tide) << "t " << t;
        worst = std::max(worst, (got - exact).norm() / tide);
        moved = std::max(moved, (got - exact).norm());
      }
    }
  }
  EXPECT_GT(moved, 0.0);
  std::printf("interpolated corrections: worst %.2e of the tidal acceleration between nodes 60 s apart\n", worst);
  try {
    model(scenario(base + ", correction_step_s: 7}", "{enabled: true}"));
    ADD_FAILURE() << "a step that does not divide the daily nodes was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("correction_step_s"), std::string::npos) << e.what();
  }
}

// Guards the permanent tide's resolution: permanent_tide: field takes the field's tide system
// (a tide-free point mass keeps it: the mean of the tide is in the correction), remove takes
// A0 H0 k20 = -4.2007e-9 out of dC20 (the term changes by that C20's acceleration), and a field
// of unknown tide system with permanent_tide: field is refused, naming the key.
TEST(SolidEarthTides, PermanentTideFollowsTheFieldOrTheKey) {
  const std::string base = "{enabled: true, frequency_dependence: false, degree_4: false";
  const ForceModel keep = model(scenario("{model: point_mass}", base + ", permanent_tide: field}"));
  const ForceModel keep2 = model(scenario("{model: point_mass}", base + ", permanent_tide: keep}"));
  const ForceModel remove = model(scenario("{model: point_mass}", base + ", permanent_tide: remove}"));
  const PairState s = state(0.3);
  const PairInstant x = keep.instant(0.0, s, kNoError);
  const Eigen::Vector3d a_keep = keep.evaluate(0.0, s, kNoError)[0].term("gravity").a_gcrf_m_s2;
  EXPECT_EQ(a_keep, keep2.evaluate(0.0, s, kNoError)[0].term("gravity").a_gcrf_m_s2);
  const Eigen::Vector3d diff = remove.evaluate(0.0, s, kNoError)[0].term("gravity").a_gcrf_m_s2 - a_keep;
  // the acceleration of dCbar_20 = -(A0 H0 k20): low_degree with J2 = -C20 = sqrt(5) (A0 H0 k20)
  const double c20 = -4.4228e-8 * -0.31460 * 0.30190;
  const GravityModel j2 = GravityModel::low_degree(kGM, kR, -std::sqrt(5.0) * c20);
  const Eigen::Vector3d r = x.satellites[0].r_itrf_m;
  const Eigen::Vector3d want = x.rotation.R_itrf_gcrf.transpose() * (j2.evaluate(0, r).acceleration_itrf_m_s2 + kGM / std::pow(r.norm(), 3) * r);
  EXPECT_LT((diff - want).norm(), 1e-4 * want.norm());
  EXPECT_GT(want.norm(), 1e-9);

  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  // a copy of EIGEN-6S whose header states no tide system
  const auto dir = test::temp_dir("tides_unknown");
  std::ifstream in(test::data().file("gravity/eigen-6s.gfc"));
  std::ofstream out(dir / "unknown.gfc");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("tide_system", 0) != 0) out << line << "\n";
  out.close();
  const std::string gravity = "{file: '" + (dir / "unknown.gfc").string() + "', degree: 4}";
  try {
    model(scenario(gravity, "{enabled: true}"));
    FAIL() << "an unknown tide system was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("permanent_tide"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(model(scenario(gravity, "{enabled: true, permanent_tide: keep}")));
}

// Guards configs/scenarios/precise.yaml, the scenario with every model on: it reads and builds,
// and every registered force kind (terms and corrections) is on in it, so a kind added to the
// registry must be added there too.
TEST(SolidEarthTides, PreciseScenarioHasEveryRegisteredModelOn) {
  GRACELOOP_REQUIRE_DATA("tides/fes2004_Cnm-Snm.dat");
  const Scenario sc = read_scenario(test::source_dir() / "configs/scenarios/precise.yaml");
  std::vector<std::string> on;
  for (const auto& [name, build] : sc.forces) on.push_back(name);
  for (const auto& [name, build] : sc.corrections) on.push_back(name);
  for (const ForceKind& kind : force_kinds())
    EXPECT_NE(std::find(on.begin(), on.end(), std::string(kind.name)), on.end()) << kind.name << " is off in precise.yaml";
  EXPECT_EQ(sc.shadow, EclipseModel::conical);
  EXPECT_NO_THROW(prepare_models(sc));
}
