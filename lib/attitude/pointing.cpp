// LoS reference attitude and pointing error (see pointing.hpp).
#include "attitude/pointing.hpp"

#include "core/error.hpp"

namespace graceloop::attitude {

Eigen::Matrix3d los_frame(const Eigen::Vector3d& r_self, const Eigen::Vector3d& r_other) {
  Eigen::Vector3d x = r_other - r_self;
  GRACELOOP_REQUIRE(x.norm() > 0, "the two satellites coincide: no line of sight");
  x.normalize();
  Eigen::Vector3d nadir = -r_self.normalized();
  Eigen::Vector3d z = nadir - nadir.dot(x) * x;
  GRACELOOP_REQUIRE(z.norm() > 1e-9, "line of sight along the radial direction: LoS frame undefined");
  z.normalize();
  Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = y;
  R.row(2) = z;
  return R;
}

namespace {
Eigen::Vector3d moved(const PointMotion& p, double dt) {
  return p.r_gcrf_m + dt * p.v_gcrf_m_s + 0.5 * dt * dt * p.a_gcrf_m_s2;
}
}  // namespace

LosReference los_reference(const PointMotion& self, const PointMotion& other, double dt) {
  Eigen::Matrix3d R0 = los_frame(self.r_gcrf_m, other.r_gcrf_m);
  Eigen::Matrix3d Rm = los_frame(moved(self, -dt), moved(other, -dt));
  Eigen::Matrix3d Rp = los_frame(moved(self, dt), moved(other, dt));
  // dR/dt = -[w x] R  =>  [w x] = -dR/dt R^T; the skew part of (Rp - Rm) R0^T / (2 dt).
  Eigen::Matrix3d W = -(Rp - Rm) * R0.transpose() / (2.0 * dt);
  Eigen::Matrix3d S = 0.5 * (W - W.transpose());
  LosReference ref;
  ref.q_ref_gcrf = Eigen::Quaterniond(R0);
  if (ref.q_ref_gcrf.w() < 0) ref.q_ref_gcrf.coeffs() *= -1.0;
  ref.omega_ref_rad_s = {S(2, 1), S(0, 2), S(1, 0)};
  return ref;
}

Eigen::Quaterniond error_rotation(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_ref) {
  Eigen::Quaterniond e = q * q_ref.conjugate();
  if (e.w() < 0) e.coeffs() *= -1.0;
  return e;
}

Eigen::Vector3d pointing_error_rad(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_ref) {
  Eigen::Quaterniond e = error_rotation(q, q_ref);
  return -2.0 * e.vec();
}

}  // namespace graceloop::attitude
