// Rigid-body attitude dynamics of a satellite with reaction wheels: quaternion kinematics,
// Euler's equations with the wheels' stored angular momentum, a fixed-step classical
// Runge-Kutta (RK4) step, and the gravity-gradient torque.
//
// Conventions: q_srf_gcrf is the unit quaternion whose rotation matrix (Eigen's
// toRotationMatrix) is R_srf_gcrf, v_srf = R_srf_gcrf v_gcrf. omega_srf_rad_s is the body's
// angular velocity with respect to GCRF, in SRF axes. Then dR/dt = -[omega x] R, i.e.
// dq/dt = -1/2 (0, omega) (x) q (Hamilton product; e.g. eq. 2.87 of Markley & Crassidis 2014
// written for the inertial-to-body quaternion in Hamilton convention).
// Euler with wheels (Markley & Crassidis 2014, eq. 3.147 with the wheel momentum h_w fixed in
// the body): I domega/dt = T_ext + T_c - omega x (I omega + h_w), dh_w/dt = -T_c, where T_c
// is the torque the wheels exert on the body (the control torque).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

namespace graceloop::attitude {

/// Attitude state of one satellite.
struct AttitudeState {
  Eigen::Quaterniond q_srf_gcrf = Eigen::Quaterniond::Identity();  ///< unit quaternion, R_srf_gcrf [1]
  Eigen::Vector3d omega_srf_rad_s = Eigen::Vector3d::Zero();          ///< body rate w.r.t. GCRF, SRF axes [rad/s]
  Eigen::Vector3d wheel_momentum_srf_N_m_s = Eigen::Vector3d::Zero(); ///< stored wheel angular momentum, SRF [N m s]
};

/// Inertia tensor and its inverse (SRF axes, about the centre of mass).
struct Inertia {
  explicit Inertia(const Eigen::Matrix3d& inertia_kg_m2);
  Eigen::Matrix3d I_kg_m2;      ///< inertia tensor [kg m^2]
  Eigen::Matrix3d I_inv_1_kg_m2;  ///< its inverse [1/(kg m^2)]
};

/// External torque on the body (SRF, N m) at time t [s] with the state at that time.
using TorqueFunction = std::function<Eigen::Vector3d(double t_s, const AttitudeState& state)>;

/// One RK4 step of length h_s from t_s; the control torque is held constant over the step
/// (zero-order hold of a discrete controller); the quaternion is renormalised after the step.
AttitudeState rk4_step(const AttitudeState& s, double t_s, double h_s, const Inertia& inertia,
                       const Eigen::Vector3d& control_torque_srf_N_m, const TorqueFunction& external);

/// Total angular momentum (body plus wheels) in GCRF [N m s].
Eigen::Vector3d angular_momentum_gcrf(const AttitudeState& s, const Inertia& inertia);
/// Rotational kinetic energy of the body 1/2 omega . I omega [J].
double kinetic_energy_J(const AttitudeState& s, const Inertia& inertia);

/// Gravity-gradient torque of a point-mass Earth, T = 3 GM / r^5 (r_srf x I r_srf)
/// (eq. 3.155 in Markley & Crassidis 2014; r_srf the geocentric position in SRF axes) [N m].
Eigen::Vector3d gravity_gradient_torque_srf(const Eigen::Vector3d& r_srf_m, const Inertia& inertia, double gm_m3_s2);

}  // namespace graceloop::attitude
