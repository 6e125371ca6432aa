// Design-matrix kernel (see basis.hpp; the loops in kernels.cpp, one copy per instruction set).
#include "gravity/basis.hpp"

#include "core/error.hpp"
#include "gravity/kernels.hpp"

namespace graceloop::gravity {

BasisGradient::BasisGradient(double gm_m3_s2, double radius_m, int nmax, Isa isa)
    : gm_m3_s2_(gm_m3_s2), radius_m_(radius_m), nmax_(nmax), kernels_(&detail::kernels(isa)), rec_(nmax + 1) {
  GRACELOOP_REQUIRE(gm_m3_s2 > 0 && radius_m > 0 && nmax >= 0, "GM, R must be positive and nmax >= 0");
  const std::size_t size = tri_index(nmax, nmax) + 1;
  ap_.resize(size), am_.resize(size), az_.resize(size);
  // Folded with the scale GM/R (basis) * 1/R (derivative) and the 1/2 of d/dx, d/dy.
  const double s = gm_m3_s2 / (radius_m * radius_m);
  for (int n = 0; n <= nmax; ++n)
    for (int m = 0; m <= n; ++m) {
      ap_[tri_index(n, m)] = -(m >= 1 ? 0.5 : 1.0) * s * detail::alpha_plus(n, m);
      am_[tri_index(n, m)] = m >= 1 ? 0.5 * s * detail::alpha_minus(n, m) : 0.0;
      az_[tri_index(n, m)] = -s * detail::alpha_z(n, m);
    }
}

void BasisGradient::projected(const Eigen::Vector3d& r_itrf_m, const Eigen::Vector3d& e_itrf, std::span<double> dc,
                              std::span<double> ds) const {
  GRACELOOP_REQUIRE(dc.size() == size() && ds.size() == size(), "dc, ds must have tri_index(nmax,nmax)+1 elements");
  GRACELOOP_REQUIRE(r_itrf_m.allFinite() && r_itrf_m.squaredNorm() > 0, "point must be finite and not the origin");
  thread_local std::vector<double> v, w;
  const int l = nmax_ + 1;
  v.resize(tri_index(l, l) + 1), w.resize(v.size());
  detail::solid_harmonics(rec_, r_itrf_m.x(), r_itrf_m.y(), r_itrf_m.z(), radius_m_, l, v, w, *kernels_);
  const detail::BasisView view{nmax_, ap_.data(), am_.data(), az_.data(), v.data(), w.data()};
  kernels_->basis_projected(view, e_itrf.x(), e_itrf.y(), e_itrf.z(), dc.data(), ds.data());
}

}  // namespace graceloop::gravity
