#include "parallel/mpi.hpp"
#include "core/log.hpp"

#include <chrono>
#include <cstdlib>
#include <limits>
#include <thread>

namespace graceloop::parallel {

namespace {
std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  if (MPI_Error_string(code, text, &len) != MPI_SUCCESS) return "MPI error code " + std::to_string(code);
  return std::string(text, len);
}
}  // namespace

MpiError::MpiError(const char* call, int code, SourceLocation loc)
    : Error(std::string(call) + " failed: " + mpi_error_text(code) + " (" + loc.file_name() + ":" +
            std::to_string(loc.line()) + ")"),
      code_(code) {}

CollectiveError::CollectiveError(int failing_rank, const std::string& message)
    : Error(message), rank_(failing_rank) {}

void check_mpi(int rc, const char* call, SourceLocation loc) {
  if (rc != MPI_SUCCESS) throw MpiError(call, rc, loc);
}

Environment::Environment(int& argc, char**& argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
}

Environment::~Environment() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

Comm::Comm(MPI_Comm c, bool owned) : comm_(c), owned_(owned) {
  GRACELOOP_MPI(MPI_Comm_rank(comm_, &rank_));
  GRACELOOP_MPI(MPI_Comm_size(comm_, &size_));
}

Comm Comm::world() { return Comm(MPI_COMM_WORLD, false); }
Comm Comm::borrow(MPI_Comm c) { return Comm(c, false); }

Comm::Comm(Comm&& o) noexcept : comm_(o.comm_), owned_(o.owned_), rank_(o.rank_), size_(o.size_) {
  o.comm_ = MPI_COMM_NULL;
  o.owned_ = false;
}

Comm& Comm::operator=(Comm&& o) noexcept {
  if (this != &o) {
    if (owned_ && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
    comm_ = o.comm_;
    owned_ = o.owned_;
    rank_ = o.rank_;
    size_ = o.size_;
    o.comm_ = MPI_COMM_NULL;
    o.owned_ = false;
  }
  return *this;
}

Comm::~Comm() {
  if (owned_ && comm_ != MPI_COMM_NULL) MPI_Comm_free(&comm_);
}

Comm Comm::split(int color, int key) const {
  MPI_Comm out;
  GRACELOOP_MPI(MPI_Comm_split(comm_, color, key, &out));
  MPI_Comm_set_errhandler(out, MPI_ERRORS_RETURN);
  return Comm(out, true);
}

Comm Comm::split_shared() const {
  MPI_Comm out;
  GRACELOOP_MPI(MPI_Comm_split_type(comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &out));
  MPI_Comm_set_errhandler(out, MPI_ERRORS_RETURN);
  return Comm(out, true);
}

namespace {

/// Limit of an idle wait [s] from $GRACELOOP_WAIT_TIMEOUT_S; 0 (unset): no limit.
double wait_timeout_s() {
  const char* text = std::getenv("GRACELOOP_WAIT_TIMEOUT_S");
  if (!text || !*text) return 0.0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  return end && *end == '\0' && v > 0 ? v : 0.0;
}

/// Completes a non-blocking collective while sleeping between tests (from 0.1 ms up to
/// 20 ms), so that ranks that wait for a slow or stopped peer take no CPU; past the limit
/// of $GRACELOOP_WAIT_TIMEOUT_S it throws (main then aborts the job).
void idle_wait(MPI_Request& request, const char* what) {
  const double limit_s = wait_timeout_s();
  const auto start = std::chrono::steady_clock::now();
  auto pause = std::chrono::microseconds(100);
  for (;;) {
    int done = 0;
    GRACELOOP_MPI(MPI_Test(&request, &done, MPI_STATUS_IGNORE));
    if (done) return;
    const double waited = seconds_since(start);
    if (limit_s > 0 && waited > limit_s)
      throw Error(std::string("waited ") + std::to_string(waited) + " s in " + what +
                  " for the other ranks (GRACELOOP_WAIT_TIMEOUT_S): a rank has stopped or hangs");
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(20000));
  }
}

}  // namespace

void Comm::barrier() const {
  MPI_Request request;
  GRACELOOP_MPI(MPI_Ibarrier(comm_, &request));
  idle_wait(request, "a barrier");
}

namespace {
template <class T>
T allreduce(MPI_Comm comm, T v, MPI_Datatype type, MPI_Op op) {
  T out{};
  GRACELOOP_MPI(MPI_Allreduce(&v, &out, 1, type, op, comm));
  return out;
}
}  // namespace

double Comm::sum(double v) const { return allreduce(comm_, v, MPI_DOUBLE, MPI_SUM); }
double Comm::max(double v) const { return allreduce(comm_, v, MPI_DOUBLE, MPI_MAX); }
long Comm::sum(long v) const { return allreduce(comm_, v, MPI_LONG, MPI_SUM); }
int Comm::min(int v) const { return allreduce(comm_, v, MPI_INT, MPI_MIN); }

std::string Comm::broadcast(const std::string& s, int root) const {
  long n = static_cast<long>(s.size());
  GRACELOOP_MPI(MPI_Bcast(&n, 1, MPI_LONG, root, comm_));
  std::string out = rank_ == root ? s : std::string(static_cast<std::size_t>(n), '\0');
  if (n > 0) GRACELOOP_MPI(MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, root, comm_));
  return out;
}

void Comm::sum_in_place(std::vector<double>& v) const {
  GRACELOOP_MPI(MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm_));
}

void agree(const Comm& comm, const std::string& my_error) {
  int mine = my_error.empty() ? std::numeric_limits<int>::max() : comm.rank();
  int first = 0;
  MPI_Request request;
  GRACELOOP_MPI(MPI_Iallreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm.raw(), &request));
  idle_wait(request, "the error agreement of a collective step");
  if (first == std::numeric_limits<int>::max()) return;
  std::string message = comm.broadcast(my_error, first);
  throw CollectiveError(first, comm.size() > 1 ? "rank " + std::to_string(first) + ": " + message : message);
}

}  // namespace graceloop::parallel
