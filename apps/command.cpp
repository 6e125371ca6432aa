#include "command.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "core/install.hpp"
#include "graceloop_version.hpp"

extern char** environ;

namespace graceloop::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

Registration::Registration(std::string name, std::string help, Setup setup) {
  registry().push_back({std::move(name), std::move(help), std::move(setup)});
}

const std::vector<Command>& commands() { return registry(); }

std::array<double, 3> parse_triple(const std::string& text, const std::string& option) {
  std::array<double, 3> v{};
  std::stringstream ss(text);
  std::string part;
  int i = 0;
  while (std::getline(ss, part, ',')) {
    if (i >= 3) break;
    try {
      std::size_t used = 0;
      v[static_cast<std::size_t>(i)] = std::stod(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw InputError({"command line", 0, option}, "'" + text + "' is not three comma-separated numbers x,y,z");
    }
    ++i;
  }
  if (i != 3 || std::getline(ss, part, ','))
    throw InputError({"command line", 0, option}, "'" + text + "' is not three comma-separated numbers x,y,z");
  return v;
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

}  // namespace graceloop::app
