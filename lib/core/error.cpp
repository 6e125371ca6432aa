#include "core/error.hpp"

namespace graceloop {

std::string InputLocation::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!key.empty()) s += (s.empty() ? "" : ": ") + std::string("key '") + key + "'";
  return s.empty() ? std::string("<input>") : s;
}

InputError::InputError(const InputLocation& where, const std::string& problem)
    : Error(where.str() + ": " + problem), where_(where) {}

PreconditionError::PreconditionError(const char* check, const std::string& message,
                                     SourceLocation loc)
    : Error(std::string("precondition '") + check + "' failed in " + loc.function_name() + " (" +
            loc.file_name() + ":" + std::to_string(loc.line()) + "): " + message) {}

}  // namespace graceloop
