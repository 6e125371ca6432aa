// A satellite shape: a facet mesh in the satellite reference frame (SRF: +X towards the
// ranging instrument / the other satellite, +Z nadir, -Z zenith) with optical properties per
// facet, plus mass, centre of mass and inertia tensor.
//
// A shape is read from a YAML file (configs/shapes/*.yaml; facets given inline, or a mesh
// imported from an OBJ or STL file) and checked: planar convex facets of non-zero area,
// reflectivities in [0,1] with specular + diffuse <= 1, and, where `closed: true`, a closed
// consistently oriented mesh with outward normals (positive enclosed volume). Facets are
// kept as given (triangles or quads) and also split into triangles for ray tracing.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace graceloop::geometry {

/// Most facets a shape may have: the shadowing set-up compares every pair of facets (about
/// 13 s for 40 000 facets on one core; docs/faults.md).
inline constexpr std::size_t max_facets = 50000;


/// Visible-light optical properties of a surface (fractions of the incident photons).
struct Optics {
  double specular = 0.0;    ///< specular reflectivity c_s [1]
  double diffuse = 0.0;     ///< diffuse (Lambertian) reflectivity c_d [1]
  double emissivity = 0.0;  ///< infrared emissivity [1] (kept for later thermal models)
  /// Absorptivity 1 - c_s - c_d [1].
  double absorptivity() const { return 1.0 - specular - diffuse; }
};

/// A planar convex facet as given in the input (3 or more vertices, counter-clockwise seen
/// from outside, so that the right-hand normal points outward).
struct Facet {
  std::string name;                       ///< name from the input ("nadir"), or "facet N"
  std::string material;                   ///< material name
  std::vector<Eigen::Vector3d> vertices_srf_m;  ///< vertices in the SRF [m]
  Eigen::Vector3d normal_srf;             ///< outward unit normal in the SRF [1]
  Eigen::Vector3d centroid_srf_m;         ///< area centroid in the SRF [m]
  double area_m2 = 0.0;                   ///< area [m^2]
  Optics optics;                          ///< optical properties
};

/// A triangle of the ray-tracing mesh, with the index of the facet it belongs to.
struct Triangle {
  Eigen::Vector3d a_srf_m, b_srf_m, c_srf_m;  ///< vertices in the SRF [m], counter-clockwise
  std::size_t facet = 0;                      ///< index into Shape::facets()
  double area_m2 = 0.0;                       ///< area [m^2]
};

/// Mass properties of a satellite.
struct MassProperties {
  double mass_kg = 0.0;                        ///< total mass [kg]
  Eigen::Vector3d center_of_mass_srf_m = Eigen::Vector3d::Zero();  ///< centre of mass in the SRF [m]
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< inertia tensor about the centre of mass, SRF axes [kg m^2]
};

/// A checked satellite shape.
class Shape {
 public:
  /// Builds and checks a shape; throws InputError{file} naming the facet index and the
  /// reason for a degenerate, non-planar or non-convex facet, bad optics, or (when
  /// `closed`) an open or inconsistently oriented mesh.
  static Shape make(std::string name, std::vector<Facet> facets, const MassProperties& mass, bool closed,
                    const std::string& source, double drag_coefficient = 0.0);

  const std::string& name() const { return name_; }
  const std::vector<Facet>& facets() const { return facets_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  const MassProperties& mass() const { return mass_; }
  /// Drag coefficient c_D of the configuration [1] (0 when the file gives none).
  double drag_coefficient() const { return c_d_; }
  bool closed() const { return closed_; }
  /// Sum of the facet areas [m^2].
  double total_area_m2() const;
  /// Enclosed volume by the divergence theorem [m^3] (meaningful for closed meshes).
  double volume_m3() const;

 private:
  std::string name_;
  std::vector<Facet> facets_;
  std::vector<Triangle> triangles_;
  MassProperties mass_;
  double c_d_ = 0.0;
  bool closed_ = true;
};

/// Reads a shape YAML file (keys: name, mass_kg, center_of_mass_m, inertia_kg_m2, closed,
/// drag_coefficient, materials, facets and/or mesh); a mesh path is relative to the file.
Shape load_shape(const std::filesystem::path& path);
/// Same from an already opened config node (for shapes embedded in another config).
Shape read_shape(const config::Node& node, const std::filesystem::path& base_dir);

/// Computes a facet's normal, centroid and area from its vertices (Newell's method);
/// zero area gives a zero normal.
Facet complete_facet(Facet f);

}  // namespace graceloop::geometry
