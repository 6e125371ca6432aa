// Sub-daily EOP variations (see subdaily_eop.hpp).
#include "frames/subdaily_eop.hpp"

#include <erfa.h>
#include <erfam.h>

#include <array>
#include <cmath>
#include <complex>

namespace graceloop::frames {

namespace {

constexpr double two_pi = 2.0 * ERFA_DPI;

// ---------------------------------------------------------------------------------------------
// Ocean tides: orthoweights (Ray et al. 1994), as tabulated in the IERS Conventions 2010
// software ORTHO_EOP (chapter 8). Order of the 12 functions: for m = 1 then m = 2, the
// orthotides k = 0, 1, 2, each as (cosine-type, sine-type) pair.
// ---------------------------------------------------------------------------------------------
constexpr std::array<double, 12> orthoweights_x_uas = {-6.77832, -14.86323, 0.47884, -1.45303, 0.16406, 0.42030,
                                                       0.09398,  25.73054,  -4.77974, 0.28080, 1.94539, -0.73089};
constexpr std::array<double, 12> orthoweights_y_uas = {14.86283, -6.77846, 1.45234, 0.47888, -0.42056, 0.16469,
                                                       15.30276, -4.30615, 0.07564, 2.28321, -0.45717, -1.62010};
constexpr std::array<double, 12> orthoweights_ut1_us = {-1.76335, 1.03364, -0.27553, 0.34569, -0.12343, -0.10146,
                                                        -0.47119, 1.28997,  -0.19336, 0.02724, 0.08955,  0.04726};

/// Orthotide weight factors (Groves and Reynolds 1975) for the lag of 2 days, per order m = 1, 2
/// (the six numbers of CNMTX's SP array).
constexpr double orthotide_factors[2][6] = {{0.0298, 0.1408, 0.0805, 0.6002, 0.3025, 0.1517},
                                            {0.0200, 0.0905, 0.0638, 0.3476, 0.1645, 0.0923}};

/// One line of the degree-2 tidal potential (Cartwright-Tayler-Edden amplitudes as in CNMTX):
/// order m, amplitude (CNMTX units), phase at 1960-01-01 12h (rad), frequency (rad/day).
struct TidalLine {
  int m;
  double amplitude, phase_rad, frequency_rad_day;
};

// The 71 lines of CNMTX (IERS Conventions 2010, chapter 8 software), Doodson numbers in comments.
constexpr TidalLine tidal_lines[] = {
    {1, -1.94, 9.0899831, 5.18688050},     // 117.655
    {1, -1.25, 8.8234208, 5.38346657},     // 125.745
    {1, -6.64, 12.1189598, 5.38439079},    // 125.755
    {1, -1.51, 1.4425700, 5.41398343},     // 127.545
    {1, -8.02, 4.7381090, 5.41490765},     // 127.555
    {1, -9.47, 4.4715466, 5.61149372},     // 135.645
    {1, -50.20, 7.7670857, 5.61241794},    // 135.655
    {1, -1.80, -2.9093042, 5.64201057},    // 137.445
    {1, -9.54, 0.3862349, 5.64293479},     // 137.455
    {1, 1.52, -3.1758666, 5.83859664},     // 145.535
    {1, -49.45, 0.1196725, 5.83952086},    // 145.545
    {1, -262.21, 3.4152116, 5.84044508},   // 145.555
    {1, 1.70, 12.8946194, 5.84433381},     // 145.755
    {1, 3.43, 5.5137686, 5.87485066},      // 147.555
    {1, 1.94, 6.4441883, 6.03795537},      // 153.655
    {1, 1.37, -4.2322016, 6.06754801},     // 155.445
    {1, 7.41, -0.9366625, 6.06847223},     // 155.455
    {1, 20.62, 8.5427453, 6.07236095},     // 155.655
    {1, 4.14, 11.8382843, 6.07328517},     // 155.665
    {1, 3.94, 1.1618945, 6.10287781},      // 157.455
    {1, -7.14, 5.9693878, 6.24878055},     // 162.556
    {1, 1.37, -1.2032249, 6.26505830},     // 163.545
    {1, -122.03, 2.0923141, 6.26598252},   // 163.555
    {1, 1.02, -1.7847596, 6.28318449},     // 164.554
    {1, 2.89, 8.0679449, 6.28318613},      // 164.556
    {1, -7.30, 0.8953321, 6.29946388},     // 165.545
    {1, 368.78, 4.1908712, 6.30038810},    // 165.555
    {1, 50.01, 7.4864102, 6.30131232},     // 165.565
    {1, -1.08, 10.7819493, 6.30223654},    // 165.575
    {1, 2.93, 0.3137975, 6.31759007},      // 166.554
    {1, 5.25, 6.2894282, 6.33479368},      // 167.555
    {1, 3.95, 7.2198478, 6.49789839},      // 173.655
    {1, 20.62, -0.1610030, 6.52841524},    // 175.455
    {1, 4.09, 3.1345361, 6.52933946},      // 175.465
    {1, 3.42, 2.8679737, 6.72592553},      // 183.555
    {1, 1.69, -4.5128771, 6.75644239},     // 185.355
    {1, 11.29, 4.9665307, 6.76033111},     // 185.555
    {1, 7.23, 8.2620698, 6.76125533},      // 185.565
    {1, 1.51, 11.5576089, 6.76217955},     // 185.575
    {1, 2.16, 0.6146566, 6.98835826},      // 195.455
    {1, 1.38, 3.9101957, 6.98928248},      // 195.465
    {2, 1.80, 20.6617051, 11.45675174},    // 225.855
    {2, 4.67, 13.2808543, 11.48726860},    // 227.655
    {2, 16.01, 16.3098310, 11.68477889},   // 235.755
    {2, 19.32, 8.9289802, 11.71529575},    // 237.555
    {2, 1.30, 5.0519065, 11.73249771},     // 238.554
    {2, -1.02, 15.8350306, 11.89560406},   // 244.656
    {2, -4.51, 8.6624178, 11.91188181},    // 245.645
    {2, 120.99, 11.9579569, 11.91280603},  // 245.655
    {2, 1.13, 8.0808832, 11.93000800},     // 246.654
    {2, 22.98, 4.5771061, 11.94332289},    // 247.455
    {2, 1.06, 0.7000324, 11.96052486},     // 248.454
    {2, -1.90, 14.9869335, 12.11031632},   // 253.755
    {2, -2.18, 11.4831564, 12.12363121},   // 254.556
    {2, -23.58, 4.3105437, 12.13990896},   // 255.545
    {2, 631.92, 7.6060827, 12.14083318},   // 255.555
    {2, 1.92, 3.7290090, 12.15803515},     // 256.554
    {2, -4.66, 10.6350594, 12.33834347},   // 263.655
    {2, -17.86, 3.2542086, 12.36886033},   // 265.455
    {2, 4.47, 12.7336164, 12.37274905},    // 265.655
    {2, 1.97, 16.0291555, 12.37367327},    // 265.665
    {2, 17.20, 10.1602590, 12.54916865},   // 272.556
    {2, 294.00, 6.2831853, 12.56637061},   // 273.555
    {2, -2.46, 2.4061116, 12.58357258},    // 274.554
    {2, -1.02, 5.0862033, 12.59985198},    // 275.545
    {2, 79.96, 8.3817423, 12.60077620},    // 275.555
    {2, 23.83, 11.6772814, 12.60170041},   // 275.565
    {2, 2.59, 14.9728205, 12.60262463},    // 275.575
    {2, 4.47, 4.0298682, 12.82880334},     // 285.455
    {2, 1.95, 7.3254073, 12.82972756},     // 285.465
    {2, 1.17, 9.1574019, 13.06071921},     // 295.555
};

constexpr double mjd_1960 = 37076.5;  ///< MJD of the potential's phase epoch
constexpr double orthotide_lag_days = 2.0;

/// Tidal potential of order m (1 or 2) at MJD t as the complex number a + i b with
/// a = sum H cos(alpha), b = -sum H sin(alpha), alpha = phase - (pi/2 for odd n+m) + freq (t - 1960).
std::array<std::complex<double>, 2> potential(double mjd) {
  std::array<std::complex<double>, 2> c{};
  const double days = mjd - mjd_1960;
  for (const TidalLine& l : tidal_lines) {
    const double parity = (l.m % 2 == 1) ? two_pi / 4 : 0.0;  // n = 2 for every line
    const double alpha = std::fmod(l.phase_rad - parity, two_pi) + std::fmod(l.frequency_rad_day * days, two_pi);
    c[static_cast<std::size_t>(l.m - 1)] += l.amplitude * std::complex<double>(std::cos(alpha), -std::sin(alpha));
  }
  return c;
}

/// The 12 orthotide functions at MJD t (the partials of the EOP variations with respect to the
/// orthoweights), from the potential at t and t -+ 2 days (Ray et al. 1994).
std::array<double, 12> orthotides(double mjd) {
  const auto now = potential(mjd), later = potential(mjd + orthotide_lag_days),
             earlier = potential(mjd - orthotide_lag_days);
  std::array<double, 12> h{};
  for (std::size_t m = 0; m < 2; ++m) {
    const double* s = orthotide_factors[m];
    const std::complex<double> sum = earlier[m] + later[m], diff = earlier[m] - later[m];
    // k = 0, 1, 2; the third mixes the cosine and sine parts of the difference.
    const double a0 = now[m].real(), b0 = now[m].imag();
    const double p[3] = {s[0] * a0, s[1] * a0 - s[2] * sum.real(), s[3] * a0 - s[4] * sum.real() + s[5] * diff.imag()};
    const double q[3] = {s[0] * b0, s[1] * b0 - s[2] * sum.imag(), s[3] * b0 - s[4] * sum.imag() - s[5] * diff.real()};
    for (std::size_t k = 0; k < 3; ++k) {
      h[6 * m + 2 * k] = p[k];
      h[6 * m + 2 * k + 1] = q[k];
    }
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// Libration: IERS Conventions 2010, Tables 5.1a (quasi-diurnal part) and 5.1b.
// ---------------------------------------------------------------------------------------------

/// Multipliers of (GMST + pi, l, l', F, D, Omega) and the sine/cosine amplitudes of two quantities.
struct LibrationTerm {
  int n[6];
  double period_days;  // for reference only
  double s1, c1, s2, c2;
};

// Table 5.1a, quasi-diurnal terms: x (sin, cos), y (sin, cos) in microarcseconds.
constexpr LibrationTerm polar_motion_terms[] = {
    {{1, -1, 0, -2, 0, -1}, 1.1196992, -0.4, 0.3, -0.3, -0.4},
    {{1, -1, 0, -2, 0, -2}, 1.1195149, -2.3, 1.3, -1.3, -2.3},
    {{1, 1, 0, -2, -2, -2}, 1.1134606, -0.4, 0.3, -0.3, -0.4},
    {{1, 0, 0, -2, 0, -1}, 1.0759762, -2.1, 1.2, -1.2, -2.1},
    {{1, 0, 0, -2, 0, -2}, 1.0758059, -11.4, 6.5, -6.5, -11.4},
    {{1, -1, 0, 0, 0, 0}, 1.0347187, 0.8, -0.5, 0.5, 0.8},
    {{1, 0, 0, -2, 2, -2}, 1.0027454, -4.8, 2.7, -2.7, -4.8},
    {{1, 0, 0, 0, 0, 0}, 0.9972696, 14.3, -8.2, 8.2, 14.3},
    {{1, 0, 0, 0, 0, -1}, 0.9971233, 1.9, -1.1, 1.1, 1.9},
    {{1, 1, 0, 0, 0, 0}, 0.9624365, 0.8, -0.4, 0.4, 0.8},
};

// Table 5.1b: UT1 (sin, cos) in microseconds, LOD (sin, cos) in microseconds per day.
constexpr LibrationTerm ut1_terms[] = {
    {{2, -2, 0, -2, 0, -2}, 0.5377239, 0.05, -0.03, -0.3, -0.6},
    {{2, 0, 0, -2, -2, -2}, 0.5363232, 0.06, -0.03, -0.4, -0.7},
    {{2, -1, 0, -2, 0, -2}, 0.5274312, 0.35, -0.20, -2.4, -4.1},
    {{2, 1, 0, -2, -2, -2}, 0.5260835, 0.07, -0.04, -0.5, -0.8},
    {{2, 0, 0, -2, 0, -1}, 0.5175645, -0.07, 0.04, 0.5, 0.8},
    {{2, 0, 0, -2, 0, -2}, 0.5175251, 1.75, -1.01, -12.2, -21.3},
    {{2, 1, 0, -2, 0, -2}, 0.5079842, -0.05, 0.03, 0.3, 0.6},
    {{2, 0, -1, -2, 2, -2}, 0.5006854, 0.04, -0.03, -0.3, -0.6},
    {{2, 0, 0, -2, 2, -2}, 0.5000000, 0.76, -0.44, -5.5, -9.6},
    {{2, 0, 0, 0, 0, 0}, 0.4986348, 0.21, -0.12, -1.5, -2.6},
    {{2, 0, 0, 0, 0, -1}, 0.4985982, 0.06, -0.04, -0.4, -0.8},
};

/// (GMST + pi, l, l', F, D, Omega) in rad at MJD (TT). GMST: the polynomial of the Conventions'
/// libration routines (seconds of time, T in Julian centuries of TT since J2000); Delaunay
/// arguments: IERS Conventions 2010 eq. 5.43 (ERFA eraFal03, eraFalp03, eraFaf03, eraFad03, eraFaom03).
std::array<double, 6> libration_arguments(double mjd_tt) {
  const double t = (mjd_tt - 51544.5) / 36525.0;
  const double gmst_s =
      std::fmod(67310.54841 + t * ((8640184.812866 + 3155760000.0) + t * (0.093104 + t * (-0.0000062))), 86400.0);
  return {std::fmod(gmst_s * two_pi / 86400.0 + ERFA_DPI, two_pi), eraFal03(t), eraFalp03(t), eraFaf03(t),
          eraFad03(t), eraFaom03(t)};
}

/// Sum of s1 sin + c1 cos and of s2 sin + c2 cos over the terms.
template <std::size_t N>
std::array<double, 2> libration_sum(const LibrationTerm (&terms)[N], double mjd_tt) {
  const auto arg = libration_arguments(mjd_tt);
  std::array<double, 2> out{0, 0};
  for (const LibrationTerm& term : terms) {
    double angle = 0;
    for (std::size_t i = 0; i < 6; ++i) angle += term.n[i] * arg[i];
    angle = std::fmod(angle, two_pi);
    const double s = std::sin(angle), c = std::cos(angle);
    out[0] += term.s1 * s + term.c1 * c;
    out[1] += term.s2 * s + term.c2 * c;
  }
  return out;
}

}  // namespace

OceanTideEop ocean_tide_eop(double mjd_tt) {
  const auto h = orthotides(mjd_tt);
  OceanTideEop e;
  for (std::size_t j = 0; j < 12; ++j) {
    e.dx_uas += h[j] * orthoweights_x_uas[j];
    e.dy_uas += h[j] * orthoweights_y_uas[j];
    e.dut1_us += h[j] * orthoweights_ut1_us[j];
  }
  return e;
}

PolarMotionLibration polar_motion_libration(double mjd_tt) {
  const auto v = libration_sum(polar_motion_terms, mjd_tt);
  return {v[0], v[1]};
}

Ut1Libration ut1_libration(double mjd_tt) {
  const auto v = libration_sum(ut1_terms, mjd_tt);
  return {v[0], v[1]};
}

SubdailyEop subdaily_eop(const time::TimeTT& tt) {
  const double mjd = tt.mjd();
  const OceanTideEop o = ocean_tide_eop(mjd);
  const PolarMotionLibration p = polar_motion_libration(mjd);
  const Ut1Libration u = ut1_libration(mjd);
  constexpr double uas = ERFA_DAS2R * 1e-6;
  return {(o.dx_uas + p.dx_uas) * uas, (o.dy_uas + p.dy_uas) * uas, (o.dut1_us + u.dut1_us) * 1e-6};
}

}  // namespace graceloop::frames
