// Physical validity of a rigid body's inertia tensor, checked wherever one is read (shape
// files, scenarios): finite, positive definite, and the principal moments I1 <= I2 <= I3
// obeying the triangle inequality I1 + I2 >= I3 (true of every mass distribution:
// I1 + I2 - I3 = 2 * integral of z^2 dm in the principal axes).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace graceloop {

/// The problem of `inertia_kg_m2` (a tensor about the centre of mass [kg m^2]) as a phrase
/// for a message ("principal moments 1, 1, 100 kg m^2 violate ..."), or nothing when it is
/// the inertia of some body.
std::optional<std::string> inertia_problem(const Eigen::Matrix3d& inertia_kg_m2);

}  // namespace graceloop
