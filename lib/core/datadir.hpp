// The data directory: where graceloop finds the gravity field, space weather, EOP and
// NRLMSISE-00 files that it reads at run time (they are never part of the repository).
//
// Resolution order (first that is set wins): the --data-dir option, the GRACELOOP_DATA
// environment variable, the config's data_dir key, <prefix>/share/graceloop/data of an
// installed graceloop (core/install.hpp) if that folder exists, then ../shared/data next to
// the source tree of the build (the development tree).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace graceloop {

class DataDir {
 public:
  /// Resolves the directory from the explicit option, the environment, the config value.
  static DataDir resolve(const std::optional<std::string>& option = std::nullopt,
                         const std::optional<std::string>& config_value = std::nullopt);

  /// The directory and how it was chosen ("--data-dir", "GRACELOOP_DATA", ...).
  const std::filesystem::path& root() const { return root_; }
  const std::string& origin() const { return origin_; }

  /// Path of a file relative to the root, e.g. "gravity/eigen-6s.gfc". Throws an InputError
  /// naming the file, where it looked and that tools/fetch-data gets it, if it is missing.
  std::filesystem::path file(const std::string& relative) const;

  /// Same path without the existence check (for optional files).
  std::filesystem::path path(const std::string& relative) const { return root_ / relative; }
  bool has(const std::string& relative) const;

 private:
  DataDir(std::filesystem::path root, std::string origin) : root_(std::move(root)), origin_(std::move(origin)) {}
  std::filesystem::path root_;
  std::string origin_;
};

/// Process-wide data directory chosen by the command line (set once by the app's main).
void set_default_data_dir(const DataDir& dir);
const DataDir& default_data_dir();

/// A data file named in a config: an absolute path as it is, else default_data_dir().file(f)
/// (InputError when it is missing there).
std::filesystem::path data_file(const std::string& f);

}  // namespace graceloop
