// Geodetic latitude, longitude and height on the GRS80 ellipsoid (ERFA eraGc2gd/eraGd2gc): the
// one ellipsoid of graceloop (orbit heights, the density models' heights, the density
// command's points). WGS84 differs from it only in the flattening (1/298.257223563), by
// less than 0.1 mm in height.
#pragma once

#include <Eigen/Core>

namespace graceloop::frames {

/// GRS80 (Moritz 1980): a = 6378137 m, 1/f = 298.257222101.
struct Geodetic {
  double latitude_rad;   ///< geodetic latitude
  double longitude_rad;  ///< east longitude
  double height_m;       ///< ellipsoidal height
};

Geodetic to_geodetic(const Eigen::Vector3d& r_itrf_m);
Eigen::Vector3d from_geodetic(const Geodetic& g);

}  // namespace graceloop::frames
