#include "io/content.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <vector>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"

namespace graceloop::io {

namespace {

/// Values per read of a large dataset (16 MB of doubles).
constexpr hsize_t values_per_read = hsize_t{1} << 21;

/// The checksum's reading of one file: errors name the file.
class Hasher {
 public:
  Hasher(hid_t file, const std::filesystem::path& name) : file_(file), name_(name) { sha_.update("graceloop content sha256 v1\n"); }

  std::string run() {
    std::vector<std::string> paths{"/"};
    need(H5Lvisit(file_, H5_INDEX_NAME, H5_ITER_INC, &Hasher::collect, &paths) >= 0, "H5Lvisit");
    std::sort(paths.begin(), paths.end());
    for (const std::string& p : paths) object(p);
    return sha_.hex();
  }

 private:
  /// Every hard link's path ("/" and its name); soft and external links name no content of this file.
  static herr_t collect(hid_t, const char* name, const H5L_info_t* info, void* data) {
    if (info->type == H5L_TYPE_HARD) static_cast<std::vector<std::string>*>(data)->push_back("/" + std::string(name));
    return 0;
  }

  static herr_t attribute_name(hid_t, const char* name, const H5A_info_t*, void* data) {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  }

  void need(bool ok, const std::string& what) const {
    if (!ok) throw InputError({name_.string()}, "cannot read the file to compute its content checksum (HDF5 " + what + " failed)");
  }

  /// The type word (f8, i4, s, raw2, ...) and the type values are read as.
  struct Kind {
    std::string word;
    Handle memory;
  };
  Kind kind_of(hid_t type) const {
    const std::size_t size = H5Tget_size(type);
    switch (H5Tget_class(type)) {
      case H5T_FLOAT: return {"f" + std::to_string(size), Handle(H5Tcopy(H5T_IEEE_F64LE))};
      case H5T_INTEGER:
        if (H5Tget_sign(type) == H5T_SGN_NONE) return {"u" + std::to_string(size), Handle(H5Tcopy(H5T_STD_U64LE))};
        return {"i" + std::to_string(size), Handle(H5Tcopy(H5T_STD_I64LE))};
      case H5T_STRING: {
        // The file's string type (its character set), fixed ones one byte longer and
        // null-terminated: a null-padded string that fills its size keeps its last character.
        Handle memory(H5Tcopy(type));
        if (H5Tis_variable_str(type) <= 0) {
          H5Tset_size(memory.get(), size + 1);
          H5Tset_strpad(memory.get(), H5T_STR_NULLTERM);
        }
        return {"s", std::move(memory)};
      }
      default: return {"raw" + std::to_string(size), Handle(H5Tget_native_type(type, H5T_DIR_ASCEND))};
    }
  }

