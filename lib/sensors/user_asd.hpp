// A noise term of the user's own: a one-sided amplitude spectral density given as a table of
// (frequency, ASD) points or as an expression of the frequency, beside the parametric budget
// terms (sgrs.hpp, lri.hpp). Read from an instrument file's section with exactly one of:
//   points: [[f_hz, asd], ...]   the table inline
//   file: asd.csv                 the table in a text file (relative to the instrument file):
//                                 two columns f [Hz] and ASD, separated by commas or blanks,
//                                 '#' comments and one optional header line of words
//   expression: "..."             an expression of f [Hz] (muParser syntax: + - * / ^, sqrt,
//                                 exp, log, log10, sin, ..., the constant _pi)
// A table needs at least two points, frequencies strictly increasing and > 0, ASDs > 0 and
// finite; between its points the ASD is interpolated linearly in log f and log ASD (so a
// power law between two points is reproduced exactly), outside them it is held at the end
// value (a noise series needs the table to cover its band: check_covers). An expression must
// be finite and >= 0 at 200 log-spaced frequencies from 1e-7 to 10 Hz when it is read.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"

namespace graceloop::sensors {

class UserAsd {
 public:
  /// Reads the term from `n` (its keys points | file | expression), the ASD in `unit`
  /// (e.g. "m/s^2/sqrt(Hz)"), `what` naming it in the documentation.
  static UserAsd read(const config::Node& n, const std::string& unit, const std::string& what);

  /// The ASD at f > 0 [unit/sqrt(Hz)]. An expression is evaluated under a lock (one parser).
  double at(double f_hz) const;
  /// The frequencies a table covers, [first, last] point [Hz]; an expression: (0, inf).
  double f_min_hz() const;
  double f_max_hz() const;
  /// "table of N points from F1 to F2 Hz" / "expression ...", for logs and messages.
  std::string describe() const;
  /// What the term depends on beyond the config's resolved text: a table file's name and
  /// SHA-256 of its contents (empty for inline points and expressions).
  const std::string& identity() const { return identity_; }

  /// Throws an InputError (at `where`) unless the term covers [f_lo, f_hi] [Hz]: a table that
  /// ends inside the band a noise series needs.
  void check_covers(double f_lo_hz, double f_hi_hz, const InputLocation& where, const std::string& name) const;

 private:
  struct Expression;
  std::vector<double> log_f_, log_asd_;        // a table
  std::shared_ptr<const Expression> expression_;  // or an expression
  std::string identity_, source_;
};

/// A named term of the user's own in an instrument's list (the SGRS components of kind
/// user_asd, the LRI's `terms`): name, source and its ASD.
struct UserTerm {
  std::string name;         ///< e.g. "requirement"
  std::string source;       ///< literature or "assumption: ..."
  bool assumption = false;  ///< true where no source gives the value
  UserAsd asd;
};

/// "\n# " + identity for each of `terms` whose table is a file (their identities in order).
std::string identity_lines(const std::vector<const UserAsd*>& terms);

/// Reads a user term's keys name, source, assumption and the ASD's (UserAsd::read).
UserTerm read_user_term(const config::Node& n, const std::string& unit, const std::string& what);

}  // namespace graceloop::sensors
