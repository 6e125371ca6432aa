#include "command.hpp"

#include <filesystem>
#include <sstream>

#include "core/error.hpp"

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

}  // namespace graceloop::app
