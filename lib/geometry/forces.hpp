// Drag and solar-radiation-pressure force coefficients of a facet shape for one incidence
// direction, with self-shadowing (see shadow.hpp), and their torques about the centre of mass.
//
// Direction d (unit vector in the SRF):
//   drag: d = v_hat, the satellite's velocity relative to the atmosphere; per exposed facet
//         (n . d > 0, not shadowed along +d)   df = -1/2 c_D rho v^2 (n . d) d dA
//         (Leipner et al.; eq. 3.97 in Montenbruck & Gill 2000 summed over facets).
//         Tabulated per unit 1/2 rho v^2 c_D: force coefficient [m^2].
//   SRP:  d = s, the unit vector from the satellite towards the Sun; per lit facet with
//         cos(theta) = n . s > 0
//         df = -P [ (1 - c_s) s + 2 (c_s cos(theta) + c_d / 3) n ] cos(theta) dA
//         (Leipner et al.; eq. 3.75/3.76 in Montenbruck & Gill 2000). Tabulated per unit P [m^2].
// Torques: sum over facets of (c_lit - r_com) x df, c_lit the centroid of the lit part
// (the force per area is uniform over a flat facet) [m^3 per unit 1/2 rho v^2 c_D or P].
// Projected area: sum of (n . d) x lit area [m^2] (shadow-aware cross-section).
#pragma once

#include <Eigen/Core>

#include <vector>

#include "geometry/shadow.hpp"
#include "geometry/shape.hpp"

namespace graceloop::geometry {

/// Force and torque coefficients for one direction.
struct ForceCoefficients {
  Eigen::Vector3d force_srf_m2 = Eigen::Vector3d::Zero();   ///< force per unit pressure, SRF [m^2]
  Eigen::Vector3d torque_srf_m3 = Eigen::Vector3d::Zero();  ///< torque about the centre of mass per unit pressure, SRF [m^3]
  double projected_area_m2 = 0.0;                           ///< shadow-aware projected area seen from d [m^2]
};

/// Both models for one direction.
struct DirectionCoefficients {
  ForceCoefficients drag;  ///< per unit 1/2 rho v^2 c_D, for v_hat = d
  ForceCoefficients srp;   ///< per unit P = W/c, for sun direction s = d
};

/// Sums the facet contributions for unit direction d_srf given the lit parts of the facets.
DirectionCoefficients facet_forces(const Shape& shape, const std::vector<LitFacet>& lit, const Eigen::Vector3d& d_srf);

/// Direct (ray-traced) evaluation for any direction: the reference for the lookup table.
class RayTracedForces {
 public:
  RayTracedForces(Shape shape, double sample_spacing_m);
  /// Coefficients for direction d_srf (need not be normalised; must be non-zero).
  DirectionCoefficients evaluate(const Eigen::Vector3d& d_srf) const;
  const Shape& shape() const { return shape_; }
  const ShadowCaster& caster() const { return caster_; }

 private:
  Shape shape_;
  ShadowCaster caster_;
};

}  // namespace graceloop::geometry
