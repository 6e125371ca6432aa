#include "io/hdf5.hpp"


#include <fcntl.h>
#include <mpi.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numeric>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "io/content.hpp"
#include "io/layout.hpp"

namespace graceloop::io {

namespace {

/// The error of a failed HDF5 call on `file`; says so when the disk is full (ENOSPC, or less
/// than 16 MB left where the file is), which is the usual reason for a failing write, and
/// names a folder that cannot be written (read-only file system, no permission) or an
/// exceeded quota.
[[noreturn]] void fail_call(const std::string& what, const std::filesystem::path& file) {
  const int err = errno;
  std::string why;
  std::error_code ec;
  // Where the file really is (a link resolved, also one to a file not created yet): the disk
  // that has run full or cannot be written.
  auto real = std::filesystem::absolute(file, ec);
  if (std::filesystem::is_symlink(real, ec)) real = real.parent_path() / std::filesystem::read_symlink(real, ec);
  const auto dir = std::filesystem::weakly_canonical(real, ec).parent_path();
  const auto space = std::filesystem::space(dir, ec);
  if (!dir.empty() && ::access(dir.c_str(), W_OK) != 0)
    why = ": the folder " + dir.string() + " is not writable (" + std::strerror(errno) + ")";
  else if (err == ENOSPC || (!ec && space.available < (16u << 20)))
    why = ": the disk is full (" + std::to_string(ec ? 0 : space.available) + " bytes available on the file system of " +
          dir.string() + ")";
  else if (err == EDQUOT)
    why = std::string(": ") + std::strerror(err);
  throw Error("HDF5: " + what + " failed for " + file.string() + why);
}

/// Turns a negative HDF5 return into an exception naming the call and the file.
hid_t checked(hid_t id, const char* what, const std::filesystem::path& file) {
  if (id < 0) fail_call(what, file);
  return id;
}

void checked_status(herr_t st, const char* what, const std::filesystem::path& file) {
  if (st < 0) fail_call(what, file);
}

Handle link_creation_with_groups() {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

void close_id(hid_t id) {
  switch (H5Iget_type(id)) {
    case H5I_FILE: H5Fclose(id); break;
    case H5I_GROUP: H5Gclose(id); break;
    case H5I_DATASET: H5Dclose(id); break;
    case H5I_DATASPACE: H5Sclose(id); break;
    case H5I_DATATYPE: H5Tclose(id); break;
    case H5I_ATTR: H5Aclose(id); break;
    case H5I_GENPROP_LST: H5Pclose(id); break;
    default: break;
  }
}

void set_string_attribute(hid_t obj, const std::string& name, const std::string& value,
                          const std::filesystem::path& file) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::max<std::size_t>(1, value.size()));
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle attr(checked(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      "H5Acreate2", file));
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  checked_status(H5Awrite(attr.get(), type.get(), padded.data()), "H5Awrite", file);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    close();
    id_ = o.id_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::close() {
  if (id_ >= 0) close_id(id_);
  id_ = H5I_INVALID_HID;
}

// ---------------- Writer ----------------

Writer::Writer(std::filesystem::path path, const parallel::Comm* comm)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp"), tmp_removal_(tmp_), comm_(comm) {}

Writer::Writer(std::filesystem::path path, const Provenance& provenance) : Writer(std::move(path), nullptr) {
  open(provenance);
}

Writer::Writer(std::filesystem::path path, const Provenance& provenance, const parallel::Comm& comm)
    : Writer(std::move(path), &comm) {
  open(provenance);
}

void Writer::step(const std::function<void()>& work) const {
  if (comm_) parallel::collective(*comm_, work);
  else work();
}

void Writer::open(const Provenance& p) {
  step([&] {
    if (path_.has_parent_path() && writes_whole()) std::filesystem::create_directories(path_.parent_path());
  });
  step([&] {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
    if (comm_) H5Pset_fapl_mpio(fapl.get(), comm_->raw(), MPI_INFO_NULL);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = Handle(checked(H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "H5Fcreate", tmp_));
  });
  namespace E = layout::every_file;
  auto root = [this](const layout::Attribute& a, const std::string& value) { attribute(a.object, a.name, value); };
  root(E::graceloop_version, p.version);
  root(E::git_commit, p.git_commit);
  root(E::config_sha256, p.config_hash);
  root(E::config, p.config_yaml);
  root(E::created_utc, p.created_utc);
  root(E::stage, p.stage);
  root(E::complete, E::complete_no);
  // Which declared layout (io/layout.hpp) the file follows; an integer attribute.
  step([&] {
    Handle space(H5Screate(H5S_SCALAR));
    Handle attr(checked(H5Acreate2(file_.get(), layout::version_attribute, H5T_NATIVE_INT, space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT),
                        "H5Acreate2", tmp_));
    const int version = layout::version;
    checked_status(H5Awrite(attr.get(), H5T_NATIVE_INT, &version), "H5Awrite", tmp_);
  });
}

namespace {

/// Points this process's descriptors of `file` at an anonymous file in memory, so that
/// closing an HDF5 file that will be discarded writes nothing to its disk: the close flushes
/// the metadata cache, which fails on a full disk and then leaves the file open inside HDF5,
/// whose clean-up in MPI_Finalize crashes. Covers every driver (sec2's descriptor, MPI-IO's
/// on each rank), as it finds the descriptors by the file's inode.
void redirect_to_memory(const std::filesystem::path& file) {
  struct stat target {};
  if (::stat(file.c_str(), &target) != 0) return;
  const int memory = ::memfd_create("graceloop-discarded", MFD_CLOEXEC);
  if (memory < 0) return;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
    const int fd = std::atoi(entry.path().filename().c_str());
    struct stat st {};
    if (fd != memory && ::fstat(fd, &st) == 0 && st.st_dev == target.st_dev && st.st_ino == target.st_ino)
      ::dup2(memory, fd);
  }
  ::close(memory);
}

/// Allocates the disk blocks the file will need before its metadata is flushed: a flush that
/// meets a full disk half-way leaves the file impossible to close in HDF5 1.10 (a later close
/// fails, "slist already enabled?", and the clean-up in MPI_Finalize crashes on it), whereas
/// this fails cleanly and the file is then discarded. The blocks: the file as it is (holes
/// included) and room for everything in the metadata cache beyond its end (HDF5 trims the
/// file to its allocated size when it closes it).
void reserve_blocks(hid_t file, const std::filesystem::path& tmp) {
  std::size_t max_size = 0, min_clean = 0, cache_bytes = 0;
  int entries = 0;
  checked_status(H5Fget_mdc_size(file, &max_size, &min_clean, &cache_bytes, &entries), "H5Fget_mdc_size", tmp);
  struct stat st {};
  if (::stat(tmp.c_str(), &st) != 0) fail_call("stat (to reserve its blocks)", tmp);
  const off_t bytes = st.st_size + static_cast<off_t>(cache_bytes) + (off_t{64} << 10);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail_call("open (to reserve its blocks)", tmp);
  const int rc = ::posix_fallocate(fd, 0, bytes);
  ::close(fd);
  if (rc == 0 || rc == EOPNOTSUPP) return;  // EOPNOTSUPP: a file system without reservations
  errno = rc;
  fail_call("reserving " + std::to_string(bytes) + " bytes (posix_fallocate)", tmp);
}

}  // namespace

Writer::~Writer() {
  if (!committed_) discard();
}

void Writer::discard() {
  if (file_.get() >= 0) {
    redirect_to_memory(tmp_);
    file_.close();
  }
  if (writes_whole()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

Handle Writer::make_dataset(const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                            const std::string& units, const std::string& description) {
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Handle lcpl = link_creation_with_groups();
  Handle ds(checked(H5Dcreate2(file_.get(), name.c_str(), type, space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
                    ("H5Dcreate2 '" + name + "'").c_str(), tmp_));
  set_string_attribute(ds.get(), layout::every_file::units.name, units, tmp_);
  if (!description.empty()) set_string_attribute(ds.get(), layout::every_file::description.name, description, tmp_);
  return ds;
}

void Writer::write_whole(const std::string& name, hid_t type, const std::vector<hsize_t>& dims, std::size_t count,
                         const std::string& units, const std::string& description, const void* data) {
  hsize_t n = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  GRACELOOP_REQUIRE(n == count, "dataset '" + name + "' has " + std::to_string(count) + " values for a shape of " +
                                    std::to_string(n));
  // In a parallel file every rank takes part in the (independent) write; only rank 0 selects
  // data, so that only rank 0 can meet a full disk here: the step makes it every rank's error.
  step([&] {
    Handle ds = make_dataset(name, type, dims, units, description);
    if (n == 0 && !comm_) return;
    Handle fs(H5Dget_space(ds.get()));
    hsize_t mn = std::max<hsize_t>(n, 1);
    Handle ms(H5Screate_simple(1, &mn, nullptr));
    if (!writes_whole() || n == 0) {
      H5Sselect_none(fs.get());
      H5Sselect_none(ms.get());
    }
    checked_status(H5Dwrite(ds.get(), type, ms.get(), fs.get(), H5P_DEFAULT, data), "H5Dwrite", tmp_);
  });
}

void Writer::write(const std::string& name, const std::vector<double>& values, const std::vector<hsize_t>& dims,
                   const std::string& units, const std::string& description) {
  write_whole(name, H5T_NATIVE_DOUBLE, dims, values.size(), units, description, values.data());
}

void Writer::write(const std::string& name, const std::vector<double>& values, const std::string& units,
                   const std::string& description) {
  write(name, values, {values.size()}, units, description);
}

void Writer::write(const std::string& name, const Eigen::MatrixXd& m, const std::string& units,
                   const std::string& description) {
  std::vector<double> v(static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v[static_cast<std::size_t>(i * m.cols() + j)] = m(i, j);
  write(name, v, {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())}, units, description);
}

void Writer::write_int(const std::string& name, const std::vector<long>& values, const std::vector<hsize_t>& dims,
                       const std::string& units, const std::string& description) {
  write_whole(name, H5T_NATIVE_LONG, dims, values.size(), units, description, values.data());
}

void Writer::write_strings(const std::string& name, const std::vector<std::string>& values,
                           const std::string& description) {
  std::size_t width = 1;
  for (const auto& s : values) width = std::max(width, s.size() + 1);
  std::vector<char> buf(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::copy(values[i].begin(), values[i].end(), buf.begin() + i * width);
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), width);
  write_whole(name, type.get(), {values.size()}, values.size(), "", description, buf.data());
}

void Writer::group(const std::string& name) {
  step([&] {
    Handle lcpl = link_creation_with_groups();
    Handle g(checked(H5Gcreate2(file_.get(), name.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate2", tmp_));
  });
}

void Writer::attribute(const std::string& object, const std::string& name, const std::string& value) {
  step([&] {
    Handle obj(checked(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), ("H5Oopen '" + object + "'").c_str(), tmp_));
    set_string_attribute(obj.get(), name, value, tmp_);
  });
}

void Writer::attribute(const std::string& object, const std::string& name, double value) {
  step([&] {
    Handle obj(checked(H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), ("H5Oopen '" + object + "'").c_str(), tmp_));
    Handle space(H5Screate(H5S_SCALAR));
    if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
    Handle attr(checked(H5Acreate2(obj.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        "H5Acreate2", tmp_));
    checked_status(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), "H5Awrite", tmp_);
  });
}

void Writer::create(const std::string& name, const std::vector<hsize_t>& dims, const std::string& units,
                    const std::string& description) {
  step([&] { make_dataset(name, H5T_NATIVE_DOUBLE, dims, units, description); });
}

void Writer::write_slab(const std::string& name, const std::vector<hsize_t>& offset,
                        const std::vector<hsize_t>& count, const double* data) {
  const hsize_t n = std::accumulate(count.begin(), count.end(), hsize_t{1}, std::multiplies<>());
  Handle ds, fs, ms, dxpl;
  // Two steps: a slab that cannot be written (outside its dataset) is every rank's error
  // before the collective write, in which the other ranks would wait for it.
  step([&] {
    ds = Handle(checked(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), ("H5Dopen2 '" + name + "'").c_str(), tmp_));
    fs = Handle(H5Dget_space(ds.get()));
    if (n == 0) {
      H5Sselect_none(fs.get());
    } else {
      checked_status(H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, offset.data(), nullptr, count.data(), nullptr),
                     "H5Sselect_hyperslab", tmp_);
      GRACELOOP_REQUIRE(H5Sselect_valid(fs.get()) > 0, "a slab of " + std::to_string(n) + " values at row " +
                                                           std::to_string(offset.empty() ? 0 : offset[0]) +
                                                           " lies outside dataset '" + name + "' of " + tmp_.string());
    }
    const hsize_t mn = std::max<hsize_t>(n, 1);
    ms = Handle(H5Screate_simple(1, &mn, nullptr));
    if (n == 0) H5Sselect_none(ms.get());
    dxpl = Handle(H5Pcreate(H5P_DATASET_XFER));
    if (comm_) H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
  });
  step([&] {
    const double dummy = 0;
    checked_status(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), dxpl.get(), n ? data : &dummy),
                   "H5Dwrite (slab)", tmp_);
  });
}

