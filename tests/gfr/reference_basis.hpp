// TEST-ONLY: a slow, straightforward second implementation of
// gravity::BasisGradient::projected in spherical coordinates. It was the stand-in until
// lib/gravity existed; now it serves as an independent cross-check of gravity::BasisGradient
// (test_gfr.cpp) and gives exact zeros on the equator for the singular-normals test.
//
// e . grad(GM/R (R/r)^(n+1) Pbar_nm(sin phi) cos(m lambda)) -> dc[tri(n,m)], same with sin -> ds,
// in spherical coordinates: grad V = dV/dr e_r + (1/r) dV/dphi e_phi + 1/(r cos phi) dV/dlambda e_lambda.
// Fully normalised Legendre functions by the standard column recursions (Holmes & Featherstone
// 2002, eqs. 11-13), derivative dPbar_nm/dphi = k_nm Pbar_n,m+1 - m tan(phi) Pbar_nm with
// k_nm = sqrt((n-m)(n+m+1)) for m > 0 and sqrt(n(n+1)/2) for m = 0 (Heiskanen & Moritz 1967,
// eq. 1-62 normalised). Singular at the poles (tests use inclination 89 deg).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <span>
#include <vector>

#include "gfr/observations.hpp"
#include "gfr/parameters.hpp"

namespace graceloop::gfr::fixture {

class ReferenceBasis {
 public:
  ReferenceBasis(double gm, double radius, int nmax) : gm_(gm), r0_(radius), nmax_(nmax) {}

  void projected(const Eigen::Vector3d& r, const Eigen::Vector3d& e, std::span<double> dc, std::span<double> ds) const {
    const int L = nmax_ + 1;  // Pbar up to degree nmax, order up to nmax+1 (zero) for the derivative
    double rr = r.norm(), phi = std::asin(r.z() / rr), lam = std::atan2(r.y(), r.x());
    double t = std::sin(phi), u = std::cos(phi);
    std::vector<double> p(tri(L + 1, 0), 0.0);
    p[tri(0, 0)] = 1.0;
    for (int m = 1; m <= L; ++m)
      p[tri(m, m)] = u * std::sqrt((m == 1 ? 3.0 : (2.0 * m + 1.0) / (2.0 * m))) * p[tri(m - 1, m - 1)];
    for (int m = 0; m <= L; ++m)
      for (int n = m + 1; n <= L; ++n) {
        double a = std::sqrt((2.0 * n - 1.0) * (2.0 * n + 1.0) / ((n - m) * (n + m)));
        double b = n - 2 >= m ? std::sqrt((2.0 * n + 1.0) * (n + m - 1.0) * (n - m - 1.0) / ((n - m) * (n + m) * (2.0 * n - 3.0))) : 0.0;
        p[tri(n, m)] = a * t * p[tri(n - 1, m)] - (n - 2 >= m ? b * p[tri(n - 2, m)] : 0.0);
      }
    Eigen::Vector3d er(u * std::cos(lam), u * std::sin(lam), t);
    Eigen::Vector3d ephi(-t * std::cos(lam), -t * std::sin(lam), u);
    Eigen::Vector3d elam(-std::sin(lam), std::cos(lam), 0.0);
    double pr = e.dot(er), pphi = e.dot(ephi), plam = e.dot(elam);
    for (int n = 0; n <= nmax_; ++n) {
      double f = gm_ / r0_ * std::pow(r0_ / rr, n + 1);
      for (int m = 0; m <= n; ++m) {
        double pnm = p[tri(n, m)];
        double k = m == 0 ? std::sqrt(n * (n + 1.0) / 2.0) : std::sqrt((n - m) * (n + m + 1.0));
        double dp = k * (m + 1 <= n ? p[tri(n, m + 1)] : 0.0) - m * t / u * pnm;
        double cm = std::cos(m * lam), sm = std::sin(m * lam);
        double dvdr = -(n + 1.0) / rr * f * pnm;
        double dphi = f * dp / rr;
        double dlam = m * f * pnm / (rr * u);  // 1/(r cos phi) d/dlambda of cos -> -m sin, of sin -> m cos
        dc[tri(n, m)] = pr * dvdr * cm + pphi * dphi * cm - plam * dlam * sm;
        ds[tri(n, m)] = pr * dvdr * sm + pphi * dphi * sm + plam * dlam * cm;
      }
    }
  }

  /// The potential of one basis function (for the numerical-gradient check).
  double potential(const Eigen::Vector3d& r, int n, int m, bool sine) const {
    double rr = r.norm(), phi = std::asin(r.z() / rr), lam = std::atan2(r.y(), r.x());
    std::vector<double> dc(tri(nmax_ + 1, 0)), ds(dc.size());
    // Pbar by the same recursion (kept separate from projected()).
    double t = std::sin(phi), u = std::cos(phi);
    std::vector<double> p(tri(nmax_ + 1, 0), 0.0);
    p[0] = 1.0;
    for (int k = 1; k <= nmax_; ++k) p[tri(k, k)] = u * std::sqrt(k == 1 ? 3.0 : (2.0 * k + 1.0) / (2.0 * k)) * p[tri(k - 1, k - 1)];
    for (int mm = 0; mm <= nmax_; ++mm)
      for (int nn = mm + 1; nn <= nmax_; ++nn) {
        double a = std::sqrt((2.0 * nn - 1.0) * (2.0 * nn + 1.0) / ((nn - mm) * (nn + mm)));
        double b = nn - 2 >= mm ? std::sqrt((2.0 * nn + 1.0) * (nn + mm - 1.0) * (nn - mm - 1.0) / ((nn - mm) * (nn + mm) * (2.0 * nn - 3.0))) : 0.0;
        p[tri(nn, mm)] = a * t * p[tri(nn - 1, mm)] - (nn - 2 >= mm ? b * p[tri(nn - 2, mm)] : 0.0);
      }
    return gm_ / r0_ * std::pow(r0_ / rr, n + 1) * p[tri(n, m)] * (sine ? std::sin(m * lam) : std::cos(m * lam));
  }

  GradientBasis basis() const {
    return {nmax_, [self = *this](const Eigen::Vector3d& r, const Eigen::Vector3d& e, std::span<double> dc,
                                  std::span<double> ds) { self.projected(r, e, dc, ds); },
            {}};  // no truncation: the full basis serves at every degree
  }

 private:
  double gm_, r0_;
  int nmax_;
};

}  // namespace graceloop::gfr::fixture
