// Rigid body with wheels: derivative and RK4 (see rigid_body.hpp).
#include "attitude/rigid_body.hpp"

#include <Eigen/LU>

namespace graceloop::attitude {

Inertia::Inertia(const Eigen::Matrix3d& inertia_kg_m2) : I_kg_m2(inertia_kg_m2), I_inv_1_kg_m2(inertia_kg_m2.inverse()) {}

namespace {

/// Derivative of (q as 4-vector w,x,y,z; omega; h_w).
struct Derivative {
  Eigen::Vector4d dq;
  Eigen::Vector3d domega, dh;
};

Eigen::Vector4d as_vector(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Quaterniond as_quaternion(const Eigen::Vector4d& v) { return Eigen::Quaterniond(v[0], v[1], v[2], v[3]); }

Derivative derivative(const AttitudeState& s, const Inertia& in, const Eigen::Vector3d& t_ctrl, const Eigen::Vector3d& t_ext) {
  const Eigen::Vector3d& w = s.omega_srf_rad_s;
  // dq/dt = -1/2 (0, w) (x) q
  Eigen::Quaterniond wq(0.0, w.x(), w.y(), w.z());
  Eigen::Quaterniond p = wq * s.q_srf_gcrf;
  Derivative d;
  d.dq = -0.5 * as_vector(p);
  Eigen::Vector3d h_total = in.I_kg_m2 * w + s.wheel_momentum_srf_N_m_s;
  d.domega = in.I_inv_1_kg_m2 * (t_ext + t_ctrl - w.cross(h_total));
  d.dh = -t_ctrl;
  return d;
}

AttitudeState advance(const AttitudeState& s, const Derivative& d, double h) {
  AttitudeState r;
  r.q_srf_gcrf = as_quaternion(as_vector(s.q_srf_gcrf) + h * d.dq);
  r.omega_srf_rad_s = s.omega_srf_rad_s + h * d.domega;
  r.wheel_momentum_srf_N_m_s = s.wheel_momentum_srf_N_m_s + h * d.dh;
  return r;
}

}  // namespace

AttitudeState rk4_step(const AttitudeState& s, double t, double h, const Inertia& in, const Eigen::Vector3d& t_ctrl,
                       const TorqueFunction& external) {
  auto ext = [&](double tt, const AttitudeState& st) -> Eigen::Vector3d {
    return external ? external(tt, st) : Eigen::Vector3d::Zero();
  };
  Derivative k1 = derivative(s, in, t_ctrl, ext(t, s));
  AttitudeState s2 = advance(s, k1, 0.5 * h);
  Derivative k2 = derivative(s2, in, t_ctrl, ext(t + 0.5 * h, s2));
  AttitudeState s3 = advance(s, k2, 0.5 * h);
  Derivative k3 = derivative(s3, in, t_ctrl, ext(t + 0.5 * h, s3));
  AttitudeState s4 = advance(s, k3, h);
  Derivative k4 = derivative(s4, in, t_ctrl, ext(t + h, s4));
  Derivative sum;
  sum.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6.0;
  sum.domega = (k1.domega + 2 * k2.domega + 2 * k3.domega + k4.domega) / 6.0;
  sum.dh = (k1.dh + 2 * k2.dh + 2 * k3.dh + k4.dh) / 6.0;
  AttitudeState out = advance(s, sum, h);
  out.q_srf_gcrf.normalize();
  if (out.q_srf_gcrf.w() < 0) out.q_srf_gcrf.coeffs() *= -1.0;  // keep the w >= 0 hemisphere
  return out;
}

Eigen::Vector3d angular_momentum_gcrf(const AttitudeState& s, const Inertia& in) {
  Eigen::Vector3d h_srf = in.I_kg_m2 * s.omega_srf_rad_s + s.wheel_momentum_srf_N_m_s;
  return s.q_srf_gcrf.toRotationMatrix().transpose() * h_srf;
}

double kinetic_energy_J(const AttitudeState& s, const Inertia& in) {
  return 0.5 * s.omega_srf_rad_s.dot(in.I_kg_m2 * s.omega_srf_rad_s);
}

Eigen::Vector3d gravity_gradient_torque_srf(const Eigen::Vector3d& r_srf_m, const Inertia& in, double gm) {
  double r = r_srf_m.norm();
  return 3.0 * gm / (r * r * r * r * r) * r_srf_m.cross(in.I_kg_m2 * r_srf_m);
}

}  // namespace graceloop::attitude
