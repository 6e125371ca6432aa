#include "geometry/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace graceloop::geometry {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// OBJ vertex reference "i", "i/t", "i//n" or "i/t/n": the 1-based (or negative) position index.
long obj_index(const std::string& token, const std::filesystem::path& path, int line) {
  std::string head = token.substr(0, token.find('/'));
  try {
    std::size_t used = 0;
    long i = std::stol(head, &used);
    if (used != head.size() || i == 0) throw std::invalid_argument(head);
    return i;
  } catch (const std::exception&) {
    throw InputError({path.string(), line}, "face vertex '" + token + "' is not a vertex index (1-based or negative)");
  }
}

/// Merges coincident vertices of STL triangles (exactly equal coordinates after scaling).
Eigen::Vector3d weld(std::map<std::tuple<double, double, double>, Eigen::Vector3d>& seen, const Eigen::Vector3d& p) {
  auto [it, inserted] = seen.emplace(std::make_tuple(p.x(), p.y(), p.z()), p);
  return it->second;
}

Polygons read_stl_binary(const std::string& bytes, const std::filesystem::path& path, double scale) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  Polygons out;
  std::map<std::tuple<double, double, double>, Eigen::Vector3d> seen;
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(t);
    std::vector<Eigen::Vector3d> tri;
    for (int v = 0; v < 3; ++v) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 + 12 * v, 12);  // after the 12-byte facet normal
      tri.push_back(weld(seen, Eigen::Vector3d(xyz[0], xyz[1], xyz[2]) * scale));
    }
    out.push_back(std::move(tri));
  }
  if (out.empty()) throw InputError({path.string()}, "binary STL file has no triangles");
  return out;
}

Polygons read_stl_ascii(const std::string& text, const std::filesystem::path& path, double scale) {
  std::istringstream in(text);
  std::string line;
  Polygons out;
  std::vector<Eigen::Vector3d> current;
  std::map<std::tuple<double, double, double>, Eigen::Vector3d> seen;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    word = lower(word);
    if (word == "vertex") {
      double x, y, z;
      if (!(ls >> x >> y >> z)) throw InputError({path.string(), number}, "'vertex' needs three numbers");
      current.push_back(weld(seen, Eigen::Vector3d(x, y, z) * scale));
    } else if (word == "endloop") {
      if (current.size() < 3) throw InputError({path.string(), number}, "a facet loop has fewer than 3 vertices");
      out.push_back(std::move(current));
      current.clear();
    }
  }
  if (out.empty()) throw InputError({path.string()}, "ASCII STL file has no facets ('facet ... vertex ... endloop')");
  return out;
}

}  // namespace

Polygons read_obj(const std::filesystem::path& path, double scale_m) {
  require_regular_input(path, "an OBJ mesh", input_limit::mesh);
  std::ifstream in(path);
  if (!in) throw InputError({path.string()}, "cannot open the OBJ mesh file");
  std::vector<Eigen::Vector3d> vertices;
  Polygons out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (word == "v") {
      double x, y, z;
      if (!(ls >> x >> y >> z)) throw InputError({path.string(), number}, "'v' needs three coordinates");
      vertices.emplace_back(x * scale_m, y * scale_m, z * scale_m);
    } else if (word == "f") {
      std::vector<Eigen::Vector3d> poly;
      std::string token;
      while (ls >> token) {
        long i = obj_index(token, path, number);
        long at = i > 0 ? i - 1 : static_cast<long>(vertices.size()) + i;
        if (at < 0 || at >= static_cast<long>(vertices.size()))
          throw InputError({path.string(), number}, "face refers to vertex " + std::to_string(i) + " but only " +
                                                        std::to_string(vertices.size()) + " are defined so far");
        poly.push_back(vertices[static_cast<std::size_t>(at)]);
      }
      if (poly.size() < 3) throw InputError({path.string(), number}, "a face needs at least 3 vertices");
      out.push_back(std::move(poly));
    }
  }
  if (out.empty()) throw InputError({path.string()}, "OBJ file has no faces ('f' records)");
  return out;
}

Polygons read_stl(const std::filesystem::path& path, double scale_m) {
  require_regular_input(path, "an STL mesh", input_limit::mesh);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string()}, "cannot open the STL mesh file");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() >= 84) {  // binary: 80-byte header, count, 50 bytes per triangle
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::size_t>(n)) return read_stl_binary(bytes, path, scale_m);
  }
  if (lower(bytes.substr(0, std::min<std::size_t>(bytes.size(), 256))).find("solid") != std::string::npos)
    return read_stl_ascii(bytes, path, scale_m);
  throw InputError({path.string()}, "neither a binary STL (84 + 50 n bytes) nor an ASCII STL ('solid ...')");
}

Polygons read_mesh(const std::filesystem::path& path, double scale_m) {
  auto ext = lower(path.extension().string());
  if (ext == ".obj") return read_obj(path, scale_m);
  if (ext == ".stl") return read_stl(path, scale_m);
  throw InputError({path.string()}, "unknown mesh format '" + ext + "' (expected .obj or .stl)");
}

}  // namespace graceloop::geometry
