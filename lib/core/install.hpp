// Where graceloop finds what it ships besides the executable: the report scripts, the
// default configs and jobs, and the Python interpreter that runs the scripts.
//
// An installed prefix (`cmake --install BUILD --prefix P`) holds P/bin/graceloop and
// P/share/graceloop/{tools,configs,jobs}; the executable finds that folder from its own
// location (/proc/self/exe), so a prefix can be moved. A build tree, which has no such
// folder beside it, uses the source tree it was built from. The interpreter is
// GRACELOOP_PYTHON from the environment, else the one chosen when the build was configured
// (CMake cache variable GRACELOOP_PYTHON: the first python3 with h5py and matplotlib).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace graceloop {

/// The running executable's path (empty when the system does not say).
std::filesystem::path executable_path();

/// <prefix>/share/graceloop when the executable runs from an installed prefix.
std::optional<std::filesystem::path> installed_share_dir();

/// The folder that holds tools/, configs/ and jobs/: the installed share folder, else the
/// source tree of the build.
std::filesystem::path share_dir();

/// The Python interpreter for the report scripts.
std::string python_interpreter();

/// A script of graceloop's tools/ (share_dir()/tools/NAME), or `explicit_path` when given;
/// InputError naming the path when it is absent.
std::string tool_script(const std::string& name, const std::string& explicit_path);

/// Runs python_interpreter() with `script` and `args` and waits for it; returns its exit code
/// (1 when it did not exit normally). Error when the interpreter cannot be started.
int run_python(const std::string& script, const std::vector<std::string>& args);

}  // namespace graceloop
