// Errors of graceloop: what went wrong, where, and what was expected.
//
// InputError    bad user input (a file, a line or a key, the bad value, what was expected).
// Precondition  a broken precondition inside the program (the check, function and file);
//               raise it with GRACELOOP_REQUIRE(cond, message).
// Numerical failures (a matrix not positive definite, an integrator that gave up) are not
// exceptions but statuses returned by the function that met them.
#pragma once

#include <source_location>
#include <stdexcept>
#include <string>
#include <version>

namespace graceloop {

#if defined(__cpp_lib_source_location)
/// Where a check sits in the source.
using SourceLocation = std::source_location;
#else
/// Where a check sits in the source, for compilers whose standard library lacks
/// std::source_location (clang 14 with libstdc++ 12: the fuzzing build, tests/fuzz).
class SourceLocation {
 public:
  static constexpr SourceLocation current(const char* file = __builtin_FILE(), unsigned line = __builtin_LINE(),
                                          const char* function = __builtin_FUNCTION()) noexcept {
    SourceLocation l;
    l.file_ = file;
    l.line_ = line;
    l.function_ = function;
    return l;
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr const char* function_name() const noexcept { return function_; }
  constexpr unsigned line() const noexcept { return line_; }

 private:
  const char* file_ = "";
  unsigned line_ = 0;
  const char* function_ = "";
};
#endif

/// Base of all graceloop exceptions.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a bad input sits: a file, optionally a line (1-based) and a key path.
struct InputLocation {
  InputLocation(std::string file_ = "", int line_ = 0, std::string key_ = "")
      : file(std::move(file_)), line(line_), key(std::move(key_)) {}
  std::string file;  ///< path as the user gave it
  int line = 0;      ///< 1-based; 0 when unknown
  std::string key;   ///< e.g. "orbit.span_days"; empty when not a config key
  std::string str() const;
};

/// Bad user input: names the place, the bad value and what was expected.
class InputError : public Error {
 public:
  InputError(const InputLocation& where, const std::string& problem);
  const InputLocation& where() const { return where_; }

 private:
  InputLocation where_;
};

/// A broken precondition: a bug in the caller, not bad input.
class PreconditionError : public Error {
 public:
  PreconditionError(const char* check, const std::string& message, SourceLocation loc);
};

}  // namespace graceloop

#define GRACELOOP_REQUIRE(cond, message)                                                       \
  do {                                                                                          \
    if (!(cond)) throw ::graceloop::PreconditionError(#cond, (message), ::graceloop::SourceLocation::current()); \
  } while (0)
