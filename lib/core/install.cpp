#include "core/install.hpp"

#include <cstdlib>
#include <system_error>

#include "graceloop_version.hpp"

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

}  // namespace graceloop
