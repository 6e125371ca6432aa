// Spherical-harmonic synthesis (lib/gravity/field) against independent references:
// GeographicLib's SphericalHarmonic (a second implementation: Clenshaw summation in
// spherical coordinates), analytic point-mass + J2 formulas, central differences, Laplace;
// the time-variable field against the static field and the interpolation error bound.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "core/error.hpp"
#include "gravity/basis.hpp"
#include "gravity/field.hpp"
#include "reference.hpp"
#include "testing/testing.hpp"

namespace graceloop::gravity {
namespace {

constexpr double kR = 0.6378136460e7;
constexpr double kEpochMjd = 54473.0;  // 2008-01-08 00:00 TT (MJD)

Coefficients eigen6s(int degree) {
  return IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), degree).at_epoch_mjd_tt(kEpochMjd);
}

// Guards the whole synthesis (recursion, weights, derivative rules, extended exponents near
// the poles) for the acceptance criterion: EIGEN-6S at d/o 90 and 240, 1,000 random points
// 300-800 km up including both poles exactly and points within 1e-6..1e-2 rad of the axis;
// acceleration to 1e-12 relative (of |a|), potential to 1e-13 relative.
// Reference: GeographicLib::SphericalHarmonic (independent implementation).
void compare_with_geographiclib(int degree) {
  const Coefficients cf = eigen6s(degree);
  const SphericalHarmonicField field(cf);
  const test::GeographicLibField ref(cf);
  auto points = test::random_points(1000, kR + 300e3, kR + 800e3, 42u + static_cast<unsigned>(degree));
  for (double colat : {1e-6, 1e-4, 1e-2, M_PI - 1e-5}) {
    const double r = kR + 500e3;
    points.emplace_back(r * std::sin(colat) * std::cos(1.0), r * std::sin(colat) * std::sin(1.0), r * std::cos(colat));
  }
  double worst_a = 0, worst_u = 0;
  for (const auto& p : points) {
    const auto got = field.potential_acceleration(p);
    const auto want = ref(p);
    worst_a = std::max(worst_a, (got.acceleration_itrf_m_s2 - want.acceleration_m_s2).norm() / want.acceleration_m_s2.norm());
    worst_u = std::max(worst_u, std::abs(got.potential_m2_s2 - want.potential_m2_s2) / std::abs(want.potential_m2_s2));
    // the tensor path carries U and a too (a table one degree higher): same answer
    const auto full = field.gravity_gradient(p);
    ASSERT_NEAR(full.potential_m2_s2, got.potential_m2_s2, 1e-13 * std::abs(want.potential_m2_s2));
    ASSERT_LT((full.acceleration_itrf_m_s2 - got.acceleration_itrf_m_s2).norm(), 1e-13 * want.acceleration_m_s2.norm());
  }
  EXPECT_LT(worst_a, 1e-12) << "d/o " << degree;
  EXPECT_LT(worst_u, 1e-13) << "d/o " << degree;
  std::printf("d/o %d: worst relative difference to GeographicLib: acceleration %.2e, potential %.2e\n", degree,
              worst_a, worst_u);
}

TEST(GravityField, AgreesWithGeographicLibDegree90) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  compare_with_geographiclib(90);
}

TEST(GravityField, AgreesWithGeographicLibDegree240) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  compare_with_geographiclib(240);
}

// Guards the second-derivative weights (derivative rules applied twice, m = 0 conjugation):
// the tensor equals central differences of the acceleration (h = 20 m, error ~1e-13 of |T|)
// and its trace vanishes (Laplace), d/o 240 at 200 random points incl. the poles.
TEST(GravityField, GradientMatchesDifferencesOfAccelerationAndIsTraceFree) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const SphericalHarmonicField field(eigen6s(240));
  const double h = 20.0;
  for (const auto& p : test::random_points(200, kR + 300e3, kR + 800e3, 7u)) {
    const auto g = field.gravity_gradient(p);
    const double scale = g.gradient_itrf_1_s2.norm();
    Eigen::Matrix3d fd;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d dp = h * Eigen::Vector3d::Unit(j);
      fd.col(j) = (field.potential_acceleration(p + dp).acceleration_itrf_m_s2 -
                   field.potential_acceleration(p - dp).acceleration_itrf_m_s2) / (2 * h);
    }
    EXPECT_LT((fd - g.gradient_itrf_1_s2).norm(), 1e-8 * scale);
    EXPECT_LT((g.gradient_itrf_1_s2 - g.gradient_itrf_1_s2.transpose()).norm(), 1e-14 * scale);
    EXPECT_LT(std::abs(g.gradient_itrf_1_s2.trace()), 1e-13 * scale);
  }
}

