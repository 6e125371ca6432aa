// Tests of the attitude library: rigid-body integration against conservation laws and an
// analytic rotation, the LoS frame against a circular-orbit pair (analytic rate), the
// gravity-gradient torque against a direct sum over point masses, and the PID limits.
#include <gtest/gtest.h>

#include <cmath>

#include "attitude/controller.hpp"
#include "attitude/pointing.hpp"
#include "attitude/rigid_body.hpp"

using namespace graceloop::attitude;

namespace {
Eigen::Matrix3d grace_inertia() {
  Eigen::Matrix3d I;
  I << 110.49, -1.02, 0.35, -1.02, 580.67, 0.04, 0.35, 0.04, 649.69;  // Leipner et al.'s standard shape
  return I;
}
}  // namespace

// Guards the kinematics sign convention: a constant rate w about SRF z for time t must give
// R_srf_gcrf = R3(w t) (frame rotation), the analytic solution.
TEST(RigidBody, ConstantRateMatchesAnalyticRotation) {
  Inertia in(Eigen::Matrix3d::Identity() * 100.0);  // spherical body: the rate stays constant
  AttitudeState s;
  const double w = 0.01;
  s.omega_srf_rad_s = {0, 0, w};
  for (int i = 0; i < 1000; ++i) s = rk4_step(s, i, 1.0, in, Eigen::Vector3d::Zero(), {});
  double th = w * 1000.0;
  Eigen::Matrix3d R3;
  R3 << std::cos(th), std::sin(th), 0, -std::sin(th), std::cos(th), 0, 0, 0, 1;
  EXPECT_LT((s.q_srf_gcrf.toRotationMatrix() - R3).norm(), 1e-9);  // RK4 truncation over 10 rad
}

// Guards Euler's equations and the RK4 step: a torque-free asymmetric body tumbling at
// 0.01 rad/s (with stored wheel momentum) keeps its inertial angular momentum and energy
// over a day of 1 s steps (exact conservation laws).
TEST(RigidBody, TorqueFreeConservesMomentumAndEnergy) {
  Inertia in(grace_inertia());
  AttitudeState s;
  s.omega_srf_rad_s = {0.002, 0.008, -0.005};
  s.wheel_momentum_srf_N_m_s = {0.1, -0.05, 0.02};
  Eigen::Vector3d h0 = angular_momentum_gcrf(s, in);
  double e0 = kinetic_energy_J(s, in);
  for (int i = 0; i < 86400; ++i) s = rk4_step(s, i, 1.0, in, Eigen::Vector3d::Zero(), {});
  EXPECT_LT((angular_momentum_gcrf(s, in) - h0).norm() / h0.norm(), 1e-9);
  // With constant wheel momentum the body's energy 1/2 w.Iw is conserved too (the wheel
  // term omega x h_w does no work on omega).
  EXPECT_LT(std::abs(kinetic_energy_J(s, in) - e0) / e0, 1e-9);
}

// Guards the LoS frame and its rate: two satellites 200 km apart on one circular orbit; the
// frame must have +X along the line of sight, +Z towards the Earth's centre (to first order),
// and rotate at the orbital rate n about the orbit normal, i.e. omega_ref = (0, -n, 0) in the
// frame's own axes (y = z x x = -normal).
TEST(Pointing, LosFrameOnCircularOrbit) {
  const double gm = 3.986004415e14, a = 6.85e6, n = std::sqrt(gm / (a * a * a));
  const double dphi = 200e3 / a;
  auto point = [&](double phi) {
    PointMotion p;
    p.r_gcrf_m = a * Eigen::Vector3d(std::cos(phi), std::sin(phi) * std::cos(1.5), std::sin(phi) * std::sin(1.5));
    p.v_gcrf_m_s = a * n * Eigen::Vector3d(-std::sin(phi), std::cos(phi) * std::cos(1.5), std::cos(phi) * std::sin(1.5));
    p.a_gcrf_m_s2 = -n * n * p.r_gcrf_m;
    return p;
  };
  PointMotion leader = point(0.3 + dphi), trailer = point(0.3);
  LosReference ref = los_reference(trailer, leader);
  Eigen::Matrix3d R = ref.q_ref_gcrf.toRotationMatrix();
  Eigen::Vector3d los = (leader.r_gcrf_m - trailer.r_gcrf_m).normalized();
  EXPECT_LT((R.row(0).transpose() - los).norm(), 1e-12);
  EXPECT_NEAR(R.row(2).dot(-trailer.r_gcrf_m.normalized()), std::cos(dphi / 2), 1e-12);
  EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(ref.omega_ref_rad_s.y(), -n, 1e-12);
  EXPECT_NEAR(ref.omega_ref_rad_s.x(), 0.0, 1e-12);
  EXPECT_NEAR(ref.omega_ref_rad_s.z(), 0.0, 1e-12);
}

