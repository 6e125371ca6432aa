#include "io/guard.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "core/error.hpp"

namespace graceloop::io {

namespace fs = std::filesystem;

namespace {

/// The deepest existing ancestor of `p` (p itself when it exists).
fs::path existing_ancestor(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  std::error_code ec;
  while (!a.empty() && !fs::exists(a, ec) && a.has_parent_path() && a.parent_path() != a) a = a.parent_path();
  return a;
}

void check_components(const fs::path& path, const std::string& option) {
  if (path.string().size() >= 4000)
    throw InputError({path.string().substr(0, 60) + "...", 0, option},
                     "path is " + std::to_string(path.string().size()) + " characters, expected < 4000 (PATH_MAX 4096)");
  for (const auto& part : path)
    if (part.string().size() > max_output_name)
      throw InputError({path.string(), 0, option},
                       "the name '" + part.string().substr(0, 40) + "...' is " + std::to_string(part.string().size()) +
                           " characters; at most " + std::to_string(max_output_name) +
                           " are accepted (room for the .tmp/.ckpt/.lock files next to it)");
}

void check_parent(const fs::path& path, const std::string& option) {
  const fs::path parent = fs::absolute(path).lexically_normal().parent_path();
  const fs::path base = existing_ancestor(parent);
  std::error_code ec;
  if (!fs::is_directory(base, ec))
    throw InputError({path.string(), 0, option}, "cannot create the folder " + parent.string() + ": " + base.string() +
                                                     " is not a directory");
  if (::access(base.c_str(), W_OK | X_OK) != 0)
    throw InputError({path.string(), 0, option}, "the folder " + base.string() + " is not writable (" +
                                                     std::strerror(errno) + ")");
}

}  // namespace

void check_output_file(const fs::path& path, const std::string& option) {
  if (path.empty()) throw InputError({"command line", 0, option}, "empty output path");
  check_components(path, option);
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError({path.string(), 0, option}, "is an existing directory; expected the name of a file to write");
  if (path.filename().empty() || path.filename() == "." || path.filename() == "..")
    throw InputError({path.string(), 0, option}, "names a directory; expected the name of a file to write");
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError({path.string(), 0, option}, "exists and is not a regular file");
  check_parent(path, option);
}

void check_output_directory(const fs::path& path, const std::string& option) {
  if (path.empty()) throw InputError({"command line", 0, option}, "empty output directory");
  check_components(path, option);
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec))
      throw InputError({path.string(), 0, option}, "exists and is not a directory");
    if (::access(path.c_str(), W_OK | X_OK) != 0)
      throw InputError({path.string(), 0, option}, "the directory is not writable (" + std::string(std::strerror(errno)) + ")");
    return;
  }
  check_parent(path, option);
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string bytes_text(double bytes) {
  char buf[64];
  const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000 && u < 5) {
    bytes /= 1000;
    ++u;
  }
  std::snprintf(buf, sizeof buf, "%.2f %s", bytes, unit[u]);
  return buf;
}

void require_free_space(const fs::path& path, double bytes, const std::string& what) {
  std::error_code ec;
  const fs::path base = existing_ancestor(fs::absolute(path).parent_path());
  const fs::space_info s = fs::space(base, ec);
  if (ec) return;  // unknown: nothing to compare with
  const double need = bytes * 1.05 + 1e6;
  if (static_cast<double>(s.available) < need)
    throw InputError({path.string()}, what + " needs about " + bytes_text(need) + ", but the file system of " +
                                          base.string() + " has " + bytes_text(static_cast<double>(s.available)) +
                                          " available (disk full?)");
}

Lock::Lock(const fs::path& file, const std::string& purpose) : file_(file) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError({file.string()}, std::string("cannot create the lock file: ") + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char buf[512] = {0};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("another process");
      while (!holder.empty() && holder.back() == '\n') holder.pop_back();
      throw InputError({file.string()}, "in use by " + holder +
                                            ": two runs must not write the same outputs (wait for it to end, or use another output)");
    }
    // The holder before us may have removed the file between our open and flock: retry on
    // the file that is there now.
    struct stat a {}, b {};
    if (::fstat(fd, &a) != 0 || ::stat(file.c_str(), &b) != 0 || a.st_ino != b.st_ino || a.st_dev != b.st_dev) {
      ::close(fd);
      continue;
    }
    removal_ = RemovedOnSignal(file);
    char host[256] = {0};
    ::gethostname(host, sizeof host - 1);
    const std::time_t now = std::time(nullptr);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    const std::string text = "pid " + std::to_string(::getpid()) + " on host " + host + " since " + when + " (" + purpose + ")\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      removal_.release();
      ::close(fd);
      throw InputError({file.string()}, std::string("cannot write the lock file: ") + std::strerror(errno));
    }
    fd_ = fd;
    return;
  }
  throw InputError({file.string()}, "cannot take the lock: the lock file keeps being replaced");
}

Lock::Lock(Lock&& o) noexcept : file_(std::move(o.file_)), fd_(o.fd_), removal_(std::move(o.removal_)) { o.fd_ = -1; }

Lock& Lock::operator=(Lock&& o) noexcept {
  if (this != &o) {
    release();
    file_ = std::move(o.file_);
    fd_ = o.fd_;
    removal_ = std::move(o.removal_);
    o.fd_ = -1;
  }
  return *this;
}

Lock::~Lock() { release(); }

void Lock::release() {
  if (fd_ < 0) return;
  removal_.release();  // first: a signal from here on must not remove another holder's new lock file
  ::unlink(file_.c_str());  // still holding the lock: nobody else can hold this file now
  ::close(fd_);
  fd_ = -1;
}

namespace {

/// Whether two paths name one file: by inode when both exist (links), else by their
/// normalised absolute form.
bool same_place(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

}  // namespace

void check_outputs(const std::vector<Output>& outputs, const std::vector<fs::path>& inputs, const std::string& option) {
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const Output& out = outputs[k];
    if (out.folder) check_output_directory(out.path, option);
    else check_output_file(out.path, option);
    for (const fs::path& in : inputs) {
      if (in.empty()) continue;
      if (same_place(out.path, in))
        throw InputError({out.path.string(), 0, option}, "is also an input of this command (" + in.string() +
                                                             "): writing it would replace what is being read; "
                                                             "choose another output");
    }
    for (std::size_t j = 0; j < k; ++j)
      if (same_place(out.path, outputs[j].path))
        throw InputError({out.path.string(), 0, option}, "is written twice by this command (also as " +
                                                             outputs[j].path.string() +
                                                             "): the second result would replace the first");
  }
}

OutputClaim::OutputClaim(const std::vector<Output>& outputs, const std::vector<fs::path>& inputs,
                         const std::string& option, const std::string& purpose) {
  check_outputs(outputs, inputs, option);
  for (const Output& out : outputs) {
    const fs::path folder = out.folder ? out.path : fs::absolute(out.path).parent_path();
    fs::create_directories(folder);
    locks_.emplace_back(out.folder ? folder / ".lock" : fs::path(out.path.string() + ".lock"), purpose);
  }
}

}  // namespace graceloop::io
