// Low-degree gravity fields per arc (Wiese et al. 2011, J. Geophys. Res. 116, B11405:
// "Estimating low resolution gravity fields at short time intervals to reduce temporal
// aliasing errors"; Daras & Pail 2017, J. Geophys. Res. 122, 7343, for a double pair): the
// coefficients of degrees min..arc_field_degree estimated once per arc (a day with the default
// arc_length_s) beside the field of the whole span, which then holds the degrees above them
// only. A signal that varies within the span at the low degrees (tides, atmosphere, ocean,
// hydrology) is then followed arc by arc instead of aliasing into the span's field.
//
// In the adjustment they are arc parameters like the arc polynomial (gfr/noise_model.hpp,
// ArcWeighting): their design columns are those of the low degrees at the arc's epochs, they
// are eliminated arc by arc from the normal equations (Schur complement) and recovered from
// the residuals of the span's field by the arc's own least squares (the back-substitution
// y = D^-1 (B^T P l - B^T P A x), which is the fit of B to l - A x in the metric of P).
#pragma once

#include <Eigen/Core>

#include <cstddef>

#include "gfr/observations.hpp"
#include "gfr/orbit.hpp"
#include "gfr/parameters.hpp"

namespace graceloop::gfr {

/// The design columns of the per-arc fields of one pair: degrees min..max of `params` at the
/// pair's epochs (by the epoch's index in the orbit).
class ArcFieldDesign {
 public:
  ArcFieldDesign(GradientBasis basis, Parameters params, const PairOrbit& orbit)
      : basis_(std::move(basis)), params_(std::move(params)), orbit_(orbit) {}
  int columns() const { return params_.size(); }
  const Parameters& parameters() const { return params_; }
  /// Rows [first, first + count) (count x columns()). [m/s^2 per unit coefficient]
  Eigen::MatrixXd rows(std::size_t first, std::size_t count) const {
    return design_rows(basis_, params_, orbit_, first, count);
  }

 private:
  GradientBasis basis_;
  Parameters params_;
  const PairOrbit& orbit_;
};

}  // namespace graceloop::gfr