// Guards the tensor against a closed form: U = GM/r + GM R^2 C20 (3 z^2 - r^2) / (2 r^5)
// (C20 = sqrt(5) Cbar20, unnormalized J2 term), differentiated by hand:
// d2(1/r) = 3 x_i x_j / r^5 - delta_ij / r^3, and for f = (3 z^2 - r^2)/(2 r^5)
// d2f = 3 d_iz d_jz/r^5 - 15 z (d_iz x_j + d_jz x_i)/r^7 - 15/2 z^2 d_ij/r^7
//       + 105/2 z^2 x_i x_j/r^9 + 3/2 d_ij/r^5 - 15/2 x_i x_j/r^7.
TEST(GravityField, J2OnlyTensorMatchesClosedForm) {
  Coefficients cf;
  cf.gm_m3_s2 = 0.3986004415e15, cf.radius_m = kR, cf.degree = 2;
  cf.c.assign(6, 0.0), cf.s.assign(6, 0.0), cf.sigma_c.assign(6, 0.0), cf.sigma_s.assign(6, 0.0);
  cf.c[0] = 1.0, cf.c[3] = -4.84165299820e-04;
  const SphericalHarmonicField field(cf);
  const double mu = cf.gm_m3_s2 * kR * kR * std::sqrt(5.0) * cf.c[3];
  for (const auto& p : test::random_points(50, kR + 300e3, kR + 800e3, 3u)) {
    const double r = p.norm(), z = p.z();
    Eigen::Matrix3d t;
    Eigen::Vector3d a;
    for (int i = 0; i < 3; ++i) {
      const double di = i == 2 ? 1.0 : 0.0;
      a(i) = -cf.gm_m3_s2 * p(i) / std::pow(r, 3) +
             mu * (3 * z * di / std::pow(r, 5) - 7.5 * z * z * p(i) / std::pow(r, 7) + 1.5 * p(i) / std::pow(r, 5));
      for (int j = 0; j < 3; ++j) {
        const double dj = j == 2 ? 1.0 : 0.0, dij = i == j ? 1.0 : 0.0;
        const double pm = 3 * p(i) * p(j) / std::pow(r, 5) - dij / std::pow(r, 3);
        const double f = 3 * di * dj / std::pow(r, 5) - 15 * z * (di * p(j) + dj * p(i)) / std::pow(r, 7) -
                         7.5 * z * z * dij / std::pow(r, 7) + 52.5 * z * z * p(i) * p(j) / std::pow(r, 9) +
                         1.5 * dij / std::pow(r, 5) - 7.5 * p(i) * p(j) / std::pow(r, 7);
        t(i, j) = cf.gm_m3_s2 * pm + mu * f;
      }
    }
    const auto g = field.gravity_gradient(p);
    EXPECT_LT((g.gradient_itrf_1_s2 - t).norm(), 1e-14 * t.norm());
    EXPECT_LT((g.acceleration_itrf_m_s2 - a).norm(), 1e-14 * a.norm());
  }
}