// Guards the pointing-error sign: a body rotated from the reference by a small active
// rotation of -theta (R_srf = (I - [theta x]) R_ref) reports theta.
TEST(Pointing, ErrorSignConvention) {
  Eigen::Quaterniond ref(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  Eigen::Vector3d theta(1e-4, -2e-4, 3e-4);
  Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(-theta.norm(), theta.normalized())) * ref;
  EXPECT_LT((pointing_error_rad(q, ref) - theta).norm(), 1e-11);  // rotation-vector approximation, O(theta^3)
}

// Guards the gravity-gradient formula (eq. 3.155 Markley & Crassidis) against an independent
// direct sum of point-mass attractions over a rigid cloud of 8 masses with the same inertia.
TEST(Torques, GravityGradientMatchesPointMassSum) {
  const double gm = 3.986004415e14;
  std::vector<std::pair<double, Eigen::Vector3d>> masses{
      {50, {1.5, 0.2, 0.1}}, {50, {-1.5, -0.2, -0.1}}, {80, {0.1, 0.9, -0.3}}, {80, {-0.1, -0.9, 0.3}},
      {60, {0.3, -0.2, 0.7}}, {60, {-0.3, 0.2, -0.7}}, {40, {0.8, 0.5, 0.5}}, {40, {-0.8, -0.5, -0.5}}};
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (auto& [m, p] : masses) I += m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
  Eigen::Vector3d r(6.8e6 * 0.6, 6.8e6 * 0.48, -6.8e6 * 0.64);
  Eigen::Vector3d T_sum = Eigen::Vector3d::Zero();
  for (auto& [m, p] : masses) {
    Eigen::Vector3d x = r + p;
    T_sum += p.cross(-gm * m * x / std::pow(x.norm(), 3));
  }
  Eigen::Vector3d T = gravity_gradient_torque_srf(r, Inertia(I), gm);
  EXPECT_LT((T - T_sum).norm() / T.norm(), 1e-5);  // next term is O(|p|/|r|) ~ 2e-7
}

// Guards the controller limits: torque clipped to the limit, rate error clipped, integral
// capped (anti-windup), and no torque when disabled.
TEST(Controller, LimitsAndAntiWindup) {
  PidSettings s = gains_for_bandwidth(grace_inertia(), 0.05);
  s.gyroscopic_feedforward = false;
  PidState st;
  auto out = pid_tick(s, st, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(out.torque_srf_N_m.x(), -s.torque_limit_N_m);
  EXPECT_TRUE(out.saturated);
  for (int i = 0; i < 100000; ++i) out = pid_tick(s, out.state, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_LE(s.ki_N_m_rad_s.x() * out.state.integral_rad_s.x(), s.torque_limit_N_m * (1 + 1e-12));
  auto small = pid_tick(s, PidState{}, Eigen::Vector3d(1e-6, 0, 0), Eigen::Vector3d(1.0, 0, 0), Eigen::Vector3d::Zero());
  double expected = -(s.kp_N_m_rad.x() * 1e-6 + s.ki_N_m_rad_s.x() * 1e-6 + s.kd_N_m_s_rad.x() * s.rate_limit_rad_s);
  EXPECT_NEAR(small.torque_srf_N_m.x(), std::max(expected, -s.torque_limit_N_m), 1e-15);
  s.enabled = false;
  EXPECT_EQ(pid_tick(s, PidState{}, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Zero()).torque_srf_N_m.norm(), 0.0);
}
