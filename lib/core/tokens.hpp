// Numbers in the text files graceloop reads (gravity fields, tide models): a whitespace-split
// token read whole as a double (Fortran 'D' exponents accepted, a leading '+' too) or an int,
// or an InputError that names the place, the token and what was expected.
#pragma once

#include <string>
#include <vector>

#include "core/error.hpp"

namespace graceloop {

/// The whitespace-separated tokens of a line.
std::vector<std::string> split_tokens(const std::string& line);
/// `token` as a finite double; InputError at `where` otherwise ("expected " + what).
double parse_number(const std::string& token, const InputLocation& where, const std::string& what);
/// `token` as an int; InputError at `where` otherwise.
int parse_integer(const std::string& token, const InputLocation& where, const std::string& what);

}  // namespace graceloop