// Guards the extended-exponent sectorials and the column path: with a random d/o 2190 field
// (Kaula-like), at and near the poles (colatitude 0, 1e-8 ... 0.1 rad, also the south pole)
// and at a mid-latitude point, nothing overflows or becomes NaN and U and a equal
// GeographicLib's (which scales its Clenshaw sums) to 1e-13 (measured: 4e-15).
// (Acceleration-only tables keep the test at 0.15 GB; the tensor uses the same harmonics one
// degree higher and is checked at d/o 1000 below.)
TEST(GravityField, Degree2190AtAndNearThePolesStaysFiniteAndAgrees) {
  const Coefficients cf = test::random_field(2190, 11u);
  const SphericalHarmonicField field(cf, SphericalHarmonicField::Outputs::acceleration);
  const test::GeographicLibField ref(cf);
  const double r = kR + 300e3;
  double worst_a = 0, worst_u = 0;
  for (double colat : {0.0, 1e-8, 1e-4, 1e-2, 0.1, 1.0, M_PI - 1e-3, M_PI}) {
    const Eigen::Vector3d p(r * std::sin(colat) * std::cos(0.3), r * std::sin(colat) * std::sin(0.3), r * std::cos(colat));
    const auto g = field.potential_acceleration(p);
    {
      const auto want = ref(p);
      worst_a = std::max(worst_a, (g.acceleration_itrf_m_s2 - want.acceleration_m_s2).norm() / want.acceleration_m_s2.norm());
      worst_u = std::max(worst_u, std::abs(g.potential_m2_s2 - want.potential_m2_s2) / want.potential_m2_s2);
    }
    ASSERT_TRUE(std::isfinite(g.potential_m2_s2) && g.acceleration_itrf_m_s2.allFinite()) << "colatitude " << colat;
    const auto want = ref(p);
    EXPECT_LT((g.acceleration_itrf_m_s2 - want.acceleration_m_s2).norm(), 1e-13 * want.acceleration_m_s2.norm())
        << "colatitude " << colat;
    EXPECT_NEAR(g.potential_m2_s2, want.potential_m2_s2, 1e-13 * std::abs(want.potential_m2_s2));
  }
  std::printf("d/o 2190 at/near the poles: worst relative difference to GeographicLib: acceleration %.2e, potential %.2e\n",
              worst_a, worst_u);
}

// Guards the tensor at high degree near and at the poles: finite, symmetric, trace-free
// (Laplace) to 1e-11 of |T|, random d/o 1000 field.
TEST(GravityField, HighDegreeTensorAtThePolesIsFiniteAndTraceFree) {
  const SphericalHarmonicField field(test::random_field(1000, 12u));
  const double r = kR + 300e3;
  for (double colat : {0.0, 1e-8, 1e-3, 0.05, 1.2, M_PI}) {
    const Eigen::Vector3d p(r * std::sin(colat) * std::cos(2.0), r * std::sin(colat) * std::sin(2.0), r * std::cos(colat));
    const auto g = field.gravity_gradient(p);
    ASSERT_TRUE(std::isfinite(g.potential_m2_s2) && g.acceleration_itrf_m_s2.allFinite() && g.gradient_itrf_1_s2.allFinite())
        << "colatitude " << colat;
    EXPECT_LT(std::abs(g.gradient_itrf_1_s2.trace()), 1e-11 * g.gradient_itrf_1_s2.norm()) << "colatitude " << colat;
  }
}

