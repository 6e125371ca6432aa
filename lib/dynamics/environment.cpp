// The Earth's shadow (see environment.hpp).
#include "dynamics/environment.hpp"

#include <cmath>

#include <algorithm>

#include "core/constants.hpp"

namespace graceloop::dynamics {

double sunlight_fraction(EclipseModel model, const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun) {
  if (model == EclipseModel::none) return 1.0;
  const double Re = constants::earth_equatorial_radius_grs80_m;
  if (model == EclipseModel::cylindrical) {
    Eigen::Vector3d s = r_sun.normalized();
    double along = r.dot(s);
    if (along >= 0) return 1.0;
    return (r - along * s).norm() < Re ? 0.0 : 1.0;
  }
  // Conical (M&G eq. 3.85-3.87): apparent radii a (Sun), b (Earth), separation c.
  Eigen::Vector3d to_sun = r_sun - r;
  double a = std::asin(std::min(1.0, constants::sun_radius_m / to_sun.norm()));
  double b = std::asin(std::min(1.0, Re / r.norm()));
  double c = std::acos(std::clamp(-r.dot(to_sun) / (r.norm() * to_sun.norm()), -1.0, 1.0));
  if (c >= a + b) return 1.0;
  if (c <= b - a) return 0.0;       // total eclipse (umbra)
  if (c <= a - b) return 1.0 - (b * b) / (a * a);  // annular: Earth disc inside the Sun's
  double x = (c * c + a * a - b * b) / (2 * c);
  double y = std::sqrt(std::max(0.0, a * a - x * x));
  double A = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) + b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return 1.0 - A / (M_PI * a * a);
}

}  // namespace graceloop::dynamics
