// The shared environment of the pair: the Earth's shadow (cylindrical or conical with
// penumbra). The Sun and Moon come from ephemeris::SunMoonTable, tabulated over the span.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "dynamics/models.hpp"

namespace graceloop::dynamics {

enum class EclipseModel { none, cylindrical, conical };

/// Fraction of the solar disc visible from r (1 sunlit, 0 umbra).
/// cylindrical: geometric cylinder of the Earth's equatorial radius (Leipner et al.'s model);
/// conical: umbra and penumbra with the apparent discs of Sun and Earth (Montenbruck & Gill
/// 2000, sec. 3.4.2, eq. 3.85-3.87, spherical Earth of radius constants::earth_equatorial_radius_grs80_m,
/// Sun of radius constants::sun_radius_m).
double sunlight_fraction(EclipseModel model, const Eigen::Vector3d& r_sat_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m);

}  // namespace graceloop::dynamics
