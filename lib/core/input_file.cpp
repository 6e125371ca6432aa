#include "core/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace graceloop {

namespace {

/// What a file that is not regular is, for the message.
std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe: reading it blocks until a writer comes)";
  if (S_ISCHR(mode)) return "a character device (such as /dev/zero: reading it may never end)";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

void require_regular_input(const std::filesystem::path& path, const std::string& what, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError({path.string()}, "not found: cannot open " + what);
    throw InputError({path.string()}, "cannot read " + what + ": " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    throw InputError({path.string()}, "is " + kind_of(st.st_mode) + ", expected " + what + " as a regular file");
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes)
    throw InputError({path.string()}, "is " + std::to_string(size) + " bytes; at most " + std::to_string(max_bytes) +
                                          " bytes are accepted for " + what + " (docs/faults.md)");
}

}  // namespace graceloop
