// Force lookup tables: drag and SRP force/torque coefficients and the projected area of a
// shape, tabulated over incidence directions on the whole sphere, and the runtime lookup.
//
// Direction convention (SRF): d = (sin(theta) cos(phi), sin(theta) sin(phi), cos(theta)),
// theta in [0, pi] from +Z (nadir) towards the XY plane, phi in [0, 2 pi) from +X towards
// +Y. Grid: theta_i = i h (i = 0..180/h, both poles included), phi_j = j h (j = 0..360/h - 1,
// periodic), h the resolution. Drag uses d = velocity relative to the atmosphere, SRP
// d = direction to the Sun (see forces.hpp for the per-facet formulas and units).
//
// Lookup: bilinear in (theta, phi), periodic in phi (continuous across phi = 0 / 2 pi); the
// rows theta = 0 and theta = pi hold one direction each, so the interpolant is continuous
// at the poles too. A lookup allocates nothing and costs a few tens of nanoseconds.
//
// HDF5 layout (io/layout.hpp, layout::lut; docs/layout.md): theta_rad [n_theta], phi_rad
// [n_phi], projected_area_m2 [n_theta, n_phi], drag/ and srp/force_coefficient_m2 and
// torque_coefficient_m3 [n_theta, n_phi, 3], shape/* (mass_kg, center_of_mass_m,
// inertia_kg_m2, c_D, triangles_m for plots); root attributes explain the conventions.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/forces.hpp"
#include "io/provenance.hpp"

namespace graceloop::geometry {

/// How a table is built.
struct LutOptions {
  double resolution_deg = 1.0;    ///< grid step in theta and phi [deg]; must divide 180
  double sample_spacing_m = 0.05; ///< ray sample spacing on facets that can be shadowed [m]
  bool operator==(const LutOptions&) const = default;
};

/// Reads LutOptions from a config node (keys resolution_deg, sample_spacing_m).
LutOptions read_lut_options(const config::Node& node);
/// Why `resolution_deg` is no grid step of a table (it must divide 180 deg into at least 2
/// steps and be at least 0.25 deg, over a million directions below; docs/faults.md), or
/// nothing when it is one. A config validator (core/config.hpp) as it stands.
std::optional<std::string> resolution_problem(const double& resolution_deg);

/// What a table states of its body besides the coefficients: the shape's name, its mass
/// properties and c_D (0 when the shape gave none).
struct TableBody {
  std::string shape_name;
  MassProperties mass;
  double drag_coefficient = 0.0;  ///< [1]
};
/// Reads only that much of a table written by ForceTable::write: what a scenario needs to
/// describe a satellite without loading its coefficients. InputError{file} when the file is
/// no table or unfinished.
TableBody read_table_body(const std::filesystem::path& path);

/// Unit direction for grid angles theta, phi [rad] (exact poles at theta = 0 and pi).
Eigen::Vector3d direction_srf(double theta_rad, double phi_rad);

class ForceTable {
 public:
  /// Evaluates `model` on the grid; `progress(done, total)` is called after each theta row.
  static ForceTable build(const RayTracedForces& model, const LutOptions& options,
                          const std::function<void(int, int)>& progress = {});
  /// build() with a log line of the work (directions x rays per direction) and a progress
  /// line (core/log.hpp) named "lut SHAPE".
  static ForceTable build_logged(const RayTracedForces& model, const LutOptions& options);
  /// Reads a table written by write(); throws InputError{file} when it is not one.
  static ForceTable load(const std::filesystem::path& path);
  /// Writes the table, the shape's mass properties and triangles (io::Writer, committed).
  void write(const std::filesystem::path& path, const io::Provenance& provenance) const;

  /// Drag coefficients for v_hat_srf (velocity relative to the atmosphere, SRF; any norm > 0).
  ForceCoefficients drag(const Eigen::Vector3d& v_hat_srf) const { return lookup(drag_, v_hat_srf); }
  /// SRP coefficients for s_hat_srf (direction to the Sun, SRF; any norm > 0).
  ForceCoefficients srp(const Eigen::Vector3d& s_hat_srf) const { return lookup(srp_, s_hat_srf); }

  int n_theta() const { return n_theta_; }
  int n_phi() const { return n_phi_; }
  double resolution_deg() const { return options_.resolution_deg; }
  const LutOptions& options() const { return options_; }
  const std::string& shape_name() const { return body_.shape_name; }
  const MassProperties& mass() const { return body_.mass; }
  /// c_D given with the shape [1] (0 when none).
  double drag_coefficient() const { return body_.drag_coefficient; }
  /// Grid values at node (i, j) (no interpolation), for tests.
  DirectionCoefficients node(int i, int j) const;

 private:
  static constexpr int kValues = 7;  // force (3), torque (3), projected area
  ForceCoefficients lookup(const std::vector<double>& table, const Eigen::Vector3d& d) const;

  LutOptions options_;
  int n_theta_ = 0, n_phi_ = 0;
  double step_rad_ = 0.0;
  std::vector<double> drag_, srp_;  // [n_theta][n_phi][kValues]
  TableBody body_;  // the shape's name, mass properties and c_D
  double build_s_ = 0.0;              // wall time of build() [s] (0 for a loaded table)
  std::vector<double> triangles_m_;   // [n_tri][3][3] for plots
  std::vector<long> triangle_facet_;  // facet index of each triangle
  std::vector<std::string> facet_names_;
};

}  // namespace graceloop::geometry
