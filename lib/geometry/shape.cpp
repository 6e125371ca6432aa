#include "geometry/shape.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "core/error.hpp"
#include "core/inertia.hpp"
#include "geometry/mesh_io.hpp"

namespace graceloop::geometry {

namespace {

std::string facet_label(std::size_t i, const Facet& f) {
  return "facet " + std::to_string(i) + (f.name.empty() ? "" : " ('" + f.name + "')");
}

std::string point_text(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(10);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

/// Largest vertex distance from the centroid [m]: the facet's size for tolerances.
double facet_size_m(const Facet& f) {
  double r = 0.0;
  for (const auto& v : f.vertices_srf_m) r = std::max(r, (v - f.centroid_srf_m).norm());
  return r;
}

/// Checks one completed facet: enough vertices, non-zero area, planar, convex, optics.
void check_facet(std::size_t i, const Facet& f, const std::string& source) {
  const std::string who = facet_label(i, f);
  if (f.vertices_srf_m.size() < 3)
    throw InputError({source}, who + ": has " + std::to_string(f.vertices_srf_m.size()) +
                                   " vertices, expected at least 3");
  for (std::size_t k = 0; k < f.vertices_srf_m.size(); ++k)
    if (!f.vertices_srf_m[k].allFinite())
      throw InputError({source}, who + ": vertex " + std::to_string(k) + " (" + point_text(f.vertices_srf_m[k]) +
                                     ") is not finite (NaN or infinity)");
  const double size = facet_size_m(f);
  if (!(f.area_m2 > 1e-12 * std::max(1.0, size * size)))
    throw InputError({source}, who + ": zero-area facet (area " + std::to_string(f.area_m2) +
                                   " m^2; vertices collinear or repeated)");
  for (std::size_t k = 0; k < f.vertices_srf_m.size(); ++k) {
    double off = std::abs((f.vertices_srf_m[k] - f.centroid_srf_m).dot(f.normal_srf));
    if (off > 1e-6 * std::max(1.0, size))
      throw InputError({source}, who + ": not planar (vertex " + std::to_string(k) + " lies " +
                                     std::to_string(off) + " m off the facet plane)");
  }
  const std::size_t n = f.vertices_srf_m.size();
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p0 = f.vertices_srf_m[k];
    const auto& p1 = f.vertices_srf_m[(k + 1) % n];
    const auto& p2 = f.vertices_srf_m[(k + 2) % n];
    if ((p1 - p0).cross(p2 - p1).dot(f.normal_srf) < -1e-9 * std::max(1.0, size * size))
      throw InputError({source}, who + ": not convex at vertex " + std::to_string((k + 1) % n) +
                                     " (split it into convex facets)");
  }
  const Optics& o = f.optics;
  if (o.specular + o.diffuse > 1.0 + 1e-12)
    throw InputError({source}, who + " (material '" + f.material + "'): reflectivities specular + diffuse = " +
                                   std::to_string(o.specular + o.diffuse) + " exceed 1");
  auto in_unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (!in_unit(o.specular) || !in_unit(o.diffuse) || !in_unit(o.emissivity))
    throw InputError({source}, who + " (material '" + f.material + "'): specular " + std::to_string(o.specular) +
                                   ", diffuse " + std::to_string(o.diffuse) + ", emissivity " +
                                   std::to_string(o.emissivity) + " must each lie in [0, 1]");
}

/// Vertex key for matching edges: coordinates rounded to 1e-7 m.
using VertexKey = std::tuple<long long, long long, long long>;
VertexKey key_of(const Eigen::Vector3d& p) {
  return {std::llround(p.x() * 1e7), std::llround(p.y() * 1e7), std::llround(p.z() * 1e7)};
}

/// A closed, consistently oriented mesh traverses every edge once in each direction.
void check_closed(const std::vector<Facet>& facets, const std::string& source) {
  std::map<std::pair<VertexKey, VertexKey>, std::size_t> directed;  // edge -> facet
  for (std::size_t i = 0; i < facets.size(); ++i) {
    const auto& v = facets[i].vertices_srf_m;
    for (std::size_t k = 0; k < v.size(); ++k) {
      auto e = std::make_pair(key_of(v[k]), key_of(v[(k + 1) % v.size()]));
      auto [it, inserted] = directed.emplace(e, i);
      if (!inserted)
        throw InputError({source}, facet_label(i, facets[i]) + ": its edge " + point_text(v[k]) + " -> " +
                                       point_text(v[(k + 1) % v.size()]) + " is traversed in the same direction by " +
                                       facet_label(it->second, facets[it->second]) +
                                       ": inconsistent orientation (a normal points inward) or a non-manifold edge");
    }
  }
  for (std::size_t i = 0; i < facets.size(); ++i) {
    const auto& v = facets[i].vertices_srf_m;
    for (std::size_t k = 0; k < v.size(); ++k) {
      auto reverse = std::make_pair(key_of(v[(k + 1) % v.size()]), key_of(v[k]));
      if (!directed.count(reverse))
        throw InputError({source}, facet_label(i, facets[i]) + ": edge " + point_text(v[k]) + " -> " +
                                       point_text(v[(k + 1) % v.size()]) +
                                       " has no neighbouring facet: the mesh is open but 'closed: true' requires a "
                                       "closed surface (set closed: false for open shapes such as a single plate)");
    }
  }
}

std::vector<Triangle> triangulate(const std::vector<Facet>& facets) {
  std::vector<Triangle> out;
  for (std::size_t i = 0; i < facets.size(); ++i) {
    const auto& v = facets[i].vertices_srf_m;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {  // fan of a convex polygon
      double a = 0.5 * (v[k] - v[0]).cross(v[k + 1] - v[0]).norm();
      if (a <= 1e-14 * facets[i].area_m2) continue;  // collinear vertex inside an edge
      out.push_back({v[0], v[k], v[k + 1], i, a});
    }
  }
  return out;
}

Eigen::Vector3d vector3(const config::Node& n, const std::string& key, const std::string& unit,
                        const std::string& description) {
  auto v = n.require<std::vector<double>>(key, unit, description);
  if (n.documenting()) return Eigen::Vector3d::Zero();
  if (v.size() != 3) n.fail(key, "has " + std::to_string(v.size()) + " numbers, expected 3 (x, y, z)");
  return {v[0], v[1], v[2]};
}

MassProperties read_mass(const config::Node& node) {
  MassProperties m;
  m.mass_kg = node.require<double>("mass_kg", "kg", "total mass of the satellite", config::positive);
  m.center_of_mass_srf_m = vector3(node, "center_of_mass_m", "m", "centre of mass in the SRF");
  auto in = node.child("inertia_kg_m2", "inertia tensor about the centre of mass, SRF axes");
  double xx = in.require<double>("xx", "kg m^2", "I_xx", config::positive);
  double yy = in.require<double>("yy", "kg m^2", "I_yy", config::positive);
  double zz = in.require<double>("zz", "kg m^2", "I_zz", config::positive);
  double xy = in.get<double>("xy", 0.0, "kg m^2", "off-diagonal tensor entry xy");
  double xz = in.get<double>("xz", 0.0, "kg m^2", "off-diagonal tensor entry xz");
  double yz = in.get<double>("yz", 0.0, "kg m^2", "off-diagonal tensor entry yz");
  in.finish();
  m.inertia_kg_m2 << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  if (!node.documenting())
    if (auto problem = inertia_problem(m.inertia_kg_m2)) node.fail("inertia_kg_m2", "is not a physical inertia tensor: " + *problem);
  return m;
}

std::map<std::string, Optics> read_materials(const config::Node& node) {
  std::map<std::string, Optics> out;
  auto mats = node.child("materials", "optical properties by material name");
  if (node.documenting()) {
    auto m = mats.child_or_empty("NAME", "one material");
    m.require<double>("specular", "1", "specular reflectivity c_s (visible)");
    m.require<double>("diffuse", "1", "diffuse reflectivity c_d (visible)");
    m.get<double>("emissivity", 0.0, "1", "infrared emissivity (default: the absorptivity 1 - c_s - c_d)");
    return out;
  }
  for (const auto& kv : mats.yaml()) {
    auto name = kv.first.as<std::string>();
    auto m = mats.child(name, "material " + name);
    Optics o;
    o.specular = m.require<double>("specular", "1", "specular reflectivity c_s (visible)");
    o.diffuse = m.require<double>("diffuse", "1", "diffuse reflectivity c_d (visible)");
    o.emissivity = m.get<double>("emissivity", std::max(0.0, 1.0 - o.specular - o.diffuse), "1",
                                 "infrared emissivity (default: the absorptivity 1 - c_s - c_d)");
    m.finish();
    out[name] = o;
  }
  mats.finish();
  return out;
}

const Optics& find_material(const std::map<std::string, Optics>& mats, const config::Node& n, const std::string& key,
                            const std::string& name) {
  auto it = mats.find(name);
  if (it == mats.end()) {
    std::string known;
    for (const auto& [k, v] : mats) known += (known.empty() ? "" : ", ") + k;
    n.fail(key, "material '" + name + "' is not defined under materials (defined: " + known + ")");
  }
  return it->second;
}

}  // namespace

Facet complete_facet(Facet f) {
  const auto& v = f.vertices_srf_m;
  Eigen::Vector3d n2 = Eigen::Vector3d::Zero();  // Newell: twice the vector area
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double a_sum = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) n2 += v[k].cross(v[(k + 1) % v.size()]);
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {  // centroid from the fan triangles
    double a = 0.5 * (v[k] - v[0]).cross(v[k + 1] - v[0]).norm();
    c += a * (v[0] + v[k] + v[k + 1]) / 3.0;
    a_sum += a;
  }
  f.area_m2 = 0.5 * n2.norm();
  f.normal_srf = f.area_m2 > 0 ? Eigen::Vector3d(n2.normalized()) : Eigen::Vector3d::Zero();
  f.centroid_srf_m = a_sum > 0 ? Eigen::Vector3d(c / a_sum) : (v.empty() ? c : v[0]);
  return f;
}

