#include "core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace graceloop {

void setup_logging(const std::string& level, int rank, int size) {
  auto logger = spdlog::stderr_color_mt("graceloop");
  if (size > 1)
    logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [rank " + std::to_string(rank) + "] [%^%l%$] %v");
  else
    logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%^%l%$] %v");
  logger->set_level(spdlog::level::from_str(level));
  spdlog::set_default_logger(logger);
}

Progress::Progress(std::string what, double total, double log_interval_s)
    : what_(std::move(what)), total_(total), interval_(log_interval_s),
      terminal_(isatty(fileno(stderr)) && std::getenv("SLURM_JOB_ID") == nullptr),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
  if (!finished_ && terminal_ && reported_) std::fprintf(stderr, "\r\033[K");
}

double Progress::elapsed_s() const {
  return seconds_since(start_);
}

void Progress::update(double done) {
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_).count();
  const double first_s = 5.0;  // the first plain line comes early, then one per interval
  if (since < (terminal_ ? 0.5 : reported_ ? interval_ : std::min(interval_, first_s))) return;
  last_ = now;
  reported_ = true;
  double el = elapsed_s();
  double frac = total_ > 0 ? done / total_ : 1.0;
  double eta = frac > 0 ? el * (1 - frac) / frac : 0.0;
  if (terminal_) {
    std::fprintf(stderr, "\r%s: %5.1f%%  elapsed %.0f s  remaining ~%.0f s   ", what_.c_str(), 100 * frac, el, eta);
    std::fflush(stderr);
  } else {
    spdlog::info("{}: {:.1f}% done, elapsed {:.0f} s, remaining ~{:.0f} s", what_, 100 * frac, el, eta);
  }
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  spdlog::info("{}: done in {:.1f} s", what_, elapsed_s());
}

}  // namespace graceloop
