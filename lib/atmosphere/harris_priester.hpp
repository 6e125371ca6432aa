// Harris-Priester atmospheric density (Montenbruck & Gill 2000, Satellite Orbits,
// sec. 3.5.2 and Table 3.8): minimum and maximum density tabulated from 100 to 1000 km for
// mean solar activity, exponential interpolation in height, and a diurnal bulge whose apex
// lags the sub-solar point by 30 degrees in right ascension (about 2 h, i.e. 14 h local time).
//
// rho(h, psi) = rho_min(h) + (rho_max(h) - rho_min(h)) * cos^n(psi/2), cos psi = e_r . e_bulge.
// The exponent n is 2 for low and 6 for polar inclinations (M&G). Fast and allocation-free;
// rho_min(h)/rho_max(h) alone serve as rho(h) for the accelerometer noise budget.
#pragma once

#include <Eigen/Core>

namespace graceloop::atmosphere {

/// Density at one point.
struct HarrisPriesterResult {
  double rho_kg_m3 = 0;      ///< density [kg/m^3]
  double rho_min_kg_m3 = 0;  ///< night-side (antapex) density at the height [kg/m^3]
  double rho_max_kg_m3 = 0;  ///< bulge-apex density at the height [kg/m^3]
  double cos_psi = 0;        ///< cosine of the angle between the position and the bulge apex [1]
};

class HarrisPriester {
 public:
  /// n: exponent of cos(psi/2) [1], > 0 (2 low, 6 polar inclination);
  /// lag_deg: bulge lag in right ascension east of the Sun [deg] (30 in M&G).
  explicit HarrisPriester(double n = 2.0, double lag_deg = 30.0);

  /// Lowest and highest tabulated heights [km].
  static constexpr double min_height_km = 100.0;
  static constexpr double max_height_km = 1000.0;

  /// Minimum / maximum density at a height [kg/m^3]: 0 above 1000 km (as M&G);
  /// PreconditionError below 100 km.
  double rho_min_kg_m3(double height_km) const;
  double rho_max_kg_m3(double height_km) const;

  /// Unit vector of the bulge apex: the Sun's direction turned by the lag about the z axis.
  Eigen::Vector3d bulge_direction(const Eigen::Vector3d& sun_direction) const;

  /// Density at position r_m [m] with the Sun's direction sun_direction (any length), both in
  /// the same Earth-centred frame whose z axis is the Earth's rotation axis (GCRF or
  /// true-of-date: the difference, < 0.1 deg, is far below the model's accuracy), at the
  /// height height_km [km] above the ellipsoid.
  HarrisPriesterResult density(const Eigen::Vector3d& r_m, const Eigen::Vector3d& sun_direction, double height_km) const;

  /// Same, with the geodetic height of r_m on the GRS80 ellipsoid (frames/geodetic.hpp,
  /// treating the frame's z axis as the polar axis).
  HarrisPriesterResult density(const Eigen::Vector3d& r_m, const Eigen::Vector3d& sun_direction) const;

  double n() const { return n_; }
  double lag_deg() const { return lag_deg_; }

 private:
  double n_;
  double lag_deg_;
  double cos_lag_, sin_lag_;
};


}  // namespace graceloop::atmosphere
