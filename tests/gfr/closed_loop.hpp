// Test fixtures of the recovery: a simple pair orbit and a synthetic reference field.
//
// Orbit: both satellites on one circular Kepler orbit (radius R + 450 km, inclination 89 deg by default),
// B 200 km ahead of A, in the inertial frame; the Earth-fixed positions are the inertial ones
// rotated about z by -omega t with omega = 7.292115e-5 rad/s (uniform rotation, no
// precession/nutation/polar motion), enough to give a field recovery a realistic ground-track
// pattern. Field: C00 = 1, C20 = -4.84e-4 (about the Earth's), other coefficients of
// degrees 2..L with Kaula's rule magnitude 1e-5/n^2 times a factor in [0.5, 1.5] and a
// random sign (fixed seed), so that no coefficient is close to zero.
#pragma once

#include <cmath>
#include <random>

#include "gfr/orbit.hpp"
#include "gfr/parameters.hpp"

namespace graceloop::gfr::fixture {

constexpr double gm = 3.986004415e14;  // m^3/s^2 (EGM2008/EIGEN value)
constexpr double radius = 6378136.3;   // m
constexpr double omega_earth = 7.292115e-5;  // rad/s (IERS Conventions 2010, sec. 1.2)

/// inclination_deg and node_rad (its ascending node's longitude at t = 0) give the orbit
/// plane; the default is the polar pair above.
inline PairOrbit kepler_pair(double days, double dt_s, double inclination_deg = 89.0, double node_rad = 0.0) {
  PairOrbit o;
  o.source = "kepler_pair (test)";
  const double a = radius + 450e3, inc = inclination_deg * M_PI / 180.0, n = std::sqrt(gm / (a * a * a));
  const double du = 200e3 / a;
  auto state = [&](double u, Eigen::Vector3d& r, Eigen::Vector3d& v) {
    const Eigen::Vector3d p(std::cos(node_rad), std::sin(node_rad), 0);
    const Eigen::Vector3d q = std::cos(inc) * Eigen::Vector3d(-std::sin(node_rad), std::cos(node_rad), 0) + std::sin(inc) * Eigen::Vector3d::UnitZ();
    r = a * (std::cos(u) * p + std::sin(u) * q);
    v = a * n * (-std::sin(u) * p + std::cos(u) * q);
  };
  std::size_t count = static_cast<std::size_t>(std::llround(days * 86400.0 / dt_s));
  for (std::size_t i = 0; i < count; ++i) {
    double t = static_cast<double>(i) * dt_s;
    Eigen::Vector3d ra, va, rb, vb;
    state(n * t, ra, va);
    state(n * t + du, rb, vb);
    double th = -omega_earth * t;
    Eigen::Matrix3d rz;
    rz << std::cos(th), -std::sin(th), 0, std::sin(th), std::cos(th), 0, 0, 0, 1;
    o.t_tt_s.push_back(t);
    o.r_a_gcrf_m.push_back(ra);
    o.r_b_gcrf_m.push_back(rb);
    o.v_a_gcrf_m_s.push_back(va);
    o.v_b_gcrf_m_s.push_back(vb);
    o.r_a_itrf_m.push_back(rz * ra);
    o.r_b_itrf_m.push_back(rz * rb);
  }
  return o;
}

inline Coefficients synthetic_field(int degree, unsigned seed = 7) {
  Coefficients f = Coefficients::zero(gm, radius, degree);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> mag(0.5, 1.5);
  std::bernoulli_distribution sign(0.5);
  f.c[tri(0, 0)] = 1.0;
  for (int n = 2; n <= degree; ++n)
    for (int m = 0; m <= n; ++m) {
      double k = 1e-5 / (n * n);
      f.c[tri(n, m)] = (sign(rng) ? 1 : -1) * k * mag(rng);
      if (m > 0) f.s[tri(n, m)] = (sign(rng) ? 1 : -1) * k * mag(rng);
    }
  if (degree >= 2) f.c[tri(2, 0)] = -4.84e-4;
  return f;
}

}  // namespace graceloop::gfr::fixture
