// Range noise of a laser ranging interferometer (LRI) between the two satellites, as a
// configurable model (configs/instruments/lri_2033.yaml), and its range-acceleration noise.
// Terms (one-sided ASDs, root sum of squares):
//   laser frequency noise   x = L * dnu(f) / nu0, nu0 = c / lambda  (Sheard et al. 2012,
//                           J. Geod. 86:1083, eq. for the frequency-noise coupling of a
//                           one-way-transponder LRI over the separation L)
//   readout (phasemeter)    x = level * sqrt(1 + (f_c/f)^p)
//   clock (USO)             x = |rho_dot| * y(f) / (2 pi f): a timing jitter y/(2 pi f) of the
//                           clock of fractional frequency noise y(f) times the range rate
//   tilt-to-length          x = C_TTL * theta(f), pointing jitter theta(f) [rad/sqrt(Hz)]
//   terms of the user's own range noise x(f) [m/sqrt(Hz)], a table or an expression of f
//                           (`terms`, sensors/user_asd.hpp); a parametric term's level 0
//                           removes it, so a user's ASD may replace the model
// Range acceleration: a(f) = (2 pi f)^2 x(f) (the second derivative in the Fourier domain).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "sensors/shape.hpp"
#include "sensors/user_asd.hpp"

namespace graceloop::sensors {

struct LriModel {
  std::string name;
  double separation_m = 200e3;     ///< mean inter-satellite distance L [m]
  double wavelength_m = 1064.5e-9; ///< laser wavelength lambda [m]
  ShapedLevel frequency_noise;     ///< laser frequency noise dnu(f) [Hz/sqrt(Hz)]
  ShapedLevel readout;             ///< readout/phasemeter noise [m/sqrt(Hz)]
  ShapedLevel clock;               ///< clock fractional frequency noise y(f) [1/sqrt(Hz)]
  double range_rate_m_s = 1.0;     ///< typical |range rate| coupling the clock noise [m/s]
  double ttl_coupling_m_rad = 0;   ///< tilt-to-length coupling C_TTL [m/rad]
  ShapedLevel pointing_jitter;     ///< pointing jitter theta(f) [rad/sqrt(Hz)]
  std::vector<std::string> sources;  ///< source of each term (laser, readout, clock, ttl)
  std::vector<UserTerm> terms;       ///< range noise of the user's own [m/sqrt(Hz)]
  /// Where the noise series needs the user terms to be given (the file and key of `terms`).
  InputLocation terms_location;
  /// The identities of the user terms' table files, one comment line each (UserAsd::identity).
  std::string table_identities() const;
};

LriModel read_lri(const config::Node& n);
LriModel load_lri(const std::filesystem::path& file);

/// The LRI terms on a frequency axis, for separation L [m].
struct LriCurves {
  std::vector<double> frequency_hz;               ///< [Hz]
  std::vector<std::string> names;                 ///< laser_frequency, readout, clock, tilt_to_length, then the user terms
  std::vector<std::vector<double>> range_m_rthz;  ///< per term [m/sqrt(Hz)]
  std::vector<double> total_range_m_rthz;         ///< [m/sqrt(Hz)]
  std::vector<double> total_acceleration_m_s2_rthz;  ///< (2 pi f)^2 * total range [m/s^2/sqrt(Hz)]
};

/// Total range noise ASD at f > 0 for separation L [m/sqrt(Hz)].
double lri_range_asd(const LriModel& m, double separation_m, double f_hz);
/// Range-acceleration noise ASD at f > 0 [m/s^2/sqrt(Hz)].
double lri_acceleration_asd(const LriModel& m, double separation_m, double f_hz);
LriCurves evaluate_lri(const LriModel& m, double separation_m, const std::vector<double>& f_hz);

}  // namespace graceloop::sensors