Shape Shape::make(std::string name, std::vector<Facet> facets, const MassProperties& mass, bool closed,
                  const std::string& source, double drag_coefficient) {
  if (facets.empty()) throw InputError({source}, "the shape has no facets");
  if (facets.size() > max_facets)
    throw InputError({source}, "the shape has " + std::to_string(facets.size()) + " facets; at most " +
                                   std::to_string(max_facets) + " are accepted (the shadow test pairs every two facets; docs/faults.md)");
  for (auto& f : facets) f = complete_facet(std::move(f));
  for (std::size_t i = 0; i < facets.size(); ++i) check_facet(i, facets[i], source);
  if (closed) check_closed(facets, source);
  Shape s;
  s.name_ = std::move(name);
  s.facets_ = std::move(facets);
  s.triangles_ = triangulate(s.facets_);
  s.mass_ = mass;
  s.closed_ = closed;
  s.c_d_ = drag_coefficient;
  if (closed && !(s.volume_m3() > 0))
    throw InputError({source}, "the closed mesh encloses a volume of " + std::to_string(s.volume_m3()) +
                                   " m^3: its normals point inward (list the vertices counter-clockwise seen from "
                                   "outside)");
  return s;
}

double Shape::total_area_m2() const {
  double a = 0.0;
  for (const auto& f : facets_) a += f.area_m2;
  return a;
}

