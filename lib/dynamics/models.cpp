// Simple model implementations behind the seams (see models.hpp).
#include "dynamics/models.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.hpp"

namespace graceloop::dynamics {

EarthRotationModel EarthRotationModel::iers(std::shared_ptr<const frames::EarthOrientation> eo, Epoch epoch) {
  return {"iers", [eo, epoch](double t_s) { return eo->at(epoch.utc_at(t_s)); }};
}

EarthRotationModel EarthRotationModel::uniform(double omega, double theta0) {
  return {"uniform", [omega, theta0](double t_s) {
            double th = theta0 + omega * t_s;
            double c = std::cos(th), s = std::sin(th);
            frames::EarthRotation e;
            // frame rotation R3(theta): x_itrf = c x + s y, y_itrf = -s x + c y
            e.R_itrf_gcrf << c, s, 0, -s, c, 0, 0, 0, 1;
            e.dR_itrf_gcrf << -s * omega, c * omega, 0, -c * omega, -s * omega, 0, 0, 0, 0;
            e.era_rad = std::fmod(th, 2 * M_PI);
            e.omega_rad_s = omega;
            return e;
          }};
}

GravityModel GravityModel::low_degree(double gm, double R, double j2, double c22, double s22) {
  GravityModel m;
  m.name = "low_degree";
  m.gm_m3_s2 = gm;
  m.radius_m = R;
  m.tide_system = "tide_free";
  double c20 = -j2;
  m.evaluate = [gm, R, c20, c22, s22](double, const Eigen::Vector3d& p) {
    double x = p.x(), y = p.y(), z = p.z();
    double r2 = p.squaredNorm(), r = std::sqrt(r2);
    double r3 = r2 * r, r5 = r3 * r2, r7 = r5 * r2;
    double k20 = gm * R * R * c20 / 2.0;  // U20 = k20 (3 z^2 - r^2) / r^5
    double k22 = 3.0 * gm * R * R;        // U22 = k22 (c22 (x^2 - y^2) + 2 s22 x y) / r^5
    double f20 = 3 * z * z - r2;
    double f22 = c22 * (x * x - y * y) + 2 * s22 * x * y;
    GravityValue v;
    v.potential_m2_s2 = gm / r + k20 * f20 / r5 + k22 * f22 / r5;
    Eigen::Vector3d a = -gm / r3 * p;
    // grad (f / r^5) = grad f / r^5 - 5 f p / r^7
    Eigen::Vector3d g20(-2 * x, -2 * y, 4 * z);
    Eigen::Vector3d g22(2 * c22 * x + 2 * s22 * y, -2 * c22 * y + 2 * s22 * x, 0.0);
    a += k20 * (g20 / r5 - 5 * f20 * p / r7);
    a += k22 * (g22 / r5 - 5 * f22 * p / r7);
    v.acceleration_itrf_m_s2 = a;
    return v;
  };
  return m;
}

DensityModel DensityModel::constant(double rho) {
  return {"constant", [rho](const time::TimeUTC&, const Eigen::Vector3d&, const frames::Geodetic&) { return rho; }, false};
}

DensityModel DensityModel::exponential(double rho0, double h0, double H) {
  return {"exponential",
          [rho0, h0, H](const time::TimeUTC&, const Eigen::Vector3d&, const frames::Geodetic& g) {
            return rho0 * std::exp(-(g.height_m - h0) / H);
          },
          true};
}

SurfaceModel SurfaceModel::cannonball(double area, double c_r, const Eigen::Vector3d& cp) {
  SurfaceModel m;
  m.name = "cannonball";
  m.drag = [area, cp](const Eigen::Vector3d& d) {
    SurfaceCoefficients c;
    c.force_srf_m2 = -area * d.normalized();
    c.torque_srf_m3 = cp.cross(c.force_srf_m2);
    c.projected_area_m2 = area;
    return c;
  };
  m.srp = [area, c_r, cp](const Eigen::Vector3d& s) {
    SurfaceCoefficients c;
    c.force_srf_m2 = -c_r * area * s.normalized();
    c.torque_srf_m3 = cp.cross(c.force_srf_m2);
    c.projected_area_m2 = area;
    return c;
  };
  return m;
}

}  // namespace graceloop::dynamics