void Writer::commit() {
  GRACELOOP_REQUIRE(!committed_, "the file " + path_.string() + " was already committed");
  // The blocks reserved, then flushed: a full disk fails the reservation, not the flush or
  // the close (which would leave the file open inside HDF5).
  step([&] {
    if (writes_whole()) reserve_blocks(file_.get(), tmp_);
  });
  step([&] { checked_status(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "H5Fflush", tmp_); });
  step([&] { checked_status(H5Fclose(file_.release()), "H5Fclose", tmp_); });
  step([&] {
    if (writes_whole()) seal();
  });
  tmp_removal_.release();
  committed_ = true;
}

void Writer::seal() {
  // Serially, with everything every rank wrote in it; an error leaves file_ open for discard().
  file_ = Handle(checked(H5Fopen(tmp_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "H5Fopen", tmp_));
  set_string_attribute(file_.get(), layout::content_attribute, content_sha256(file_.get(), tmp_), tmp_);
  set_string_attribute(file_.get(), layout::every_file::complete.name, layout::every_file::complete_yes, tmp_);
  reserve_blocks(file_.get(), tmp_);
  checked_status(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "H5Fflush", tmp_);
  checked_status(H5Fclose(file_.release()), "H5Fclose", tmp_);
  std::filesystem::rename(tmp_, path_);
}

// ---------------- Reader ----------------

Reader::Reader(std::filesystem::path path) : path_(std::move(path)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  require_regular_input(path_, "an HDF5 file", input_limit::hdf5);
  hid_t f = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError({path_.string()}, "not a readable HDF5 file");
  file_ = Handle(f);
}

void Reader::fail(const std::string& what) const { throw InputError({path_.string()}, what); }

void Reader::require_finite(const std::string& name, const std::vector<double>& values, const std::vector<hsize_t>& dims,
                            hsize_t first_row) const {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isfinite(values[i])) continue;
    const std::size_t cols = dims.size() < 2 ? 1 : static_cast<std::size_t>(values.size() / std::max<hsize_t>(dims[0], 1));
    const std::string where = dims.size() < 2 ? "index " + std::to_string(first_row + i)
                                              : "row " + std::to_string(first_row + i / cols) + ", column " + std::to_string(i % cols);
    throw InputError({path_.string(), 0, name}, "dataset '" + name + "' has a non-finite value (" + std::to_string(values[i]) +
                                                    ") at " + where + ": inputs must be finite numbers");
  }
}

