#include "geometry/lut.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"

namespace graceloop::geometry {

namespace {

constexpr const char* kFormat = "graceloop-force-lut-1";
constexpr const char* kDirectionConvention =
    "d_srf = (sin(theta) cos(phi), sin(theta) sin(phi), cos(theta)); theta [0, pi] from +Z (nadir) of the SRF, "
    "phi [0, 2 pi) from +X (towards the other satellite) towards +Y; SRF: +X ranging instrument, +Z nadir, -Z zenith";
constexpr const char* kDragConvention =
    "drag: d = unit velocity relative to the atmosphere in the SRF; force = 1/2 rho v^2 c_D * force_coefficient, "
    "torque about the centre of mass = 1/2 rho v^2 c_D * torque_coefficient; per facet df = -(n.d) d dA on exposed "
    "facets";
constexpr const char* kSrpConvention =
    "srp: d = unit vector to the Sun in the SRF; force = P * force_coefficient (P = W/c), torque = P * "
    "torque_coefficient; per lit facet df = -[(1-c_s) d + 2 (c_s cos + c_d/3) n] cos dA (Montenbruck & Gill 2000 "
    "eq. 3.76)";

void put(std::vector<double>& t, std::size_t at, const ForceCoefficients& c) {
  for (int k = 0; k < 3; ++k) {
    t[at + k] = c.force_srf_m2(k);
    t[at + 3 + k] = c.torque_srf_m3(k);
  }
  t[at + 6] = c.projected_area_m2;
}

ForceCoefficients get(const std::vector<double>& t, std::size_t at) {
  ForceCoefficients c;
  c.force_srf_m2 = Eigen::Vector3d(t[at], t[at + 1], t[at + 2]);
  c.torque_srf_m3 = Eigen::Vector3d(t[at + 3], t[at + 4], t[at + 5]);
  c.projected_area_m2 = t[at + 6];
  return c;
}

}  // namespace

std::optional<std::string> resolution_problem(const double& resolution_deg) {
  const double k = 180.0 / resolution_deg;
  if (!(resolution_deg > 0) || std::abs(k - std::round(k)) > 1e-9 || k < 2)
    return "value " + std::to_string(resolution_deg) + " does not divide 180 deg into at least 2 steps";
  if (resolution_deg < 0.25)
    return "value " + std::to_string(resolution_deg) + " deg is below 0.25 deg (over a million directions; docs/faults.md)";
  return std::nullopt;
}

LutOptions read_lut_options(const config::Node& node) {
  LutOptions o;
  o.resolution_deg = node.get<double>("resolution_deg", o.resolution_deg, "deg",
                                      "grid step in theta and phi (must divide 180)", resolution_problem);
  o.sample_spacing_m = node.get<double>("sample_spacing_m", o.sample_spacing_m, "m",
                                        "ray sample spacing on facets that can be shadowed (>= 1 mm)", config::positive);
  if (!node.documenting() && o.sample_spacing_m < 1e-3)
    node.fail("sample_spacing_m", "value " + std::to_string(o.sample_spacing_m) +
                                      " m is below 1 mm (billions of rays on a metre-sized satellite; docs/faults.md)");
  return o;
}

Eigen::Vector3d direction_srf(double theta_rad, double phi_rad) {
  if (theta_rad == 0.0) return {0, 0, 1};
  if (theta_rad == std::numbers::pi) return {0, 0, -1};
  const double s = std::sin(theta_rad);
  return {s * std::cos(phi_rad), s * std::sin(phi_rad), std::cos(theta_rad)};
}

ForceTable ForceTable::build(const RayTracedForces& model, const LutOptions& options,
                             const std::function<void(int, int)>& progress) {
  GRACELOOP_REQUIRE(!resolution_problem(options.resolution_deg), "the resolution is a grid step (resolution_problem)");
  const double k = 180.0 / options.resolution_deg;
  const auto t0 = std::chrono::steady_clock::now();
  ForceTable t;
  t.options_ = options;
  t.n_theta_ = static_cast<int>(std::lround(k)) + 1;
  t.n_phi_ = 2 * (t.n_theta_ - 1);
  t.step_rad_ = std::numbers::pi / (t.n_theta_ - 1);
  const std::size_t nodes = static_cast<std::size_t>(t.n_theta_) * t.n_phi_;
  t.drag_.assign(nodes * kValues, 0.0);
  t.srp_.assign(nodes * kValues, 0.0);
  for (int i = 0; i < t.n_theta_; ++i) {
    const bool pole = i == 0 || i == t.n_theta_ - 1;
    const double theta = i == t.n_theta_ - 1 ? std::numbers::pi : i * t.step_rad_;
    DirectionCoefficients pole_value;
    if (pole) pole_value = model.evaluate(direction_srf(theta, 0.0));
    for (int j = 0; j < t.n_phi_; ++j) {
      DirectionCoefficients c = pole ? pole_value : model.evaluate(direction_srf(theta, j * t.step_rad_));
      const std::size_t at = (static_cast<std::size_t>(i) * t.n_phi_ + j) * kValues;
      put(t.drag_, at, c.drag);
      put(t.srp_, at, c.srp);
    }
    if (progress) progress(i + 1, t.n_theta_);
  }
  const Shape& s = model.shape();
  t.body_ = {s.name(), s.mass(), s.drag_coefficient()};
  for (const auto& tri : s.triangles()) {
    for (const auto* p : {&tri.a_srf_m, &tri.b_srf_m, &tri.c_srf_m})
      for (int c = 0; c < 3; ++c) t.triangles_m_.push_back((*p)(c));
    t.triangle_facet_.push_back(static_cast<long>(tri.facet));
  }
  for (const auto& f : s.facets()) t.facet_names_.push_back(f.name);
  t.build_s_ = seconds_since(t0);
  return t;
}

ForceTable ForceTable::build_logged(const RayTracedForces& model, const LutOptions& options) {
  const double n_theta = std::round(180.0 / options.resolution_deg) + 1, directions = n_theta * 2 * (n_theta - 1);
  const double rays = static_cast<double>(model.caster().sample_count());
  if (rays > 0)
    spdlog::info("lut {}: {:.0f} directions at {} deg, up to {:.0f} rays each ({:.2g} ray samples at most)",
                 model.shape().name(), directions, options.resolution_deg, rays, directions * rays);
  else
    spdlog::info("lut {}: {:.0f} directions at {} deg (no facet can be shadowed: no rays)", model.shape().name(), directions,
                 options.resolution_deg);
  Progress progress("lut " + model.shape().name(), 1.0, 30.0);
  ForceTable table = build(model, options, [&](int done, int total) { progress.update(double(done) / total); });
  progress.finish();
  return table;
}

ForceCoefficients ForceTable::lookup(const std::vector<double>& table, const Eigen::Vector3d& d) const {
  const double rho = std::hypot(d.x(), d.y());
  GRACELOOP_REQUIRE((rho > 0 || d.z() != 0) && std::isfinite(rho + d.z()),
                    "lookup direction must be a finite non-zero vector");
  const double theta = std::atan2(rho, d.z());  // [0, pi]
  double phi = std::atan2(d.y(), d.x());
  if (phi < 0) phi += 2.0 * std::numbers::pi;
  const double u = theta / step_rad_;
  const int i = std::min(static_cast<int>(u), n_theta_ - 2);
  const double a = u - i;
  const double w = phi / step_rad_;
  const int j_raw = static_cast<int>(w);
  const double b = w - j_raw;
  const int j0 = j_raw % n_phi_, j1 = (j_raw + 1) % n_phi_;
  const std::size_t r0 = static_cast<std::size_t>(i) * n_phi_, r1 = r0 + n_phi_;
  const double w00 = (1 - a) * (1 - b), w01 = (1 - a) * b, w10 = a * (1 - b), w11 = a * b;
  const double* p00 = &table[(r0 + j0) * kValues];
  const double* p01 = &table[(r0 + j1) * kValues];
  const double* p10 = &table[(r1 + j0) * kValues];
  const double* p11 = &table[(r1 + j1) * kValues];
  double v[kValues];
  for (int k = 0; k < kValues; ++k) v[k] = w00 * p00[k] + w01 * p01[k] + w10 * p10[k] + w11 * p11[k];
  ForceCoefficients c;
  c.force_srf_m2 = Eigen::Vector3d(v[0], v[1], v[2]);
  c.torque_srf_m3 = Eigen::Vector3d(v[3], v[4], v[5]);
  c.projected_area_m2 = v[6];
  return c;
}

DirectionCoefficients ForceTable::node(int i, int j) const {
  GRACELOOP_REQUIRE(i >= 0 && i < n_theta_ && j >= 0 && j < n_phi_, "grid node out of range");
  const std::size_t at = (static_cast<std::size_t>(i) * n_phi_ + j) * kValues;
  return {get(drag_, at), get(srp_, at)};
}

void ForceTable::write(const std::filesystem::path& path, const io::Provenance& provenance) const {
  namespace L = layout::lut;
  auto put = [](io::Writer& w, const layout::Dataset& d, const std::vector<double>& v, const std::vector<hsize_t>& dims) {
    w.write(layout::path(d), v, dims, d.units, d.description);
  };
  auto attr = [](io::Writer& w, const layout::Attribute& a, const auto& value) { w.attribute(a.object, a.name, value); };
  io::Writer w(path, provenance);
  std::vector<double> theta(n_theta_), phi(n_phi_);
  for (int i = 0; i < n_theta_; ++i) theta[i] = i == n_theta_ - 1 ? std::numbers::pi : i * step_rad_;
  for (int j = 0; j < n_phi_; ++j) phi[j] = j * step_rad_;
  put(w, L::theta_rad, theta, {theta.size()});
  put(w, L::phi_rad, phi, {phi.size()});
  const hsize_t nt = static_cast<hsize_t>(n_theta_), np = static_cast<hsize_t>(n_phi_);
  const std::size_t nodes = static_cast<std::size_t>(n_theta_) * n_phi_;
  auto split = [&](const std::vector<double>& t, int first, int count) {
    std::vector<double> out(nodes * count);
    for (std::size_t n = 0; n < nodes; ++n)
      for (int k = 0; k < count; ++k) out[n * count + k] = t[n * kValues + first + k];
    return out;
  };
  put(w, L::projected_area, split(drag_, 6, 1), {nt, np});
  put(w, L::drag_force, split(drag_, 0, 3), {nt, np, 3});
  put(w, L::drag_torque, split(drag_, 3, 3), {nt, np, 3});
  put(w, L::srp_force, split(srp_, 0, 3), {nt, np, 3});
  put(w, L::srp_torque, split(srp_, 3, 3), {nt, np, 3});
  put(w, L::mass, {body_.mass.mass_kg}, {1});
  put(w, L::center_of_mass, std::vector<double>(body_.mass.center_of_mass_srf_m.data(), body_.mass.center_of_mass_srf_m.data() + 3), {3});
  Eigen::Matrix3d in = body_.mass.inertia_kg_m2;
  put(w, L::inertia, std::vector<double>(in.data(), in.data() + 9), {3, 3});
  put(w, L::drag_coefficient, {body_.drag_coefficient}, {1});
  put(w, L::triangles, triangles_m_, {triangle_facet_.size(), 3, 3});
  w.write_int(layout::path(L::triangle_facet), triangle_facet_, {triangle_facet_.size()}, L::triangle_facet.units,
              L::triangle_facet.description);
  w.write_strings(layout::path(L::facet_names), facet_names_, L::facet_names.description);
  attr(w, L::format, std::string(kFormat));
  attr(w, L::shape_name, body_.shape_name);
  attr(w, L::direction_convention, std::string(kDirectionConvention));
  attr(w, L::drag_convention, std::string(kDragConvention));
  attr(w, L::srp_convention, std::string(kSrpConvention));
  w.attribute(L::grid.object, L::grid.name,
              "theta_i = i h, i = 0..n_theta-1 (poles included); phi_j = j h, j = 0..n_phi-1 (periodic, 2 pi not "
              "stored); data arrays [theta, phi, component]");
  attr(w, L::resolution_deg, options_.resolution_deg);
  attr(w, L::sample_spacing_m, options_.sample_spacing_m);
  attr(w, L::wall_time_s, build_s_);
  w.commit();
}

namespace {

/// The table at `path` opened for reading, its format and completeness checked.
io::Reader open_table(const std::filesystem::path& path) {
  namespace L = layout::lut;
  io::Reader r(path);
  if (!r.has_attribute(L::format.object, L::format.name) || r.attribute(L::format.object, L::format.name) != kFormat)
    throw InputError({path.string()}, std::string("not a graceloop force lookup table (root attribute format != '") +
                                          kFormat + "')");
  r.require_complete();
  return r;
}

TableBody read_body(const io::Reader& r) {
  namespace L = layout::lut;
  auto read = [&r](const layout::Dataset& d) { return r.read(layout::path(d)); };
  TableBody b;
  b.shape_name = r.attribute(L::shape_name.object, L::shape_name.name);
  b.mass.mass_kg = read(L::mass).values.at(0);
  auto com = read(L::center_of_mass).values;
  b.mass.center_of_mass_srf_m = Eigen::Vector3d(com.at(0), com.at(1), com.at(2));
  auto in = read(L::inertia).values;
  for (int k = 0; k < 9; ++k) b.mass.inertia_kg_m2.data()[k] = in.at(k);
  b.drag_coefficient = read(L::drag_coefficient).values.at(0);
  return b;
}

}  // namespace

TableBody read_table_body(const std::filesystem::path& path) { return read_body(open_table(path)); }

ForceTable ForceTable::load(const std::filesystem::path& path) {
  namespace L = layout::lut;
  const io::Reader r = open_table(path);
  ForceTable t;
  t.options_.resolution_deg = r.attribute_number(L::resolution_deg.object, L::resolution_deg.name);
  t.options_.sample_spacing_m = r.attribute_number(L::sample_spacing_m.object, L::sample_spacing_m.name);
  t.body_ = read_body(r);
  auto read = [&r](const layout::Dataset& d) { return r.read(layout::path(d)); };
  auto theta = read(L::theta_rad), phi = read(L::phi_rad);
  t.n_theta_ = static_cast<int>(theta.values.size());
  t.n_phi_ = static_cast<int>(phi.values.size());
  if (t.n_theta_ < 3 || t.n_phi_ != 2 * (t.n_theta_ - 1))
    throw InputError({path.string()}, "inconsistent grid: " + std::to_string(t.n_theta_) + " theta and " +
                                          std::to_string(t.n_phi_) + " phi values (expected n_phi = 2 (n_theta - 1))");
  t.step_rad_ = std::numbers::pi / (t.n_theta_ - 1);
  const std::size_t nodes = static_cast<std::size_t>(t.n_theta_) * t.n_phi_;
  t.drag_.assign(nodes * kValues, 0.0);
  t.srp_.assign(nodes * kValues, 0.0);
  auto merge = [&](std::vector<double>& dst, const layout::Dataset& d, int first, int count) {
    const std::string name = layout::path(d);
    auto ds = r.read(name);
    if (ds.values.size() != nodes * count)
      throw InputError({path.string()}, name + " has " + std::to_string(ds.values.size()) + " values, expected " +
                                            std::to_string(nodes * count));
    for (std::size_t n = 0; n < nodes; ++n)
      for (int k = 0; k < count; ++k) dst[n * kValues + first + k] = ds.values[n * count + k];
  };
  merge(t.drag_, L::drag_force, 0, 3);
  merge(t.drag_, L::drag_torque, 3, 3);
  merge(t.drag_, L::projected_area, 6, 1);
  merge(t.srp_, L::srp_force, 0, 3);
  merge(t.srp_, L::srp_torque, 3, 3);
  merge(t.srp_, L::projected_area, 6, 1);
  t.triangles_m_ = read(L::triangles).values;
  t.triangle_facet_ = r.read_int(layout::path(L::triangle_facet));
  t.facet_names_ = r.read_strings(layout::path(L::facet_names));
  return t;
}

}  // namespace graceloop::geometry
