// Truth and background (lib/background) on real MPI ranks (CTest runs this program under
// mpiexec with 1 and 2 ranks): the mismatch of a background equal to the truth is exactly zero
// and leaves the recovery as it was; a background that lacks the ocean tide or holds the
// time-variable field at its mean gives the line-of-sight field of exactly what it lacks,
// checked against an independent synthesis (gravity::SphericalHarmonicField, the orbit's
// kernel, against the recovery's basis) of the model evaluated directly (tides::OceanTideModel,
// gravity::TimeVariableField); the result does not depend on the rank count; and a background
// without the ocean tide lifts the recovery's true errors far above its formal ones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "background/background.hpp"
#include "closed_loop.hpp"
#include "core/error.hpp"
#include "core/random.hpp"
#include "dynamics/gravitation.hpp"
#include "gfr/recovery.hpp"
#include "gravity/field.hpp"
#include "gravity/icgem.hpp"
#include "parallel/blacs.hpp"
#include "testing/testing.hpp"
#include "tides/ocean.hpp"

using namespace graceloop;

namespace {

/// The truth: the orbit stage's resolved config as far as the gravitation goes (the rest takes
/// its defaults): EIGEN-6S to d/o 60 with its time-variable terms, solid Earth and ocean tides.
const char* truth_yaml =
    "epoch_utc: '2008-01-08T00:00:00'\n"
    "forces:\n"
    "  gravity: {degree: 60}\n"
    "  solid_earth_tides: {enabled: true}\n"
    "  ocean_tides: {enabled: true}\n";

gfr::PairOrbit orbit(double days) {
  gfr::PairOrbit o = gfr::fixture::kepler_pair(days, 5.0);
  o.source = "kepler_pair with a truth config (test)";
  o.config_yaml = truth_yaml;
  return o;
}

background::Settings settings(const std::string& yaml) {
  const config::Node n = config::Node::from_string(yaml, "background.yaml");
  background::Settings s = background::Settings::read(n);
  n.finish();
  return s;
}

bool have_data() {
  return test::data().has("gravity/eigen-6s.gfc") && test::data().has("tides/fes2004_Cnm-Snm.dat") && test::data().has("eop/finals2000A.all");
}

/// e_AB . (a(r_B) - a(r_A)) of a field of coefficients [m/s^2].
double line_of_sight(const gravity::Coefficients& c, const Eigen::Vector3d& r_a, const Eigen::Vector3d& r_b) {
  const gravity::SphericalHarmonicField f(c, gravity::SphericalHarmonicField::Outputs::acceleration);
  const Eigen::Vector3d e = (r_b - r_a).normalized();
  return e.dot(f.potential_acceleration(r_b).acceleration_itrf_m_s2 - f.potential_acceleration(r_a).acceleration_itrf_m_s2);
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

/// The rotation, Sun and Moon of the truth config (for the independent references' arguments).
struct Truth {
  dynamics::GravitationConfig config;
  std::unique_ptr<dynamics::Gravitation> g;
  explicit Truth(double span_s) {
    config = dynamics::GravitationConfig::read(config::Node::from_string(truth_yaml, "truth"));
    g = std::make_unique<dynamics::Gravitation>(config.gravity, config.rotation, time::parse_utc("2008-01-08T00:00:00"), span_s,
                                                InputLocation{"truth"});
  }
};

}  // namespace

// Guards the first property of the seam: a background with the truth's own sections (and the
// time-variable field modelled) gives b = 0 exactly at every epoch, on any rank count, and no
// background at all is the truth and computes nothing.
TEST(Background, EqualToTheTruthIsExactlyZero) {
  if (!have_data()) GTEST_SKIP() << "needs EIGEN-6S, FES2004 and the EOP in the data directory";
  const auto world = parallel::Comm::world();
  EXPECT_TRUE(settings("").is_truth());
  EXPECT_TRUE(settings("time_variable: modelled").is_truth());
  const background::Settings same = settings("ocean_tides: {enabled: true}\nsolid_earth_tides: {enabled: true}");
  EXPECT_FALSE(same.is_truth());
  const std::vector<double> b = background::mismatch(same, orbit(0.1), world);
  ASSERT_EQ(b.size(), orbit(0.1).size());
  for (std::size_t i = 0; i < b.size(); ++i) ASSERT_EQ(b[i], 0.0) << "epoch " << i;
}

// Guards b of a background without the ocean tide: at every 50th epoch of 0.2 d it equals the
// line-of-sight difference of the FES2004 field (read and evaluated by tides::OceanTideModel at
// the instant's Doodson arguments, truncated to the truth's d/o 60, synthesised by
// SphericalHarmonicField in EIGEN-6S's GM and R) to 1e-9 of its largest value; and b on this run's ranks equals b
// computed on one rank, bit for bit.
TEST(Background, LeftOutOceanTideIsItsFieldAlongTheLineOfSight) {
  if (!have_data()) GTEST_SKIP() << "needs EIGEN-6S, FES2004 and the EOP in the data directory";
  const auto world = parallel::Comm::world();
  const gfr::PairOrbit o = orbit(0.2);
  const std::vector<double> b = background::mismatch(settings("ocean_tides: {enabled: false}"), o, world);
  const std::vector<double> one = background::mismatch(settings("ocean_tides: {enabled: false}"), o, world.split(world.rank(), 0));
  EXPECT_EQ(b, one);
  const Truth truth(o.t_tt_s.back());
  const tides::OceanTideModel fes = tides::OceanTideModel::read(test::data().file("tides/fes2004_Cnm-Snm.dat")).truncated(60);
  const double scale = max_abs(b);
  EXPECT_GT(scale, 1e-9);  // the ocean tide's ~1e-8 m/s^2 along the line of sight
  for (std::size_t i = 0; i < o.size(); i += 50) {
    const dynamics::PairInstant x = truth.g->instant(o.t_tt_s[i]);
    const gravity::Coefficients c =
        fes.at(tides::tide_arguments(x.epoch->tt_at(x.t_s), x.rotation.era_rad), truth.g->field().gm_m3_s2, truth.g->field().radius_m);
    EXPECT_NEAR(b[i], line_of_sight(c, o.r_a_itrf_m[i], o.r_b_itrf_m[i]), 1e-9 * scale) << "epoch " << i;
  }
}

// Guards b of a background that holds the field's time-variable terms at their mean over the
// span: it is the line-of-sight field of the truth's interpolated coefficients at t (daily
// nodes, as the orbit stage had them) minus the model's exact mean over the span, to 1e-9 of
// its largest value at every 50th epoch.
TEST(Background, MeanFieldLeavesTheVariationWithinTheSpan) {
  if (!have_data()) GTEST_SKIP() << "needs EIGEN-6S, FES2004 and the EOP in the data directory";
  const auto world = parallel::Comm::world();
  const gfr::PairOrbit o = orbit(0.5);
  const std::vector<double> b = background::mismatch(settings("time_variable: mean"), o, world);
  const gravity::IcgemModel model = gravity::IcgemModel::read(test::data().file("gravity/eigen-6s.gfc"), 60);
  const double mjd = time::to_tt(time::parse_utc("2008-01-08T00:00:00")).mjd();
  const gravity::TimeVariableField field(model, mjd, 86400.0, -600.0, o.t_tt_s.back() + 600.0);
  gravity::Coefficients mean = model.mean_over_mjd_tt(mjd, mjd + o.t_tt_s.back() / 86400.0);
  const double scale = max_abs(b);
  EXPECT_GT(scale, 1e-13);
  for (std::size_t i = 0; i < o.size(); i += 50) {
    gravity::Coefficients d = field.coefficients_at(o.t_tt_s[i]);
    for (std::size_t k = 0; k < d.c.size(); ++k) d.c[k] -= mean.c[k], d.s[k] -= mean.s[k];
    EXPECT_NEAR(b[i], line_of_sight(d, o.r_a_itrf_m[i], o.r_b_itrf_m[i]), 1e-9 * scale) << "epoch " << i;
  }
}

// Guards the refusals: an unknown key in a background section names it, an unknown
// time_variable names the choices, and an orbit file without the orbit stage's config names
// the file and the attribute.
TEST(Background, RefusesWhatItCannotUse) {
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string key = message([] { settings("ocean_tides: {enabled: true, flie: x.dat}"); });
  EXPECT_NE(key.find("ocean_tides.flie"), std::string::npos) << key;
  EXPECT_NE(key.find("background.yaml"), std::string::npos) << key;
  const std::string tv = message([] { settings("time_variable: yes"); });
  EXPECT_NE(tv.find("modelled"), std::string::npos) << tv;
  gfr::PairOrbit bare = gfr::fixture::kepler_pair(0.01, 5.0);
  const std::string none = message([&] { background::mismatch(settings("ocean_tides: {enabled: false}"), bare, parallel::Comm::world()); });
  EXPECT_NE(none.find("kepler_pair"), std::string::npos) << none;
  EXPECT_NE(none.find("config"), std::string::npos) << none;
  bare.config_yaml = "source: write_pair_orbit\n";
  const std::string other = message([&] { background::mismatch(settings("ocean_tides: {enabled: false}"), bare, parallel::Comm::world()); });
  EXPECT_NE(other.find("not written by the orbit stage"), std::string::npos) << other;
}

// Guards the point of it all (issue 21's acceptance): 2 days at d/o 12 with white noise of
// 1e-11 m/s^2 and a background without the ocean tide. With the background equal to the truth
// the solution is bit for bit the one without a background, and its true errors match the
// formal ones (median degree ratio within 0.5..2); without the ocean tide the true errors rise
// more than 100-fold and stand above the formal ones (median degree ratio above 2), which the
// re-scaled formal errors (sigma0 absorbs part of the mismatch) do not follow.
TEST(Background, LeftOutOceanTideLiftsTrueErrorsAboveFormal) {
  if (!have_data()) GTEST_SKIP() << "needs EIGEN-6S, FES2004 and the EOP in the data directory";
  const auto world = parallel::Comm::world();
  const auto grid = parallel::BlacsGrid::squarest(world);
  const int degree = 12;
  const gfr::Settings s = gfr::Settings::read(
      config::Node::from_string("max_degree: 12\niterations: 1\nblock_size: 32\nbatch_size: 1000\n", "test.yaml"));
  const gfr::PairOrbit o = orbit(2.0);
  const gfr::Coefficients reference = gfr::fixture::synthetic_field(degree);
  const gfr::Parameters params(2, degree);
  const gfr::GradientBasis basis = gfr::gravity_basis(gfr::fixture::gm, gfr::fixture::radius, degree);
  const std::vector<double> noise = GaussianStream({3, "background", "test", "lri", ""}).samples(0, static_cast<long>(o.size()));
  std::vector<double> white(noise.size());
  std::transform(noise.begin(), noise.end(), white.begin(), [](double z) { return 1e-11 * z; });
  auto solve = [&](const std::vector<double>& b) {
    const gfr::Observations obs = gfr::synthesise(basis, params, reference, o, white, s.model, world, -1, b);
    gfr::Recovery r = gfr::recover(world, grid, s, basis, params, o, obs);
    EXPECT_TRUE(r.ok()) << r.problem;
    return r;
  };
  auto median_ratio = [&](const gfr::Recovery& r) {
    const std::vector<double> ref = params.values(reference);
    std::vector<double> diff(ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) diff[i] = r.x[i] - ref[i];
    const auto t = gfr::degree_rms_geoid_m(params, diff, 1.0), f = gfr::degree_rms_geoid_m(params, r.formal, 1.0);
    std::vector<double> ratio;
    for (int n = 2; n <= degree; ++n) ratio.push_back(t[static_cast<std::size_t>(n)] / f[static_cast<std::size_t>(n)]);
    std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
    return std::pair{ratio[ratio.size() / 2], std::sqrt(std::inner_product(diff.begin(), diff.end(), diff.begin(), 0.0))};
  };
  const gfr::Recovery plain = solve({});
  const gfr::Recovery same = solve(background::mismatch(settings("ocean_tides: {enabled: true}"), o, world));
  EXPECT_EQ(same.x, plain.x);
  const gfr::Recovery lacking = solve(background::mismatch(settings("ocean_tides: {enabled: false}"), o, world));
  const auto [ratio_plain, error_plain] = median_ratio(plain);
  const auto [ratio_lacking, error_lacking] = median_ratio(lacking);
  EXPECT_GT(ratio_plain, 0.5);
  EXPECT_LT(ratio_plain, 2.0);
  EXPECT_GT(error_lacking, 100 * error_plain);
  EXPECT_GT(ratio_lacking, 2.0);
  if (world.rank() == 0)
    std::printf("ocean tide left out: true error %.3e (with it: %.3e), median true/formal %.2f (with it: %.2f)\n", error_lacking,
                error_plain, ratio_lacking, ratio_plain);
}
