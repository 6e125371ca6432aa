// Logging and progress for long work.
//
// Log lines go to stderr through spdlog, prefixed with the MPI rank when there are several.
// Progress shows a live line (fraction, elapsed, estimate) on a terminal, and plain periodic
// log lines otherwise (under Slurm or with output redirected), the first after 5 s at most, so
// that long work says early how long it will take.
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <string>

namespace graceloop {

/// Seconds of the steady clock since `start` (the one elapsed-time helper of every stage and
/// timing record).
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Sets up the default logger: level ("info", "debug", ...), rank prefix when size > 1.
void setup_logging(const std::string& level, int rank, int size);

/// Reports progress of one piece of work of known total size.
class Progress {
 public:
  /// `what` names the work ("orbit standard"); `total` in the caller's units (e.g. seconds).
  Progress(std::string what, double total, double log_interval_s = 60.0);
  /// Clears an unfinished terminal line (work that ended by an error or a stop), so that what
  /// is printed next starts on a clean line; prints no "done".
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Reports that `done` units out of `total` are complete (cheap to call often).
  void update(double done);
  /// Final line with the elapsed time.
  void finish();
  double elapsed_s() const;

 private:
  std::string what_;
  double total_;
  double interval_;
  bool terminal_;
  bool finished_ = false, reported_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace graceloop