void Reader::require_complete() const {
  const layout::Attribute& complete = layout::every_file::complete;
  const std::string name = complete.name;
  if (!has_attribute(complete.object, name))
    throw InputError({path_.string(), 0, name}, "root attribute '" + name + "' missing: not a finished graceloop output");
  const std::string c = attribute(complete.object, name);
  if (c != layout::every_file::complete_yes)
    throw InputError({path_.string(), 0, name}, "root attribute " + name + " = '" + c +
                                                         "': the file is not finished (left by a crash?); run its stage again");
  const char* key = layout::content_attribute;
  if (!has_attribute("/", key))
    throw InputError({path_.string(), 0, key}, std::string("root attribute '") + key +
                                                   "' missing: written without a content checksum (by a graceloop before "
                                                   "they were recorded), so its content cannot be verified; run its stage again");
  const std::string recorded = attribute("/", key), actual = content_sha256(file_.get(), path_);
  if (recorded != actual)
    throw InputError({path_.string(), 0, key}, "content checksum does not match: the file was changed after it was written "
                                               "(recorded " + recorded.substr(0, 12) + "..., content " + actual.substr(0, 12) +
                                                   "...); run its stage again");
}

bool Reader::has(const std::string& name) const {
  // Check each link along the path, as H5Lexists requires.
  std::string partial;
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    std::size_t next = name.find('/', pos + 1);
    partial = name.substr(0, next);
    if (!partial.empty() && partial != "/" && H5Lexists(file_.get(), partial.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

std::vector<hsize_t> Reader::dims(const std::string& name) const {
  if (!has(name)) fail("dataset '" + name + "' not found");
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  Handle space(H5Dget_space(ds.get()));
  int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), d.data(), nullptr);
  return d;
}

Dataset Reader::read(const std::string& name) const {
  Dataset out;
  out.dims = dims(name);
  hsize_t n = std::accumulate(out.dims.begin(), out.dims.end(), hsize_t{1}, std::multiplies<>());
  out.values.resize(n);
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  if (n > 0 && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) < 0)
    fail("cannot read dataset '" + name + "' as numbers");
  require_finite(name, out.values, out.dims);
  const char* units = layout::every_file::units.name;
  if (has_attribute(name, units)) out.units = attribute(name, units);
  return out;
}

