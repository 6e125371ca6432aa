#include "geometry/shadow.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace graceloop::geometry {

namespace {

/// Ray origins start this far off their facet along its normal [m], well above the float
/// rounding of coordinates of a few metres (~2e-7 m), well below any real gap.
constexpr double kOriginOffset_m = 1e-5;

void check_device(RTCDevice device, const char* what) {
  RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE) throw Error(std::string("Embree: ") + what + " failed with error code " + std::to_string(e));
}

/// Can facet j shadow facet i from some direction? Only if part of j lies in front of i's plane.
bool in_front(const Facet& i, const Facet& j) {
  const double tol = 1e-9 * std::max(1.0, std::sqrt(i.area_m2));
  for (const auto& v : j.vertices_srf_m)
    if ((v - i.centroid_srf_m).dot(i.normal_srf) > tol) return true;
  return false;
}

}  // namespace

ShadowCaster::ShadowCaster(const Shape& shape, double sample_spacing_m) : spacing_m_(sample_spacing_m) {
  GRACELOOP_REQUIRE(sample_spacing_m > 0, "sample spacing must be positive");
  device_.reset(rtcNewDevice("threads=1,verbose=0"));
  if (!device_) throw Error("Embree: rtcNewDevice failed (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  scene_.reset(rtcNewScene(device_.get()));
  rtcSetSceneFlags(scene_.get(), RTC_SCENE_FLAG_ROBUST);  // no leaks along shared edges
  rtcSetSceneBuildQuality(scene_.get(), RTC_BUILD_QUALITY_HIGH);
  const auto& tris = shape.triangles();
  RTCGeometry geom = rtcNewGeometry(device_.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), 3 * tris.size()));
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), tris.size()));
  check_device(device_.get(), "allocating the geometry buffers");
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const Eigen::Vector3d* p[3] = {&tris[t].a_srf_m, &tris[t].b_srf_m, &tris[t].c_srf_m};
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) v[9 * t + 3 * k + c] = static_cast<float>((*p[k])(c));
      idx[3 * t + k] = static_cast<unsigned>(3 * t + k);
    }
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene_.get(), geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene_.get());
  check_device(device_.get(), "building the scene");

  const auto& facets = shape.facets();
  samples_.resize(facets.size());
  for (const auto& f : facets) {
    normals_.push_back(f.normal_srf);
    centroids_.push_back(f.centroid_srf_m);
    areas_.push_back(f.area_m2);
  }
  for (std::size_t i = 0; i < facets.size(); ++i) {
    bool shadowable = false;
    for (std::size_t j = 0; j < facets.size() && !shadowable; ++j) shadowable = j != i && in_front(facets[i], facets[j]);
    if (!shadowable) continue;
    for (const auto& t : tris) {
      if (t.facet != i) continue;
      const Eigen::Vector3d ab = t.b_srf_m - t.a_srf_m, ac = t.c_srf_m - t.a_srf_m;
      double longest = std::max({ab.norm(), ac.norm(), (t.c_srf_m - t.b_srf_m).norm()});
      const double n_real = std::ceil(longest / spacing_m_);
      if (n_real * n_real > max_ray_samples)
        throw InputError({"", 0, "sample_spacing_m"}, "spacing " + std::to_string(spacing_m_) + " m gives " +
                                                          std::to_string(n_real * n_real) + " ray samples on one triangle; at most " +
                                                          std::to_string(max_ray_samples) + " are accepted (docs/faults.md)");
      const int n = std::max(1, static_cast<int>(n_real));
      const long count = static_cast<long>(n) * n;
      const double w = t.area_m2 / double(count);
      // R2 low-discrepancy sequence (Roberts 2018: alpha = (1/g, 1/g^2), g the plastic number
      // 1.32471795724474602596) folded into the triangle: as uniform as a lattice, but with no
      // rows parallel to the facet edges, so a shadow edge parallel to a facet edge uncovers
      // the samples one by one (steps of A/n^2, not whole rows of A/n).
      constexpr double g = 1.32471795724474602596;
      constexpr double a1 = 1.0 / g, a2 = 1.0 / (g * g);
      for (long k = 0; k < count; ++k) {
        double u = std::fmod(0.5 + a1 * double(k + 1), 1.0), vv = std::fmod(0.5 + a2 * double(k + 1), 1.0);
        if (u + vv > 1.0) {
          u = 1.0 - u;
          vv = 1.0 - vv;
        }
        Eigen::Vector3d p = t.a_srf_m + u * ab + vv * ac;
        Eigen::Vector3d o = p + kOriginOffset_m * facets[i].normal_srf;
        samples_[i].push_back({o.cast<float>(), w, p});
      }
    }
  }
}

std::size_t ShadowCaster::sample_count() const {
  std::size_t n = 0;
  for (const auto& s : samples_) n += s.size();
  return n;
}

std::vector<LitFacet> ShadowCaster::illuminate(const Eigen::Vector3d& d_srf) const {
  std::vector<LitFacet> out(normals_.size());
  const Eigen::Vector3f d = d_srf.cast<float>();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (std::size_t i = 0; i < normals_.size(); ++i) {
    if (!(normals_[i].dot(d_srf) > 0)) continue;
    if (samples_[i].empty()) {
      out[i] = {areas_[i], centroids_[i]};
      continue;
    }
    // one coherent stream of rays per facet (all parallel, origins on one plane)
    std::vector<RTCRay> rays(samples_[i].size());
    for (std::size_t k = 0; k < rays.size(); ++k) {
      const auto& o = samples_[i][k].origin_srf_m;
      RTCRay& ray = rays[k];
      ray.org_x = o.x();
      ray.org_y = o.y();
      ray.org_z = o.z();
      ray.dir_x = d.x();
      ray.dir_y = d.y();
      ray.dir_z = d.z();
      ray.tnear = 0.0f;
      ray.tfar = std::numeric_limits<float>::infinity();
      ray.time = 0.0f;
      ray.mask = 0xFFFFFFFFu;
      ray.id = static_cast<unsigned>(k);
      ray.flags = 0;
    }
    rtcOccluded1M(scene_.get(), &context, rays.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRay));
    double lit = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < rays.size(); ++k) {
      if (rays[k].tfar >= 0.0f) {  // Embree sets tfar = -inf when the ray is blocked
        const auto& smp = samples_[i][k];
        lit += smp.area_m2;
        moment += smp.area_m2 * smp.position_srf_m;
      }
    }
    std::size_t blocked = 0;
    for (const auto& r : rays) blocked += r.tfar < 0.0f;
    if (blocked == 0) out[i] = {areas_[i], centroids_[i]};  // fully lit: exact
    else if (lit > 0) out[i] = {lit, moment / lit};
  }
  return out;
}

}  // namespace graceloop::geometry