// The time-variable field (TimeVariableField): EIGEN-6S d/o 90 over a month from 2008-01-08
// with daily nodes. Guards (1) the interpolated weight rows, also near the poles (where rows
// 0..51 run through the extended-exponent column branch): at the nodes it equals the static
// field of the coefficients at that time, between nodes the static field of the interpolated
// coefficients, and GeographicLib's synthesis (an independent implementation) of them; (2) the interpolation
// error bound stated in field.hpp, |C_interp - C(t)| <= h^2/8 sum_P (2 pi/P)^2 |A_P|, per
// coefficient over the month, and that the bound is nearly reached (so that a coarser
// scheme, e.g. holding the node values, fails); (3) the span check.
TEST(TimeVariableField, NodesInterpolationAndErrorBound) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto model = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), 90);
  const double day = 86400.0, span = 30 * day;
  const TimeVariableField tv(model, kEpochMjd, day, -600.0, span + 600.0);
  EXPECT_EQ(tv.time_variable_degree(), 50);
  auto points = test::random_points(50, kR + 300e3, kR + 800e3, 7u);
  for (double colat : {1e-9, 1e-6, 1e-4, M_PI - 1e-7}) {  // near the poles: the column (extended-exponent) branch
    const double r = kR + 500e3;
    points.emplace_back(r * std::sin(colat) * std::cos(1.0), r * std::sin(colat) * std::sin(1.0), r * std::cos(colat));
  }
  for (double t : {0.0, day, 17 * day, 17.4 * day}) {
    const bool node = t == std::floor(t / day) * day;
    // at a node: the field of the coefficients there; between nodes: the (static) field of
    // the interpolated coefficients, same synthesis, so equal to rounding
    const SphericalHarmonicField f(node ? model.at_epoch_mjd_tt(kEpochMjd + t / day) : tv.coefficients_at(t));
    for (const auto& p : points) {
      const auto a = tv.potential_acceleration(t, p), b = f.potential_acceleration(p);
      ASSERT_LT((a.acceleration_itrf_m_s2 - b.acceleration_itrf_m_s2).norm(), 1e-14 * b.acceleration_itrf_m_s2.norm()) << t;
      ASSERT_NEAR(a.potential_m2_s2, b.potential_m2_s2, 1e-14 * b.potential_m2_s2) << t;
    }
  }
  double worst = 0;
  for (double t : {0.37 * day, 5.5 * day, 29.99 * day}) {
    const test::GeographicLibField ref(tv.coefficients_at(t));
    for (const auto& p : points) {
      const auto a = tv.potential_acceleration(t, p);
      const auto want = ref(p);
      worst = std::max(worst, (a.acceleration_itrf_m_s2 - want.acceleration_m_s2).norm() / want.acceleration_m_s2.norm());
    }
  }
  EXPECT_LT(worst, 1e-12);
  // the time variation seen by the synthesis: a mid-interval value differs from the node's
  const Eigen::Vector3d p0 = points.front();
  const double da = (tv.potential_acceleration(0.5 * day, p0).acceleration_itrf_m_s2 -
                     tv.potential_acceleration(0.0, p0).acceleration_itrf_m_s2).norm();
  EXPECT_GT(da, 1e-13);

  // interpolation error bound per coefficient
  std::vector<double> bound_c(model.static_part().c.size(), 0.0), bound_s(bound_c.size(), 0.0);
  std::map<std::pair<std::size_t, double>, std::array<double, 4>> periodic;  // (index, P) -> cos c, cos s, sin c, sin s
  for (const auto& term : model.terms()) {
    if (term.kind == IcgemModel::Term::Kind::trend) continue;
    auto& a = periodic[{term.index, term.period_y}];
    const int o = term.kind == IcgemModel::Term::Kind::cosine ? 0 : 2;
    a[o] = term.c, a[o + 1] = term.s;
  }
  for (const auto& [key, a] : periodic) {
    const double w = 2 * std::numbers::pi / (key.second * 365.25 * day);
    bound_c[key.first] += day * day / 8 * w * w * std::hypot(a[0], a[2]);
    bound_s[key.first] += day * day / 8 * w * w * std::hypot(a[1], a[3]);
  }
  double ratio = 0;
  for (int i = 0; i < 600; ++i) {
    const double t = (i + 0.5) * span / 600;
    const auto got = tv.coefficients_at(t), exact = model.at_epoch_mjd_tt(kEpochMjd + t / day);
    for (std::size_t k = 0; k < got.c.size(); ++k) {
      const double ec = std::abs(got.c[k] - exact.c[k]), es = std::abs(got.s[k] - exact.s[k]);
      const double slack = 8 * std::numeric_limits<double>::epsilon() * std::abs(exact.c[k]);
      ASSERT_LE(ec, bound_c[k] * (1 + 1e-9) + slack) << "C index " << k << " t " << t;
      ASSERT_LE(es, bound_s[k] * (1 + 1e-9) + 8 * std::numeric_limits<double>::epsilon() * std::abs(exact.s[k]));
      if (bound_c[k] > 1e-18) ratio = std::max(ratio, ec / bound_c[k]);
    }
  }
  EXPECT_GT(ratio, 0.5);
  std::printf("interpolation error / bound, worst over the month: %.3f; C20 bound %.3g\n", ratio, bound_c[detail::tri(2, 0)]);
  EXPECT_THROW(tv.potential_acceleration(span + 2 * day, p0), PreconditionError);
  EXPECT_THROW(tv.potential_acceleration(-2 * day, p0), PreconditionError);  // nodes from the one before t_begin
}