  /// "null", "scalar" or the dimensions joined by "x"; the dimensions in `dims`.
  std::string extent(hid_t space, std::vector<hsize_t>& dims) const {
    const H5S_class_t c = H5Sget_simple_extent_type(space);
    if (c == H5S_NULL) return "null";
    if (c == H5S_SCALAR) return "scalar";
    const int rank = H5Sget_simple_extent_ndims(space);
    need(rank >= 0, "H5Sget_simple_extent_ndims");
    dims.resize(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    std::string out;
    for (hsize_t d : dims) out += (out.empty() ? "" : "x") + std::to_string(d);
    return out;
  }

  /// Values read with kind.memory: strings as LENGTH:BYTES, everything else as it was read.
  void values(const Kind& kind, const char* data, std::size_t count) {
    if (kind.word != "s") {
      sha_.update(data, count * H5Tget_size(kind.memory.get()));
      return;
    }
    const bool variable = variable_string(kind);
    const std::size_t width = element_size(kind);
    for (std::size_t i = 0; i < count; ++i) {
      const char* s = variable ? *reinterpret_cast<char* const*>(data + i * width) : data + i * width;
      const std::size_t n = !s ? 0 : variable ? std::strlen(s) : strnlen(s, width);
      sha_.update(std::to_string(n) + ":");
      sha_.update(s, n);
    }
  }

  static bool variable_string(const Kind& kind) { return kind.word == "s" && H5Tis_variable_str(kind.memory.get()) > 0; }
  static std::size_t element_size(const Kind& kind) {
    return variable_string(kind) ? sizeof(char*) : H5Tget_size(kind.memory.get());
  }

  void object(const std::string& path) {
    Handle obj(H5Oopen(file_, path.c_str(), H5P_DEFAULT));
    need(obj.get() >= 0, "H5Oopen '" + path + "'");
    if (H5Iget_type(obj.get()) == H5I_DATASET) dataset(obj.get(), path);
    else sha_.update("group " + path + "\n");
    std::vector<std::string> names;
    hsize_t at = 0;
    need(H5Aiterate2(obj.get(), H5_INDEX_NAME, H5_ITER_INC, &at, &Hasher::attribute_name, &names) >= 0, "H5Aiterate2 '" + path + "'");
    std::sort(names.begin(), names.end());
    for (const std::string& n : names)
      if (path != "/" || (n != layout::every_file::complete.name && n != layout::content_attribute)) attribute(obj.get(), path, n);
  }

  void dataset(hid_t ds, const std::string& path) {
    Handle type(H5Dget_type(ds)), space(H5Dget_space(ds));
    need(type.get() >= 0 && space.get() >= 0, "H5Dget_type '" + path + "'");
    const Kind kind = kind_of(type.get());
    std::vector<hsize_t> dims;
    const std::string ext = extent(space.get(), dims);
    sha_.update("dataset " + path + "\n" + kind.word + " " + ext + "\n");
    if (ext == "null") return;
    const hsize_t total = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
    if (total == 0) return;
    // Whole rows at a time, so that a large dataset (a normal matrix) needs little memory.
    const hsize_t rows = dims.empty() ? 1 : dims[0];
    const hsize_t step = std::max<hsize_t>(1, values_per_read / (total / rows));
    for (hsize_t first = 0; first < rows; first += step) rows_of(ds, space.get(), dims, kind, first, std::min(step, rows - first));
  }

  /// Hashes rows [first, first + n) of a dataset (all of a scalar one).
  void rows_of(hid_t ds, hid_t space, const std::vector<hsize_t>& dims, const Kind& kind, hsize_t first, hsize_t n) {
    Handle file_space(H5Scopy(space));
    hsize_t count = 1;
    if (!dims.empty()) {
      std::vector<hsize_t> start(dims.size(), 0), block(dims);
      start[0] = first;
      block[0] = n;
      need(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, block.data(), nullptr) >= 0,
           "H5Sselect_hyperslab");
      count = std::accumulate(block.begin(), block.end(), hsize_t{1}, std::multiplies<>());
    }
    std::vector<char> buf(count * element_size(kind));
    Handle memory_space(H5Screate_simple(1, &count, nullptr));
    need(H5Dread(ds, kind.memory.get(), memory_space.get(), file_space.get(), H5P_DEFAULT, buf.data()) >= 0, "H5Dread");
    values(kind, buf.data(), count);
    if (variable_string(kind)) H5Dvlen_reclaim(kind.memory.get(), memory_space.get(), H5P_DEFAULT, buf.data());
  }

  void attribute(hid_t obj, const std::string& path, const std::string& name) {
    Handle attr(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
    need(attr.get() >= 0, "H5Aopen '" + path + "' " + name);
    Handle type(H5Aget_type(attr.get())), space(H5Aget_space(attr.get()));
    const Kind kind = kind_of(type.get());
    std::vector<hsize_t> dims;
    const std::string ext = extent(space.get(), dims);
    sha_.update("attribute " + name + "\n" + kind.word + " " + ext + "\n");
    if (ext == "null") return;
    const std::size_t count = std::accumulate(dims.begin(), dims.end(), std::size_t{1}, std::multiplies<>());
    if (count == 0) return;
    std::vector<char> buf(count * element_size(kind));
    need(H5Aread(attr.get(), kind.memory.get(), buf.data()) >= 0, "H5Aread '" + path + "' " + name);
    values(kind, buf.data(), count);
    if (variable_string(kind)) H5Dvlen_reclaim(kind.memory.get(), space.get(), H5P_DEFAULT, buf.data());
  }

  hid_t file_;
  const std::filesystem::path& name_;
  Sha256 sha_;
};

}  // namespace

std::string content_sha256(hid_t file, const std::filesystem::path& name) { return Hasher(file, name).run(); }

}  // namespace graceloop::io
