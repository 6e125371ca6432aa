// The rotation between the celestial (GCRF) and terrestrial (ITRF) frames, IAU 2006/2000A,
// CIO based (IERS Conventions 2010, ch. 5, eq. 5.1: r_GCRS = Q(t) R(t) W(t) r_ITRS), computed
// with ERFA (eraXy06, eraS06, eraC2ixys, eraEra00, eraSp00, eraPom00, eraC2tcio) from the EOP,
// and its time derivative: the Earth rotation rate (the rate of ERA, IERS Conventions 2010
// eq. 5.15, constants::earth_rotation_rate_rad_s scaled by 1 - LOD/86400) for the fast part, central
// differences over +-60 s for the slow precession-nutation and polar-motion parts.
//
// EarthOrientation evaluates it exactly at any instant, or, for the orbit integrator, from a
// table of the CIP coordinates X, Y and the CIO locator s at nodes (default every 3 h over
// the span) with 8-point Lagrange interpolation: the interpolation error is below 1e-12 rad
// (tested), and an evaluation costs microseconds instead of three evaluations of the series.
//
// The EOP it applies are the daily series plus, unless switched off, the sub-daily ocean-tide
// and libration terms of IERS Conventions 2010 eq. 5.11 (frames/subdaily_eop.hpp); the table
// holds those at 15-minute nodes (8-point Lagrange, interpolation error < 1e-9 microarcsecond).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "frames/eop.hpp"
#include "time/time.hpp"

namespace graceloop::frames {

/// Greenwich mean sidereal time [rad], IAU 2006 (Capitaine et al. 2005; ERFA eraGmst06), at
/// the instant whose UT1 is `mjd_ut1` and whose TT is `tt`: the equinox-based angle that
/// places a longitude in right ascension where only a sidereal angle is wanted (the density
/// command's --date); the rotation itself (EarthRotation) is CIO based.
double gmst_rad(double mjd_ut1, const time::TimeTT& tt);

/// GCRF -> ITRF at one instant.
struct EarthRotation {
  Eigen::Matrix3d R_itrf_gcrf;   ///< r_itrf = R_itrf_gcrf * r_gcrf (rotation, 1)
  Eigen::Matrix3d dR_itrf_gcrf;  ///< its time derivative (1/s): v_itrf = R v_gcrf + dR r_gcrf
  double era_rad = 0;            ///< Earth rotation angle (rad)
  double omega_rad_s = 0;        ///< Earth rotation rate about the CIP (rad/s)
  double xp_rad = 0, yp_rad = 0; ///< the polar motion the rotation applied (rad; the pole tides use it)

  Eigen::Vector3d to_gcrf(const Eigen::Vector3d& r_itrf) const { return R_itrf_gcrf.transpose() * r_itrf; }
  Eigen::Vector3d velocity_to_itrf(const Eigen::Vector3d& r_gcrf, const Eigen::Vector3d& v_gcrf) const {
    return R_itrf_gcrf * v_gcrf + dR_itrf_gcrf * r_gcrf;
  }
};

/// The rotation from explicit inputs (no EOP lookup): what the SOFA cookbook examples check.
EarthRotation earth_rotation(const time::TimeTT& tt, const time::TimeUT1& ut1, const EopValues& eop);

class EarthOrientation {
 public:
  /// `subdaily_eop`: add the sub-daily ocean-tide and libration terms to the daily EOP.
  explicit EarthOrientation(EopSeries eop, bool subdaily_eop = true);
  /// Tabulates X, Y, s (and the sub-daily EOP terms) from utc_start to utc_end (plus margins)
  /// at `node_step_s` (the sub-daily terms at 900 s).
  EarthOrientation(EopSeries eop, const time::TimeUTC& utc_start, const time::TimeUTC& utc_end,
                   bool subdaily_eop = true, double node_step_s = 10800.0);

  /// The rotation at a UTC instant (tabulated when the instant is inside the table, exact otherwise).
  EarthRotation at(const time::TimeUTC& utc) const;
  /// Exact evaluation of the full series, whatever the table.
  EarthRotation exact(const time::TimeUTC& utc) const;
  /// The EOP the rotation uses at a UTC instant: the daily series' interpolated values plus,
  /// when enabled, the sub-daily terms (with their rate in lod_s).
  EopValues eop_at(const time::TimeUTC& utc) const;
  const EopSeries& eop() const { return eop_; }
  bool subdaily_eop() const { return subdaily_; }

 private:
  /// Three quantities tabulated at equally spaced TT nodes, 8-point Lagrange interpolation.
  struct Table {
    time::TimeTT start;
    double step_s = 0;
    std::vector<std::array<double, 3>> nodes;
    std::optional<std::array<double, 3>> at(const time::TimeTT& tt) const;
  };
  /// Sub-daily (xp, yp, UT1) terms [rad, rad, s] at tt: tabulated when inside the table.
  std::array<double, 3> subdaily_terms(const time::TimeTT& tt) const;
  EopValues eop_at(const time::TimeUTC& utc, bool exact) const;
  EopValues eop_at_without_rate(const time::TimeUTC& utc, bool exact) const;  // lod_s: daily value only
  EopSeries eop_;
  bool subdaily_ = true;
  Table cip_;       // X, Y [rad] and s + XY/2 [rad]
  Table subdaily_table_;  // dxp, dyp [rad], dUT1 [s]
};

}  // namespace graceloop::frames
