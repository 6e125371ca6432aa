// The atmosphere probe of `graceloop density`: the checks of a point's inputs, NRLMSISE-00's
// output as JSON in SI units, and the batch format (one point per line, the results as the
// model's reference outputs are listed: "He O N2 O2 Ar rho H N anomO Tinf Talt").
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "atmosphere/nrlmsise00.hpp"
#include "core/error.hpp"

namespace graceloop::atmosphere {

/// InputError at `where` unless: iyd is YYYYDDD (or YYDDD) with day 1..366, sec 0..86400 s,
/// altitude >= 0 km, latitude -90..90 deg, local solar time 0..24 h, F10.7 values > 0 sfu,
/// Ap 0..400.
void check_point(const InputLocation& where, double iyd, double sec, double alt, double lat, double lst, double f107a,
                 double f107, double ap);

/// gtd7's output `a` (and gtd7d's mass density from `d`) with the units of each value [SI].
nlohmann::json nrlmsise_json(const Nrlmsise00Output& a, const Nrlmsise00Output& d);

/// Evaluates gtd7 at each point of the batch file and prints one line of results per point to
/// stdout (%.17g). A line holds 9 numbers "iyd sec alt_km glat_deg glon_deg lst_h f107a f107
/// ap" (daily Ap; switch 9 of `sw`) or 16 "... f107 ap1 .. ap7 sw9" (the 7 Ap values and switch
/// 9 of this line); a '|' ends a line's inputs, '#' starts a comment line. InputError naming
/// the file and line for a malformed one.
void print_batch(const std::string& file, const Nrlmsise00& model, const Nrlmsise00Switches& sw);

}  // namespace graceloop::atmosphere
