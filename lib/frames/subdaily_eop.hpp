// Sub-daily variations of the Earth orientation parameters that the daily IERS series do not
// contain (IERS Conventions 2010, sec. 5.5.1 eq. 5.11 and sec. 5.5.3):
//
//   (x_p, y_p) = (x, y)_IERS + (dx, dy)_ocean tides + (dx, dy)_libration
//   UT1        = UT1_IERS    + dUT1_ocean tides     + dUT1_libration
//
// - Ocean tides (diurnal and semidiurnal, Conventions sec. 8.2): the orthoweight model of
//   Ray, Steinberg, Chao and Cartwright (1994, Science 264, 830), i.e. 12 orthoweights per
//   quantity applied to the orthotide functions of the degree-2 tidal potential (Groves and
//   Reynolds 1975) built from its 71 dominant Cartwright-Tayler-Edden lines, evaluated at t
//   and t +- 2 days. This is the model of the Conventions' routine ORTHO_EOP (with CNMTX);
//   amplitudes up to ~0.6 mas in polar motion and ~0.1 ms in UT1.
// - Libration (Conventions sec. 5.5.1 and 5.5.3): the quasi-diurnal polar-motion terms of
//   Table 5.1a (as PMSDNUT2 applies them; the long-period terms of that table are part of the
//   IAU 2006/2000A nutation) and the semidiurnal UT1/LOD terms of Table 5.1b (UTLIBR).
//
// Arguments are TT: the libration terms use GMST + pi (the Conventions' routines' polynomial in
// TT centuries) and the Delaunay arguments (Conventions eq. 5.43, ERFA eraFal03 ...).
#pragma once

#include "time/time.hpp"

namespace graceloop::frames {

/// Ocean-tide part in the routine's units.
struct OceanTideEop {
  double dx_uas = 0;   ///< polar motion x [microarcseconds]
  double dy_uas = 0;   ///< polar motion y [microarcseconds]
  double dut1_us = 0;  ///< UT1 [microseconds]
};

/// Libration of polar motion (quasi-diurnal terms of Table 5.1a).
struct PolarMotionLibration {
  double dx_uas = 0;  ///< [microarcseconds]
  double dy_uas = 0;  ///< [microarcseconds]
};

/// Libration of UT1 and LOD (semidiurnal terms of Table 5.1b).
struct Ut1Libration {
  double dut1_us = 0;         ///< [microseconds]
  double dlod_us_per_day = 0; ///< [microseconds per day]
};

/// Ocean-tide variations at MJD (TT) `mjd_tt` (days); ORTHO_EOP's model.
OceanTideEop ocean_tide_eop(double mjd_tt);
/// Polar-motion libration at MJD (TT); PMSDNUT2's model.
PolarMotionLibration polar_motion_libration(double mjd_tt);
/// UT1 libration at MJD (TT); UTLIBR's model.
Ut1Libration ut1_libration(double mjd_tt);

/// The sum of the three, in SI units, to be added to the interpolated daily EOP.
struct SubdailyEop {
  double dxp_rad = 0;   ///< polar motion x [rad]
  double dyp_rad = 0;   ///< polar motion y [rad]
  double dut1_s = 0;    ///< UT1 [s]
};
SubdailyEop subdaily_eop(const time::TimeTT& tt);

}  // namespace graceloop::frames
