// Fully normalized solid spherical harmonics in Cartesian, pole-free form (internal to
// lib/gravity): Ebar_nm(x,y,z) = (R/r)^(n+1) Pbar_nm(sin phi) exp(i m lambda), the normalized
// counterpart of Cunningham's V_nm + i W_nm (Montenbruck & Gill 2000, sec. 3.2.4, eq. 3.29-3.31).
//
// Recursions (normalized with the coefficients of Holmes & Featherstone 2002, J Geod 76:279,
// eq. 11-13, written for solid harmonics; rho = R/r, t = z/r):
//   Ebar_00 = rho
//   Ebar_mm = c_m (x + i y) R / r^2 Ebar_{m-1,m-1},  c_1 = sqrt(3), c_m = sqrt((2m+1)/(2m))
//   Ebar_nm = a_nm (z R / r^2) Ebar_{n-1,m} - b_nm (R/r)^2 Ebar_{n-2,m}
//   a_nm = sqrt((2n-1)(2n+1) / ((n-m)(n+m))), b_nm = sqrt((2n+1)(n+m-1)(n-m-1) / ((n-m)(n+m)(2n-3)))
// Every column m is Ebar_mm times a real factor R_nm = Ebar_nm / Ebar_mm that obeys the same
// column recursion with R_mm = 1. Near the poles at high degree Ebar_mm underflows while R_nm
// would overflow; the sectorial is therefore carried as a mantissa and a power-of-two exponent
// (the "extended exponent" idea of Fukushima 2012, J Geod 86:271), and R_nm is rescaled by
// 2^-kScaleBits whenever it grows past 2^kScaleBits. Columns whose sectorial is a normal double
// (exponent 0) need none of this and take the fast, vectorised row-wise path. The loops live in
// kernels.cpp, compiled once per instruction set (gravity/isa.hpp).
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace graceloop::gravity::detail {

constexpr int kScaleBits = 500;
constexpr double kScaleUp = 0x1p+500;    ///< 2^kScaleBits
constexpr double kScaleDown = 0x1p-500;  ///< 2^-kScaleBits

/// Row-major triangular index n*(n+1)/2 + m.
constexpr std::size_t tri(int n, int m) {
  return static_cast<std::size_t>(n) * static_cast<std::size_t>(n + 1) / 2 + static_cast<std::size_t>(m);
}

/// Recursion coefficients a_nm, b_nm (triangular row-major) and c_m up to degree lmax.
class Recurrence {
 public:
  explicit Recurrence(int lmax);
  int lmax() const { return lmax_; }
  double a(int n, int m) const { return a_[tri(n, m)]; }
  double b(int n, int m) const { return b_[tri(n, m)]; }
  double c(int m) const { return c_[static_cast<std::size_t>(m)]; }
  const double* a_row(int n) const { return a_.data() + tri(n, 0); }
  const double* b_row(int n) const { return b_.data() + tri(n, 0); }
  const double* c_data() const { return c_.data(); }

 private:
  int lmax_;
  std::vector<double> a_, b_, c_;
};

/// The per-point quantities of the recursions.
struct PointTerms {
  double rho;   ///< R/r [1]
  double trho;  ///< z R / r^2 [1]
  double rho2;  ///< (R/r)^2 [1]
  double wx;    ///< x R / r^2 [1]
  double wy;    ///< y R / r^2 [1]
};
PointTerms point_terms(double x_m, double y_m, double z_m, double radius_m);

struct Kernels;  // kernels.hpp

/// All Ebar_nm, n <= lmax, as plain doubles (values below the double range become 0), written
/// into v[tri(n,m)] (real part) and w[tri(n,m)] (imaginary part). Used where every harmonic is
/// needed (the design-matrix kernel, reference sums); `k` the kernel copy that runs (kernels.hpp).
void solid_harmonics(const Recurrence& rec, double x_m, double y_m, double z_m, double radius_m, int lmax,
                     std::span<double> v, std::span<double> w, const Kernels& k);

/// Ratios of normalisation factors Pi_nm = sqrt((2-delta_m0)(2n+1)(n-m)!/(n+m)!) that carry the
/// derivative rules of eq. 3.33 in Montenbruck & Gill 2000 over to normalized harmonics:
///   D+ Ebar_nm = -alpha_plus(n,m) Ebar_{n+1,m+1} / R            (D+ = d/dx + i d/dy)
///   D- Ebar_nm =  alpha_minus(n,m) Ebar_{n+1,m-1} / R  (m >= 1)  (D- = d/dx - i d/dy)
///   D- Ebar_n0 = -alpha_plus(n,0) conj(Ebar_{n+1,1}) / R
///   d/dz Ebar_nm = -alpha_z(n,m) Ebar_{n+1,m} / R
/// alpha_plus  = Pi_nm/Pi_{n+1,m+1} = sqrt((2-d_m0)/2 (2n+1)/(2n+3) (n+m+1)(n+m+2))
/// alpha_minus = (n-m+2)(n-m+1) Pi_nm/Pi_{n+1,m-1} = sqrt(2/(2-d_m1) (2n+1)/(2n+3) (n-m+1)(n-m+2))
/// alpha_z     = (n-m+1) Pi_nm/Pi_{n+1,m} = sqrt((n-m+1)(n+m+1)(2n+1)/(2n+3))
double alpha_plus(int n, int m);
double alpha_minus(int n, int m);
double alpha_z(int n, int m);

/// A real linear functional F = sum_{n<=degree, m<=n} Re[k_nm Ebar_nm] of the solid harmonics,
/// with complex weights k (triangular row-major). Derivatives of such a functional are again
/// such functionals, one degree higher; this is how the weights of the acceleration and of the
/// gradient tensor are precomputed from the coefficients.
struct HarmonicSeries {
  int degree = 0;
  std::vector<std::complex<double>> k;
};
enum class Axis { x, y, z };
/// d/d(axis) of the series (Earth-fixed axes), radius_m the reference radius.
HarmonicSeries derivative(const HarmonicSeries& f, Axis axis, double radius_m);

}  // namespace graceloop::gravity::detail
