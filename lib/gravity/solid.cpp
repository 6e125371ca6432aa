// Normalized Cartesian solid harmonics: recursion coefficients, all harmonics of a point (the
// loops in kernels.cpp, one copy per instruction set) and derivatives of harmonic series (see
// solid.hpp).
#include "gravity/solid.hpp"

#include <cmath>

#include "core/error.hpp"
#include "gravity/kernels.hpp"

namespace graceloop::gravity::detail {

Recurrence::Recurrence(int lmax) : lmax_(lmax) {
  GRACELOOP_REQUIRE(lmax >= 0, "degree must be >= 0");
  a_.assign(tri(lmax, lmax) + 1, 0.0);
  b_.assign(tri(lmax, lmax) + 1, 0.0);
  c_.assign(static_cast<std::size_t>(lmax) + 1, 0.0);
  for (int m = 1; m <= lmax; ++m) c_[static_cast<std::size_t>(m)] = m == 1 ? std::sqrt(3.0) : std::sqrt((2.0 * m + 1) / (2.0 * m));
  // Holmes & Featherstone 2002, eq. 12 (a_nm) and 13 (b_nm); b_{m+1,m} = 0.
  for (int n = 1; n <= lmax; ++n)
    for (int m = 0; m < n; ++m) {
      const double nm = static_cast<double>(n - m) * (n + m);
      a_[tri(n, m)] = std::sqrt((2.0 * n - 1) * (2.0 * n + 1) / nm);
      b_[tri(n, m)] = n - m >= 2 ? std::sqrt((2.0 * n + 1) * (n + m - 1) * (n - m - 1) / (nm * (2.0 * n - 3))) : 0.0;
    }
}

PointTerms point_terms(double x_m, double y_m, double z_m, double radius_m) {
  const double r2 = x_m * x_m + y_m * y_m + z_m * z_m;
  const double r = std::sqrt(r2);
  const double s = radius_m / r2;
  return {radius_m / r, z_m * s, radius_m * s, x_m * s, y_m * s};
}

void solid_harmonics(const Recurrence& rec, double x_m, double y_m, double z_m, double radius_m, int lmax,
                     std::span<double> v, std::span<double> w, const Kernels& k) {
  GRACELOOP_REQUIRE(lmax <= rec.lmax(), "recurrence too short");
  GRACELOOP_REQUIRE(v.size() > tri(lmax, lmax) && w.size() > tri(lmax, lmax), "output spans too short");
  const PointTerms p = point_terms(x_m, y_m, z_m, radius_m);
  // Per-thread scratch: allocated on the first call only.
  thread_local std::vector<double> sre, sim;
  thread_local std::vector<int> sexp;
  sre.resize(static_cast<std::size_t>(lmax) + 1), sim.resize(sre.size()), sexp.resize(sre.size());
  const Workspace scratch{sre.data(), sim.data(), sexp.data(), nullptr};
  k.solid_harmonics({rec.a_row(0), rec.b_row(0), rec.c_data()}, p, lmax, scratch, v.data(), w.data());
}

double alpha_plus(int n, int m) {
  const double d = m == 0 ? 0.5 : 1.0;
  return std::sqrt(d * (2.0 * n + 1) / (2.0 * n + 3) * (n + m + 1.0) * (n + m + 2.0));
}
double alpha_minus(int n, int m) {
  const double d = m == 1 ? 2.0 : 1.0;
  return std::sqrt(d * (2.0 * n + 1) / (2.0 * n + 3) * (n - m + 1.0) * (n - m + 2.0));
}
double alpha_z(int n, int m) { return std::sqrt((n - m + 1.0) * (n + m + 1.0) * (2.0 * n + 1) / (2.0 * n + 3)); }

HarmonicSeries derivative(const HarmonicSeries& f, Axis axis, double radius_m) {
  using C = std::complex<double>;
  HarmonicSeries g{f.degree + 1, std::vector<C>(tri(f.degree + 1, f.degree + 1) + 1, C(0.0, 0.0))};
  const C half_over_i(0.0, -0.5);  // 1/(2i)
  const double inv_r = 1.0 / radius_m;
  for (int n = 0; n <= f.degree; ++n)
    for (int m = 0; m <= n; ++m) {
      const C k = f.k[tri(n, m)] * inv_r;
      if (k == C(0.0, 0.0)) continue;
      if (axis == Axis::z) {
        g.k[tri(n + 1, m)] += -alpha_z(n, m) * k;
        continue;
      }
      // d/dx = (D+ + D-)/2, d/dy = (D+ - D-)/(2i); Re[k conj(E)] = Re[conj(k) E] for m = 0.
      const C kp = axis == Axis::x ? 0.5 * k : half_over_i * k;   // weight on D+ E
      const C km = axis == Axis::x ? 0.5 * k : -half_over_i * k;  // weight on D- E
      g.k[tri(n + 1, m + 1)] += -alpha_plus(n, m) * kp;
      if (m >= 1)
        g.k[tri(n + 1, m - 1)] += alpha_minus(n, m) * km;
      else
        g.k[tri(n + 1, 1)] += -alpha_plus(n, 0) * std::conj(km);
    }
  return g;
}

}  // namespace graceloop::gravity::detail
