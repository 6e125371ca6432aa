// The instruction-set paths of the gravity kernels (gravity/isa.hpp): every path this CPU runs
// gives the baseline path's results to round-off (same inputs: fields of degree 90 and 1000,
// points at and near the poles), and the choice of a path from GRACELOOP_ISA.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "gravity/basis.hpp"
#include "gravity/field.hpp"
#include "gravity/isa.hpp"
#include "reference.hpp"
#include "testing/testing.hpp"

namespace graceloop::gravity {
namespace {

constexpr double kR = 0.6378136460e7;

// The paths differ in their rounding only: the AVX2 and AVX-512 copies contract a*b + c into
// fused multiply-adds, the baseline does not. On white fields (every term of the same size,
// so that an error in any one shows) the difference grows with the degree N, as the
// recursion's round-off does; bound on the difference to the baseline, relative to the
// field's size (see field_difference): 5e-15 (N + 1), i.e. 4.6e-13 at d/o 90 and 5.0e-12 at
// d/o 1000. Measured (AMD EPYC with AVX-512; the AVX-512 and AVX2 copies alike): U, a, T
// 1.07e-13, 1.05e-13, 1.01e-13 at d/o 90 and 1.38e-12, 1.42e-12, 1.55e-12 at d/o 1000; design
// rows 6.5e-14 (d/o 90) and 4.3e-13 (d/o 500). Each path differs from GeographicLib's sums of
// the same d/o 90 field by 1.2e-12, ten times more. One wrong term of the highest degree
// changes the result by about 1e-3 of its size.
double bound(int degree) { return 5e-15 * (degree + 1); }
// The time-variable field (EIGEN-6S, dominated by GM/r) relative to |U| and |a|: 1e-16
// (measured 2.9e-18).
constexpr double kTimeVariableBound = 1e-16;

/// The baseline path of this build (the only path of a native build).
Isa baseline() { return supported_isas().back(); }

/// A field in which every term matters: random_field's coefficients times n^2 (a white
/// spectrum, about 1e-5 per coefficient) without the central term.
Coefficients white_field(int degree, unsigned seed) {
  Coefficients cf = test::random_field(degree, seed);
  cf.c[0] = 0.0;
  for (int n = 2; n <= degree; ++n)
    for (int m = 0; m <= n; ++m) cf.c[tri_index(n, m)] *= double(n) * n, cf.s[tri_index(n, m)] *= double(n) * n;
  return cf;
}

/// 60 random points at radii where (R/r)^degree is 1/2 to 0.4 (so that the highest degrees are
/// not attenuated away; the first two exactly at the poles) and points 1e-8 .. 1e-2 rad from the
/// axis, where high orders take the extended-exponent column path.
std::vector<Eigen::Vector3d> points(int degree, unsigned seed) {
  const double r = kR * std::exp2(1.0 / degree), r_max = kR * std::pow(2.5, 1.0 / degree);
  auto pts = test::random_points(60, r, r_max, seed);
  for (double colat : {1e-8, 1e-6, 1e-4, 1e-2, M_PI - 1e-5})
    pts.emplace_back(r * std::sin(colat) * std::cos(0.7), r * std::sin(colat) * std::sin(0.7), r * std::cos(colat));
  return pts;
}

/// Differences of U, a, T between a path and the baseline: the largest over the points,
/// relative to the RMS over the points of |U|, |a|, |T| (a field's scale: a white field has
/// points where U or a happen to be near 0).
struct Worst {
  double u = 0, a = 0, t = 0;
};
Worst field_difference(const Coefficients& cf, Isa isa, const std::vector<Eigen::Vector3d>& pts) {
  const SphericalHarmonicField base(cf, SphericalHarmonicField::Outputs::acceleration_and_gradient, baseline());
  const SphericalHarmonicField field(cf, SphericalHarmonicField::Outputs::acceleration_and_gradient, isa);
  Worst diff, size;
  for (const auto& p : pts) {
    const auto want = base.gravity_gradient(p), got = field.gravity_gradient(p);
    const auto want_a = base.potential_acceleration(p), got_a = field.potential_acceleration(p);
    EXPECT_TRUE(std::isfinite(got.potential_m2_s2) && got.gradient_itrf_1_s2.allFinite());
    diff.u = std::max({diff.u, std::abs(got.potential_m2_s2 - want.potential_m2_s2),
                       std::abs(got_a.potential_m2_s2 - want_a.potential_m2_s2)});
    diff.a = std::max({diff.a, (got.acceleration_itrf_m_s2 - want.acceleration_itrf_m_s2).norm(),
                       (got_a.acceleration_itrf_m_s2 - want_a.acceleration_itrf_m_s2).norm()});
    diff.t = std::max(diff.t, (got.gradient_itrf_1_s2 - want.gradient_itrf_1_s2).norm());
    size.u += want.potential_m2_s2 * want.potential_m2_s2;
    size.a += want.acceleration_itrf_m_s2.squaredNorm();
    size.t += want.gradient_itrf_1_s2.squaredNorm();
  }
  const double count = static_cast<double>(pts.size());
  return {diff.u / std::sqrt(size.u / count), diff.a / std::sqrt(size.a / count), diff.t / std::sqrt(size.t / count)};
}

/// The same for the design rows: the largest difference relative to the largest entry.
double basis_difference(int nmax, Isa isa, const std::vector<Eigen::Vector3d>& pts) {
  const Coefficients cf = test::random_field(2, 1u);  // GM, R only
  const BasisGradient base(cf.gm_m3_s2, cf.radius_m, nmax, baseline());
  const BasisGradient basis(cf.gm_m3_s2, cf.radius_m, nmax, isa);
  std::vector<double> c0(base.size()), s0(base.size()), c1(base.size()), s1(base.size());
  const Eigen::Vector3d e(0.48, -0.6, 0.64);
  double diff = 0, size = 0;
  for (const auto& p : pts) {
    base.projected(p, e, c0, s0);
    basis.projected(p, e, c1, s1);
    for (std::size_t k = 0; k < c0.size(); ++k) {
      size = std::max({size, std::abs(c0[k]), std::abs(s0[k])});
      diff = std::max({diff, std::abs(c1[k] - c0[k]), std::abs(s1[k] - s0[k])});
    }
  }
  return diff / size;
}

// Guards the compiled copies: each path the CPU runs (AVX-512, AVX2 + FMA on this machine)
// gives the baseline's U, a, T and design rows to bound(N), at d/o 90 and 1000 (white fields,
// in which one wrong term of the highest degree changes the result by ~1e-3), at and near the
// poles. Without AVX2 only the baseline runs and the test compares it with itself.
TEST(GravityIsa, EveryPathAgreesWithTheBaselineToRoundOff) {
  for (Isa isa : supported_isas()) {
    for (int degree : {90, 1000}) {
      auto pts = points(degree, 5u);
      if (degree > 500) pts.erase(pts.begin() + 10, pts.end() - 5);  // keep the poles and the axis points
      const auto w = field_difference(white_field(degree, 20u + static_cast<unsigned>(degree)), isa, pts);
      std::printf("%s vs %s, d/o %d: potential %.2e, acceleration %.2e, tensor %.2e\n", isa_name(isa),
                  isa_name(baseline()), degree, w.u, w.a, w.t);
      EXPECT_LT(w.u, bound(degree)) << isa_name(isa) << " d/o " << degree;
      EXPECT_LT(w.a, bound(degree)) << isa_name(isa) << " d/o " << degree;
      EXPECT_LT(w.t, bound(degree)) << isa_name(isa) << " d/o " << degree;
    }
    for (int nmax : {90, 500}) {
      auto pts = points(nmax, 6u);
      if (nmax > 200) pts.erase(pts.begin() + 10, pts.end() - 5);
      const double d = basis_difference(nmax, isa, pts);
      std::printf("%s vs %s, design rows d/o %d: %.2e\n", isa_name(isa), isa_name(baseline()), nmax, d);
      EXPECT_LT(d, bound(nmax)) << isa_name(isa) << " design rows d/o " << nmax;
    }
  }
}

// The same for the time-variable field's kernel (EIGEN-6S d/o 90, degrees 0..50 interpolated
// between daily nodes; the interpolated rows also run through the column path near the poles).
TEST(GravityIsa, TimeVariableFieldAgreesOnEveryPath) {
  GRACELOOP_REQUIRE_DATA("gravity/eigen-6s.gfc");
  const auto model = IcgemModel::read(graceloop::test::data().file("gravity/eigen-6s.gfc"), 90);
  const double day = 86400.0;
  const TimeVariableField base(model, 54473.0, day, 0.0, 3 * day, baseline());
  const auto pts = points(90, 7u);
  for (Isa isa : supported_isas()) {
    const TimeVariableField tv(model, 54473.0, day, 0.0, 3 * day, isa);
    double worst = 0;
    for (double t : {0.0, 1.37 * day, 2.9 * day})
      for (const auto& p : pts) {
        const auto want = base.potential_acceleration(t, p), got = tv.potential_acceleration(t, p);
        worst = std::max({worst, std::abs(got.potential_m2_s2 - want.potential_m2_s2) / want.potential_m2_s2,
                          (got.acceleration_itrf_m_s2 - want.acceleration_itrf_m_s2).norm() /
                              want.acceleration_itrf_m_s2.norm()});
      }
    std::printf("%s vs %s, time-variable field d/o 90: %.2e\n", isa_name(isa), isa_name(baseline()), worst);
    EXPECT_LT(worst, kTimeVariableBound) << isa_name(isa);
  }
}

std::string error_of(const char* request, const std::vector<Isa>& supported) {
  return graceloop::test::input_error_of([&] { choose_isa(request, supported); });
}

// Guards the choice of a path: the best without a request, a lower one on request, and a
// request above the CPU (or an unknown name) an error naming GRACELOOP_ISA, the value and what
// the CPU supports; a native build ignores requests and says so.
TEST(GravityIsa, ChoiceFromGraceloopIsa) {
  const std::vector<Isa> avx2_cpu{Isa::avx2, Isa::sse2};
  EXPECT_EQ(choose_isa(nullptr, avx2_cpu).isa, Isa::avx2);
  EXPECT_EQ(choose_isa("", avx2_cpu).isa, Isa::avx2);
  EXPECT_EQ(choose_isa("sse2", avx2_cpu).isa, Isa::sse2);
  const IsaChoice best = choose_isa("avx512", {Isa::avx512, Isa::avx2, Isa::sse2});
  EXPECT_EQ(best.isa, Isa::avx512);
  EXPECT_TRUE(best.note.empty());
  const std::string above = error_of("avx512", avx2_cpu);
  for (const char* part : {"GRACELOOP_ISA", "'avx512'", "above", "avx2, sse2"})
    EXPECT_NE(above.find(part), std::string::npos) << above;
  const std::string unknown = error_of("avx", avx2_cpu);
  EXPECT_NE(unknown.find("'avx' is not one of avx512, avx2, sse2"), std::string::npos) << unknown;
  const IsaChoice native = choose_isa("sse2", {Isa::native});
  EXPECT_EQ(native.isa, Isa::native);
  EXPECT_NE(native.note.find("ignored"), std::string::npos) << native.note;
  // the process's choice is one this build and CPU run, and stays the same
  const auto supported = supported_isas();
  EXPECT_NE(std::find(supported.begin(), supported.end(), active_isa()), supported.end());
  EXPECT_EQ(active_isa(), active_isa());
}

}  // namespace
}  // namespace graceloop::gravity
