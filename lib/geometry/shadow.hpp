// Self-shadowing of a shape by ray casting with Intel Embree 3 (Debian libembree-dev).
//
// For an incidence direction d (unit vector in the SRF pointing from the satellite towards
// the Sun, or along the velocity relative to the atmosphere, i.e. towards where the flow
// comes from), a facet with n . d > 0 is lit where a ray from its surface towards +d meets
// no other facet. Facets that no other facet can ever shadow (no vertex of any other facet
// lies in front of the facet's plane; e.g. every facet of a convex body) are exactly lit
// without rays. The others are sampled: each of their triangles gets n^2 points of the R2
// low-discrepancy sequence (n = ceil(longest edge / sample spacing)), each standing for
// 1/n^2 of its area, one ray per point; a fully lit facet gets exactly its area and
// centroid, a partly lit one its lit area to about (sample spacing x shadow-edge length),
// and the lit area changes in steps of A/n^2 as a shadow edge moves. Light passes through any gap between
// facets (e.g. between a panel and the body) down to the sample spacing.
#pragma once

#include <embree3/rtcore.h>

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "geometry/shape.hpp"

namespace graceloop::geometry {

/// Most ray samples on one triangle (memory: 40 bytes each; docs/faults.md).
inline constexpr double max_ray_samples = 2e7;


/// The lit part of one facet for one direction.
struct LitFacet {
  double lit_area_m2 = 0.0;  ///< lit area [m^2] (0 when the facet faces away)
  Eigen::Vector3d lit_centroid_srf_m = Eigen::Vector3d::Zero();  ///< centroid of the lit part in the SRF [m]
};

class ShadowCaster {
 public:
  /// Builds the Embree scene of the shape's triangles and the sample points of the facets
  /// that can be shadowed. `sample_spacing_m` > 0 is the target sub-triangle edge length.
  ShadowCaster(const Shape& shape, double sample_spacing_m);

  /// Lit area and centroid per facet (in Shape::facets() order) for unit direction d_srf.
  std::vector<LitFacet> illuminate(const Eigen::Vector3d& d_srf) const;

  /// Number of rays cast per call at most (samples of the facets that can be shadowed).
  std::size_t sample_count() const;
  /// True when facet i can be shadowed by another facet from some direction.
  bool can_be_shadowed(std::size_t facet) const { return !samples_[facet].empty(); }
  double sample_spacing_m() const { return spacing_m_; }

 private:
  struct DeviceDeleter {
    void operator()(RTCDevice d) const { rtcReleaseDevice(d); }
  };
  struct SceneDeleter {
    void operator()(RTCScene s) const { rtcReleaseScene(s); }
  };
  /// A sample point of a facet: position [m] and the area it stands for [m^2].
  struct Sample {
    Eigen::Vector3f origin_srf_m;
    double area_m2;
    Eigen::Vector3d position_srf_m;
  };

  std::unique_ptr<RTCDeviceTy, DeviceDeleter> device_;
  std::unique_ptr<RTCSceneTy, SceneDeleter> scene_;
  std::vector<Eigen::Vector3d> normals_, centroids_;
  std::vector<double> areas_;
  std::vector<std::vector<Sample>> samples_;  // empty: the facet is never shadowed
  double spacing_m_;
};

}  // namespace graceloop::geometry