double Shape::volume_m3() const {
  double v = 0.0;  // divergence theorem: V = 1/3 sum (c . n) A
  for (const auto& f : facets_) v += f.centroid_srf_m.dot(f.normal_srf) * f.area_m2 / 3.0;
  return v;
}

Shape read_shape(const config::Node& node, const std::filesystem::path& base_dir) {
  auto name = node.get<std::string>("name", "shape", "", "name of the shape");
  MassProperties mass = read_mass(node);
  double c_d = node.get<double>("drag_coefficient", 0.0, "1", "drag coefficient c_D of this configuration "
                                                              "(0: none given; the orbit scenario sets it)",
                                config::non_negative);
  bool closed = node.get<bool>("closed", true, "", "require a closed, outward-oriented mesh");
  auto mats = read_materials(node);
  std::vector<Facet> facets;
  if (node.documenting() || node.has("facets")) {
    for (const auto& fn : node.sequence("facets", "facets: convex planar polygons, counter-clockwise from outside")) {
      Facet f;
      f.name = fn.get<std::string>("name", "", "", "facet name (optional)");
      f.material = fn.require<std::string>("material", "", "material name (see materials)");
      auto flat = fn.require<std::vector<double>>("vertices_m", "m", "vertices x1, y1, z1, x2, ... in the SRF");
      if (!fn.documenting() && (flat.size() < 9 || flat.size() % 3 != 0))
        fn.fail("vertices_m", "facet " + std::to_string(facets.size()) + " has " + std::to_string(flat.size()) +
                                  " numbers, expected 3 per vertex and at least 3 vertices");
      for (std::size_t k = 0; k + 2 < flat.size(); k += 3) f.vertices_srf_m.emplace_back(flat[k], flat[k + 1], flat[k + 2]);
      if (!fn.documenting()) f.optics = find_material(mats, fn, "material", f.material);
      fn.finish();
      facets.push_back(std::move(f));
    }
  }
  if (node.documenting() || node.has("mesh")) {
    auto mn = node.child_or_empty("mesh", "facets imported from an OBJ or STL file (in addition to facets)");
    auto file = mn.require<std::string>("file", "", "mesh file (.obj or .stl), relative to the shape file");
    auto material = mn.require<std::string>("material", "", "material of all imported facets");
    double scale = mn.get<double>("scale_m", 1.0, "m", "length of one file unit", config::positive);
    mn.finish();
    if (!node.documenting()) {
      const Optics& o = find_material(mats, mn, "material", material);
      std::filesystem::path p = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
      for (auto& poly : read_mesh(p, scale)) {
        Facet f;
        f.name = "mesh " + std::to_string(facets.size());
        f.material = material;
        f.vertices_srf_m = std::move(poly);
        f.optics = o;
        facets.push_back(std::move(f));
      }
    }
  }
  node.finish();
  if (node.documenting()) return {};
  if (facets.empty()) node.fail("facets", "the shape has neither facets nor a mesh");
  return Shape::make(name, std::move(facets), mass, closed, node.file(), c_d);
}

Shape load_shape(const std::filesystem::path& path) {
  auto node = config::Node::load_file(path.string());
  return read_shape(node, path.parent_path());
}

}  // namespace graceloop::geometry