std::vector<long> Reader::read_int(const std::string& name) const {
  auto d = dims(name);
  hsize_t n = std::accumulate(d.begin(), d.end(), hsize_t{1}, std::multiplies<>());
  std::vector<long> v(n);
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  if (n > 0 && H5Dread(ds.get(), H5T_NATIVE_LONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("cannot read dataset '" + name + "' as integers");
  return v;
}

std::vector<std::string> Reader::read_strings(const std::string& name) const {
  auto d = dims(name);
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  Handle type(H5Dget_type(ds.get()));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail("dataset '" + name + "' is not a fixed-length string list");
  std::size_t width = H5Tget_size(type.get());
  std::size_t n = d.empty() ? 1 : d[0];
  std::vector<char> buf(width * n);
  if (n > 0 && H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
    fail("cannot read dataset '" + name + "'");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    const char* s = buf.data() + i * width;
    out.emplace_back(s, strnlen(s, width));
  }
  return out;
}

bool Reader::has_attribute(const std::string& object, const std::string& name) const {
  if (object != "/" && !has(object)) return false;
  return H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string Reader::attribute(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) fail("attribute '" + name + "' of '" + object + "' not found");
  Handle attr(H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  Handle type(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING) fail("attribute '" + name + "' of '" + object + "' is not a string");
  // One byte more than the file's size: a null-padded string that fills its size (as h5py
  // writes fixed-length strings) keeps its last character in the null-terminated copy.
  const std::size_t size = H5Tget_size(type.get()) + 1;
  std::string s(size, '\0');
  Handle mem(H5Tcopy(H5T_C_S1));
  H5Tset_size(mem.get(), size);
  if (H5Aread(attr.get(), mem.get(), s.data()) < 0) fail("cannot read attribute '" + name + "'");
  s.resize(strnlen(s.data(), size));
  return s;
}

double Reader::attribute_number(const std::string& object, const std::string& name) const {
  if (!has_attribute(object, name)) fail("attribute '" + name + "' of '" + object + "' not found");
  Handle attr(H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  double v = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) fail("attribute '" + name + "' is not a number");
  return v;
}

std::vector<double> Reader::read_slab(const std::string& name, const std::vector<hsize_t>& offset,
                                      const std::vector<hsize_t>& count) const {
  dims(name);
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT));
  Handle fs(H5Dget_space(ds.get()));
  hsize_t n = std::accumulate(count.begin(), count.end(), hsize_t{1}, std::multiplies<>());
  std::vector<double> v(n);
  if (n == 0) return v;
  if (H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, offset.data(), nullptr, count.data(), nullptr) < 0)
    fail("slab outside dataset '" + name + "'");
  Handle ms(H5Screate_simple(1, &n, nullptr));
  if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, v.data()) < 0)
    fail("cannot read a slab of '" + name + "'");
  require_finite(name, v, count, offset.empty() ? 0 : offset[0]);
  return v;
}

Provenance Reader::provenance() const {
  namespace E = layout::every_file;
  auto get = [&](const layout::Attribute& a) { return has_attribute(a.object, a.name) ? attribute(a.object, a.name) : std::string(); };
  return {get(E::stage), get(E::config), get(E::config_sha256), get(E::graceloop_version), get(E::git_commit),
          get(E::created_utc)};
}

bool is_complete_output(const std::filesystem::path& path, const std::string& hash) {
  if (!std::filesystem::is_regular_file(path)) return false;
  try {
    Reader r(path);
    // A file of another layout version has other dataset names: written anew, never misread.
    const layout::Attribute& config = layout::every_file::config_sha256;
    if (r.attribute(config.object, config.name) != hash || !r.has_attribute("/", layout::version_attribute) ||
        r.attribute_number("/", layout::version_attribute) != layout::version)
      return false;
    r.require_complete();  // last: it reads the whole file
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool is_complete_output(const std::filesystem::path& path, const std::string& hash, const parallel::Comm& comm) {
  const long complete = comm.rank() == 0 && is_complete_output(path, hash) ? 1 : 0;
  return comm.sum(complete) > 0;
}

}  // namespace graceloop::io
