#include "core/inertia.hpp"

#include <Eigen/Eigenvalues>
#include <cstdio>

namespace graceloop {

std::optional<std::string> inertia_problem(const Eigen::Matrix3d& I) {
  if (!I.allFinite()) return "has a value that is not finite";
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
  char moments[160];
  std::snprintf(moments, sizeof moments, "principal moments %.6g, %.6g, %.6g kg m^2", ev(0), ev(1), ev(2));
  if (!(ev(0) > 0)) return std::string(moments) + " are not all positive (the tensor must be positive definite)";
  if (ev(0) + ev(1) < ev(2) * (1 - 1e-12))
    return std::string(moments) + " violate the triangle inequality I1 + I2 >= I3 (no mass distribution has them)";
  return std::nullopt;
}

}  // namespace graceloop
