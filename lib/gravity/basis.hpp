// Design-matrix kernel of the gravity recovery: the gradient of every fully normalized
// spherical-harmonic basis function of the geopotential, projected on a direction, at one
// Earth-fixed point.
//
// Basis functions (fully normalized, Earth-fixed, GM and R of the field being solved for):
//   Vc_nm = GM/R (R/r)^(n+1) Pbar_nm(sin phi) cos(m lambda),  Vs_nm = same with sin(m lambda)
// so that the potential of a coefficient set is sum Cbar_nm Vc_nm + Sbar_nm Vs_nm and
// e . acceleration = sum Cbar_nm dc_nm + Sbar_nm ds_nm.
// Gradients from the normalized Cunningham derivative rules (eq. 3.33 in Montenbruck & Gill
// 2000, see gravity/solid.hpp), evaluated with the pole-free Cartesian recursions: valid at the
// poles (x = y = 0) and, with extended-exponent sectorials, to high degree.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <vector>

#include "gravity/isa.hpp"
#include "gravity/solid.hpp"

namespace graceloop::gravity {

/// Index of coefficient (n, m) in triangular order: n*(n+1)/2 + m.
constexpr std::size_t tri_index(int n, int m) { return detail::tri(n, m); }

/// Design-matrix kernel: for one Earth-fixed point r_itrf_m and a unit vector e_itrf,
/// the projections e . grad( GM/R (R/r)^(n+1) Pbar_nm(sin phi) cos(m lambda) ) and the same
/// with sin(m lambda), for all 0 <= m <= n <= nmax, written into dc[tri_index(n,m)] and
/// ds[tri_index(n,m)] (ds for m = 0 is zero). Units 1/s^2 * m = m/s^2 per unit coefficient.
///
/// projected() writes into caller-provided buffers (not a returned struct) because it is the
/// innermost kernel of the normal-equation assembly: the caller reuses one pair of rows of the
/// design matrix for millions of observations without allocating. Its own scratch is
/// per-thread and allocated on the first call only.
class BasisGradient {
 public:
  /// gm_m3_s2: GM [m^3/s^2]; radius_m: reference radius R [m]; nmax: maximum degree (>= 0);
  /// isa: the kernel copy that runs (isa.hpp; the process's choice unless a test compares paths).
  BasisGradient(double gm_m3_s2, double radius_m, int nmax, Isa isa = active_isa());
  /// r_itrf_m: point [m], Earth-fixed, |r| > 0; e_itrf: direction (any length; the result is
  /// linear in it) [1]; dc, ds: spans of size tri_index(nmax,nmax)+1 [m/s^2].
  void projected(const Eigen::Vector3d& r_itrf_m, const Eigen::Vector3d& e_itrf, std::span<double> dc,
                 std::span<double> ds) const;
  int nmax() const { return nmax_; }
  /// Number of coefficients, tri_index(nmax,nmax)+1.
  std::size_t size() const { return tri_index(nmax_, nmax_) + 1; }

 private:
  double gm_m3_s2_, radius_m_;
  int nmax_;
  const detail::Kernels* kernels_;  ///< the instruction set's kernels (static tables)
  detail::Recurrence rec_;
  std::vector<double> ap_, am_, az_;  ///< -alpha_plus/2, alpha_minus/2, -alpha_z per (n,m) times GM/R^2 [m/s^2]
};

}  // namespace graceloop::gravity
