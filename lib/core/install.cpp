#include "core/install.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <system_error>

#include "core/error.hpp"
#include "graceloop_version.hpp"

extern char** environ;

namespace graceloop {

std::filesystem::path executable_path() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : p;
}

std::optional<std::filesystem::path> installed_share_dir() {
  const auto exe = executable_path();
  if (exe.empty()) return std::nullopt;
  auto share = exe.parent_path().parent_path() / build::install_datadir / "graceloop";
  if (std::filesystem::is_directory(share / "tools")) return share;
  return std::nullopt;
}

std::filesystem::path share_dir() {
  if (auto s = installed_share_dir()) return *s;
  return build::source_dir;
}

std::string python_interpreter() {
  if (const char* env = std::getenv("GRACELOOP_PYTHON"); env && *env) return env;
  return build::python;
}

std::string tool_script(const std::string& name, const std::string& explicit_path) {
  if (!explicit_path.empty()) {
    if (!std::filesystem::exists(explicit_path)) throw InputError({explicit_path}, "script not found");
    return explicit_path;
  }
  const auto script = share_dir() / "tools" / name;
  if (!std::filesystem::exists(script))
    throw InputError({script.string()}, "script not found (an installed graceloop has it in <prefix>/share/graceloop/tools; "
                                        "give --script PATH)");
  return script.string();
}

int run_python(const std::string& script, const std::vector<std::string>& args) {
  const std::string python = python_interpreter();
  std::vector<std::string> all = {python, script};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
    throw Error("cannot start the Python interpreter '" + python + "' for " + script +
                " (install python3-matplotlib and python3-h5py, or set GRACELOOP_PYTHON)");
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace graceloop