// A correction of the low degrees (the tides' way in, WeightPrefix): the field's synthesis
// with corrected() rows equals the synthesis of a field built from the summed coefficients, for
// the static field and for the time-variable one between nodes, with a correction of degree 4
// (solid tides) and of degree 100 (ocean tides: truncated to the field's 90), also near the
// poles; an empty correction changes nothing. Guards the row bookkeeping of the prefix (rows
// n carry degree n - 1's acceleration weights and degree n's potential).
TEST(FieldCorrection, OnePassEqualsTheFieldOfTheSummedCoefficients) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto model = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), 90);
  const double day = 86400.0;
  const TimeVariableField tv(model, kEpochMjd, day, -600.0, 3 * day);
  const SphericalHarmonicField fixed(model.at_epoch_mjd_tt(kEpochMjd), SphericalHarmonicField::Outputs::acceleration);
  auto delta_of = [](int degree, unsigned seed) {
    Coefficients d;
    d.degree = degree, d.gm_m3_s2 = 1, d.radius_m = 1;  // the field's GM and R are used
    d.c.assign(tri_index(degree, degree) + 1, 0.0), d.s.assign(d.c.size(), 0.0);
    for (int n = 2; n <= degree; ++n)
      for (int m = 0; m <= n; ++m) {
        d.c[tri_index(n, m)] = 1e-9 * std::sin(seed + 7.0 * n + m) / n;
        if (m > 0) d.s[tri_index(n, m)] = 1e-9 * std::cos(seed + 3.0 * n - m) / n;
      }
    return d;
  };
  auto sum = [](Coefficients a, const Coefficients& d) {
    for (std::size_t k = 0; k < a.c.size() && k < d.c.size(); ++k) a.c[k] += d.c[k], a.s[k] += d.s[k];
    return a;
  };
  auto points = test::random_points(30, kR + 300e3, kR + 800e3, 11u);
  for (double colat : {1e-9, 1e-4, M_PI - 1e-7}) {
    const double r = kR + 500e3;
    points.emplace_back(r * std::sin(colat) * std::cos(1.0), r * std::sin(colat) * std::sin(1.0), r * std::cos(colat));
  }
  for (int degree : {4, 100}) {
    const Coefficients d = delta_of(degree, static_cast<unsigned>(degree));
    const WeightPrefix pf = fixed.corrected(d);
    EXPECT_EQ(pf.rows, std::min(degree, 90) + 1);
    const SphericalHarmonicField want_fixed(sum(model.at_epoch_mjd_tt(kEpochMjd), d));
    const double t = 1.37 * day;
    const WeightPrefix pt = tv.corrected(t, d);
    EXPECT_EQ(pt.rows, std::max(51, std::min(degree, 90) + 1));
    const SphericalHarmonicField want_tv(sum(tv.coefficients_at(t), d));
    for (const auto& p : points) {
      const auto a = fixed.potential_acceleration(p, pf), b = want_fixed.potential_acceleration(p);
      ASSERT_LT((a.acceleration_itrf_m_s2 - b.acceleration_itrf_m_s2).norm(), 1e-14 * b.acceleration_itrf_m_s2.norm()) << degree;
      ASSERT_NEAR(a.potential_m2_s2, b.potential_m2_s2, 1e-14 * b.potential_m2_s2);
      const auto c = tv.static_field().potential_acceleration(p, pt), e = want_tv.potential_acceleration(p);
      ASSERT_LT((c.acceleration_itrf_m_s2 - e.acceleration_itrf_m_s2).norm(), 1e-14 * e.acceleration_itrf_m_s2.norm()) << degree;
      // the correction is seen: 1e-9 coefficients move the acceleration by far more than round-off
      ASSERT_GT((a.acceleration_itrf_m_s2 - fixed.potential_acceleration(p).acceleration_itrf_m_s2).norm(), 1e-12);
    }
  }
  Coefficients none = delta_of(2, 0);
  std::fill(none.c.begin(), none.c.end(), 0.0), std::fill(none.s.begin(), none.s.end(), 0.0);
  const Eigen::Vector3d p = points.front();
  EXPECT_EQ(fixed.potential_acceleration(p, fixed.corrected(none)).acceleration_itrf_m_s2, fixed.potential_acceleration(p).acceleration_itrf_m_s2);
  EXPECT_THROW(fixed.potential_acceleration(p, WeightPrefix{3, {1.0}}), PreconditionError);
}

}  // namespace
}  // namespace graceloop::gravity
