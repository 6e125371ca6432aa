// MPI for graceloop: the environment, communicators, and collective error handling.
//
// Every MPI call goes through GRACELOOP_MPI(call), which turns a failure into an MpiError
// carrying MPI_Error_string. `collective(comm, work)` runs work on every rank and, if any
// rank threw, makes every rank throw the same CollectiveError with the first failing rank's
// message, so a stage ends everywhere with one message instead of hanging. An exception that
// escapes to main on a multi-rank run aborts the whole job (MPI_Abort) after logging it.
#pragma once

#include <mpi.h>

#include <source_location>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace graceloop::parallel {

/// An MPI call that failed: the call, MPI_Error_string of its code, and where.
class MpiError : public Error {
 public:
  MpiError(const char* call, int code, SourceLocation loc);
  int code() const { return code_; }

 private:
  int code_;
};

/// An error raised on one rank and re-raised on all ranks of a communicator.
class CollectiveError : public Error {
 public:
  CollectiveError(int failing_rank, const std::string& message);
  int failing_rank() const { return rank_; }

 private:
  int rank_;
};

void check_mpi(int rc, const char* call, SourceLocation loc = SourceLocation::current());

/// Initialises MPI (thread level FUNNELED) for the life of the object and makes
/// MPI_COMM_WORLD return errors instead of aborting, so that they become MpiErrors.
class Environment {
 public:
  Environment(int& argc, char**& argv);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;
};

/// A communicator. Split results own their MPI_Comm and free it; world() does not.
class Comm {
 public:
  static Comm world();
  /// Wraps an existing communicator without owning it.
  static Comm borrow(MPI_Comm c);
  Comm(Comm&& o) noexcept;
  Comm& operator=(Comm&& o) noexcept;
  Comm(const Comm&) = delete;
  Comm& operator=(const Comm&) = delete;
  ~Comm();

  int rank() const { return rank_; }
  int size() const { return size_; }
  MPI_Comm raw() const { return comm_; }

  /// MPI_Comm_split: ranks with the same colour form a new communicator, ordered by key.
  Comm split(int color, int key) const;
  /// MPI_Comm_split_type(SHARED): the ranks of this communicator on this node, in rank order.
  Comm split_shared() const;
  void barrier() const;
  double sum(double v) const;
  double max(double v) const;
  long sum(long v) const;
  int min(int v) const;
  /// Broadcasts a string from `root` to every rank.
  std::string broadcast(const std::string& s, int root) const;
  /// Element-wise in-place sum over all ranks.
  void sum_in_place(std::vector<double>& v) const;

 private:
  Comm(MPI_Comm c, bool owned);
  MPI_Comm comm_ = MPI_COMM_NULL;
  bool owned_ = false;
  int rank_ = 0, size_ = 1;
};

/// Runs `work()` on every rank; if it throws on any rank, every rank throws a
/// CollectiveError with the message of the lowest failing rank. `work` must not itself
/// wait in a collective that a failing rank would skip.
template <class Work>
void collective(const Comm& comm, Work&& work);

/// The agreement step of collective(): every rank passes its own error message (empty if
/// none); throws CollectiveError on all ranks if any message is non-empty.
void agree(const Comm& comm, const std::string& my_error);

template <class Work>
void collective(const Comm& comm, Work&& work) {
  std::string error;
  try {
    work();
  } catch (const std::exception& e) {
    error = e.what();
    if (error.empty()) error = "unknown error";
  }
  agree(comm, error);
}

}  // namespace graceloop::parallel

#define GRACELOOP_MPI(call) ::graceloop::parallel::check_mpi((call), #call)
