// Truth and background: what the gfr stage's background models get wrong, along the orbit.
//
// The observations hold the truth: the gravitation the orbit stage integrated, rebuilt here
// from the orbit file's resolved config (forces.gravity with its time-variable terms, and the
// corrections of its coefficients, the tides: dynamics/gravitation.hpp). The recovery reduces
// them by its background (the section gfr.background): the same models, except where that
// section says otherwise. What differs reaches the observations as
//   b(t) = e_AB . (grad dV(r_B) - grad dV(r_A)),   dV the potential of
//   dC(t) = [C_field(t) + sum_k dC_k(t)]_truth - [C_field(t) + sum_k dC_k(t)]_background,
// e_AB and r Earth-fixed, grad dV by the recovery's own basis (gravity::BasisGradient) and
// contracted in extended precision as the observations are (gfr/observations.hpp). b is
// added to the reduced observations, so what the background lacks or gets wrong aliases into
// the solution, whose true errors stay those against the reference (the static field plus its
// mean time-variable part over the span, gfr::reference_for_orbit).
//
// Left equal in truth and background: the static field (the recovery estimates it), the third
// bodies and relativity (ephemerides and theory are far better than the instruments); the
// non-gravitational forces are the accelerometer's (its noise is the noise stage's). With
// nothing in gfr.background the background is the truth: b is not computed, and the
// observations are today's to the bit; a background equal to the truth by its sections gives
// b = 0 exactly (the same numbers subtracted).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "dynamics/force_term.hpp"
#include "gfr/orbit.hpp"
#include "parallel/mpi.hpp"

namespace graceloop::background {

/// The section gfr.background.
struct Settings {
  /// The central field's time-variable terms in the background: "modelled" (the truth's own:
  /// nothing aliases) or "mean" (their mean over the span, the reference's: the variation
  /// within the span aliases, as the hydrology of a month does).
  std::string time_variable = "modelled";
  /// The correction kinds the background models its own way, in registry order: name and
  /// builder (empty: the background lacks the correction). Kinds not listed are the truth's.
  std::vector<std::pair<std::string, dynamics::CorrectionBuilder>> replaced;
  /// Whether the background is the truth (nothing to compute).
  bool is_truth() const { return time_variable == "modelled" && replaced.empty(); }
  /// One line: how the background differs from the truth.
  std::string summary() const;
  /// A short name of what aliases: "none" for the truth, else the replaced kinds and "his"
  /// for the time-variable field held at its mean (EIGEN-6S's trend and seasons stand for the
  /// hydrology, ice and solid Earth signal), joined by "_": e.g. "ocean_tides_his".
  std::string label() const;
  /// Reads the section: time_variable, and for each correction kind an optional section of
  /// its own (the keys of forces.<kind>, with their defaults).
  static Settings read(const config::Node& section);
};

/// b per epoch of the orbit [m/s^2], the same on every rank (the epochs shared out over comm).
/// InputError naming the orbit file when it lacks the orbit stage's resolved config.
std::vector<double> mismatch(const Settings& settings, const gfr::PairOrbit& orbit, const parallel::Comm& comm);

}  // namespace graceloop::background
