#include "core/datadir.hpp"

#include <cstdlib>
#include <mutex>

#include "core/error.hpp"
#include "core/install.hpp"
#include "graceloop_version.hpp"

namespace graceloop {

DataDir DataDir::resolve(const std::optional<std::string>& option,
                         const std::optional<std::string>& config_value) {
  if (option && !option->empty()) return DataDir(*option, "--data-dir");
  if (const char* env = std::getenv("GRACELOOP_DATA"); env && *env) return DataDir(env, "GRACELOOP_DATA");
  if (config_value && !config_value->empty()) return DataDir(*config_value, "config data_dir");
  if (auto share = installed_share_dir(); share && std::filesystem::is_directory(*share / "data"))
    return DataDir(*share / "data", "default (<prefix>/share/graceloop/data of the installation)");
  return DataDir(std::filesystem::path(build::source_dir) / ".." / "shared" / "data",
                 "default (../shared/data beside the source tree)");
}

bool DataDir::has(const std::string& relative) const { return std::filesystem::is_regular_file(root_ / relative); }

std::filesystem::path DataDir::file(const std::string& relative) const {
  auto p = root_ / relative;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec))  // a file of the wrong kind is named by its reader
    throw InputError({p.string()}, "data file '" + relative + "' not found in the data directory " +
                                       root_.string() + " (chosen by " + origin_ +
                                       "); tools/fetch-data downloads it, or set --data-dir / GRACELOOP_DATA");
  return p;
}

namespace {
std::mutex g_mutex;
std::optional<DataDir> g_dir;
}  // namespace

void set_default_data_dir(const DataDir& dir) {
  std::lock_guard lock(g_mutex);
  g_dir = dir;
}

const DataDir& default_data_dir() {
  std::lock_guard lock(g_mutex);
  if (!g_dir) g_dir = DataDir::resolve();
  return *g_dir;
}

std::filesystem::path data_file(const std::string& f) {
  std::filesystem::path p(f);
  return p.is_absolute() ? p : default_data_dir().file(f);
}

}  // namespace graceloop
