// Numbers in text files (see tokens.hpp).
#include "core/tokens.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace graceloop {

std::vector<std::string> split_tokens(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

double parse_number(const std::string& token, const InputLocation& where, const std::string& what) {
  std::string t = token;
  for (char& ch : t)
    if (ch == 'D' || ch == 'd') ch = 'e';  // Fortran exponents
  double v = 0;
  const char* first = t.data();
  if (!t.empty() && t[0] == '+') ++first;
  auto [p, ec] = std::from_chars(first, t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size()) throw InputError(where, "'" + token + "' is not a number; expected " + what);
  if (!std::isfinite(v)) throw InputError(where, "'" + token + "' is not finite; expected " + what);
  return v;
}

int parse_integer(const std::string& token, const InputLocation& where, const std::string& what) {
  int v = 0;
  auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec != std::errc() || p != token.data() + token.size()) throw InputError(where, "'" + token + "' is not an integer; expected " + what);
  return v;
}

}  // namespace graceloop
