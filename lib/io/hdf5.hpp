// HDF5 files of graceloop: every dataset carries a `units` attribute, every file its
// provenance (root attributes graceloop_version, git_commit, config_sha256, config,
// created_utc, stage), and a file is written under "<path>.tmp" and renamed to its final
// name only by commit(), so that a crash never leaves a half-written file under the real name.
// commit() records the content checksum (io/content.hpp) and `complete = yes`; a reader of a
// stage's output checks both (Reader::require_complete), so that a file changed afterwards is
// refused instead of used.
//
// Writer works serially or, given a communicator, as a parallel (MPI-IO) file: then every
// call is collective; whole datasets are written by rank 0, distributed ones by slabs. In a
// parallel file every call ends with an agreement of all ranks (parallel::collective): an
// error on one rank (a full disk under rank 0's write, a slab outside its dataset) is thrown
// on every rank with that rank's message before any rank goes on to the next collective
// HDF5 call, so that all ranks unwind together and the destructor's collective close runs on
// all of them. A caller must not abandon a parallel Writer on some ranks only.
#pragma once

#include <hdf5.h>

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/provenance.hpp"
#include "io/signal_cleanup.hpp"
#include "parallel/mpi.hpp"

namespace graceloop::io {

/// Owns an HDF5 identifier and closes it with the right H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close(); }
  hid_t get() const { return id_; }
  void close();
  /// The identifier, no longer owned (the caller closes it).
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

/// A dataset read back: values in row-major order and the shape.
struct Dataset {
  std::vector<double> values;
  std::vector<hsize_t> dims;
  std::string units;
  std::size_t rows() const { return dims.empty() ? 1 : dims[0]; }
  std::size_t cols() const { return dims.size() < 2 ? 1 : dims[1]; }
};

class Writer {
 public:
  /// Serial file.
  Writer(std::filesystem::path path, const Provenance& provenance);
  /// Parallel file over comm (collective).
  Writer(std::filesystem::path path, const Provenance& provenance, const parallel::Comm& comm);
  /// Without commit(): closes and removes the temporary file, without writing to it (so also
  /// on a full disk, where closing it normally would fail and leave it open inside HDF5).
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// A dataset of doubles with shape dims (row-major); groups in the name are created.
  void write(const std::string& name, const std::vector<double>& values, const std::vector<hsize_t>& dims,
             const std::string& units, const std::string& description = "");
  /// A vector as a 1-D dataset.
  void write(const std::string& name, const std::vector<double>& values, const std::string& units,
             const std::string& description = "");
  /// A matrix as a 2-D dataset (rows x cols).
  void write(const std::string& name, const Eigen::MatrixXd& m, const std::string& units,
             const std::string& description = "");
  void write_int(const std::string& name, const std::vector<long>& values, const std::vector<hsize_t>& dims,
                 const std::string& units, const std::string& description = "");
  void write_strings(const std::string& name, const std::vector<std::string>& values,
                     const std::string& description = "");
  /// A string or number attribute on an object ("/" for the file, or a dataset/group name).
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, double value);
  void group(const std::string& name);

  /// A distributed dataset: create it (collective), then each rank writes its slabs.
  void create(const std::string& name, const std::vector<hsize_t>& dims, const std::string& units,
              const std::string& description = "");
  /// Writes a row-major block of shape `count` at `offset` (collective in parallel files:
  /// every rank calls it, possibly with an empty count).
  void write_slab(const std::string& name, const std::vector<hsize_t>& offset, const std::vector<hsize_t>& count,
                  const double* data);

  /// Closes the file (collective); then rank 0 reopens it, records its content checksum and
  /// `complete = yes`, and renames it to its final name.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  /// The members only; the public constructors delegate to it, so that the destructor also
  /// cleans up when open() throws half-way.
  Writer(std::filesystem::path path, const parallel::Comm* comm);
  void open(const Provenance& provenance);
  /// Runs `work`; in a parallel file every rank runs it and then all agree on its success
  /// (parallel::collective: a CollectiveError on every rank when it threw on any).
  void step(const std::function<void()>& work) const;
  /// Closes the open file without writing to it and removes the temporary file.
  void discard();
  /// commit()'s serial part (rank 0): the closed file reopened, sealed, closed and renamed.
  void seal();
  Handle make_dataset(const std::string& name, hid_t type, const std::vector<hsize_t>& dims,
                      const std::string& units, const std::string& description);
  void write_whole(const std::string& name, hid_t type, const std::vector<hsize_t>& dims, std::size_t count,
                   const std::string& units, const std::string& description, const void* data);
  bool writes_whole() const { return !comm_ || comm_->rank() == 0; }

  std::filesystem::path path_, tmp_;
  RemovedOnSignal tmp_removal_;  ///< the temporary file is removed if SIGTERM or SIGINT ends the process
  const parallel::Comm* comm_ = nullptr;
  Handle file_;
  bool committed_ = false;
};

class Reader {
 public:
  explicit Reader(std::filesystem::path path);
  /// InputError unless the file's root attribute `complete` is "yes" (written by commit()) and
  /// its content checksum (layout::content_attribute) equals its content's: an input must be
  /// a finished output, not a file left by a crash or copied half-way, nor changed afterwards
  /// (a file without a checksum, written by an older graceloop, is refused too).
  void require_complete() const;
  bool has(const std::string& name) const;
  /// The dataset's values; an InputError naming dataset and index when one is NaN or infinite.
  Dataset read(const std::string& name) const;
  std::vector<long> read_int(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;
  std::string attribute(const std::string& object, const std::string& name) const;
  double attribute_number(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;
  /// Reads a row-major block of a 2-D dataset.
  std::vector<double> read_slab(const std::string& name, const std::vector<hsize_t>& offset,
                                const std::vector<hsize_t>& count) const;
  std::vector<hsize_t> dims(const std::string& name) const;
  Provenance provenance() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  /// InputError naming the dataset and index of the first NaN or infinity.
  void require_finite(const std::string& name, const std::vector<double>& values, const std::vector<hsize_t>& dims,
                      hsize_t first_row = 0) const;
  std::filesystem::path path_;
  Handle file_;
};

/// True when `path` is a complete graceloop output (Reader::require_complete: its content
/// unchanged) of the current layout version whose config hash equals `hash` (used to skip a
/// stage whose output already exists).
bool is_complete_output(const std::filesystem::path& path, const std::string& hash);
/// The same, decided by rank 0 of `comm` for every rank (collective), so that all ranks skip
/// or run a parallel stage together.
bool is_complete_output(const std::filesystem::path& path, const std::string& hash, const parallel::Comm& comm);

}  // namespace graceloop::io
