#include "io/text.hpp"

#include <unistd.h>

#include <fstream>

#include "core/error.hpp"
#include "io/signal_cleanup.hpp"

namespace graceloop::io {

void write_text_file(const std::filesystem::path& path, const std::string& text, bool executable) {
  namespace fs = std::filesystem;
  // A name of this process: array tasks may write the same file at once.
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  const RemovedOnSignal removal(tmp);
  {
    std::ofstream out(tmp);
    if (!out) throw InputError({path.string()}, "cannot write this file (check the directory exists and is writable)");
    out << text;
    out.flush();
    if (!out) throw InputError({path.string()}, "writing failed (disk full?)");
  }
  if (executable)
    fs::permissions(tmp, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
  fs::rename(tmp, path);
}

}  // namespace graceloop::io
