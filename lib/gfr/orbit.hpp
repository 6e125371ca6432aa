// Inputs of the gravity field recovery: the pair's orbit and the noise series, as read from
// the orbit and noise stages' HDF5 files (layout in docs/gfr.md, "Input files").
//
// Orbit file (the orbit stage's, docs/orbit.md):
//              /time/t_tt_s (n)                     seconds since the scenario epoch
//              /satellites/{A,B}/r_itrf_m (n x 3)   Earth-fixed positions
//              /satellites/{A,B}/r_gcrf_m (n x 3)   inertial positions    } for the centrifugal
//              /satellites/{A,B}/v_gcrf_m_s (n x 3) inertial velocities   } term and the noise
//              /satellites/{A,B}/q_srf_gcrf (n x 4) attitude (w,x,y,z) } projection
//              attributes /time epoch_mjd_tt and / gravity_time_variable (optional): the
//              epoch and how the orbit's gravity field followed time (the reference's time)
// Noise file (the noise stage's, docs/sensors.md): root attribute sampling_s, sample i at
//              t = i sampling_s, one per orbit epoch
//              /lri/range_acceleration_m_s2 (n)                  LRI range-acceleration noise
//              /satellites/{A,B}/accelerometer/a_srf_m_s2 (n x 3) accelerometer noise, SRF axes
//              (each noise dataset is optional; at least one must be present)
//              /targets/frequency_hz, /targets/<dataset> target ASDs of each series (optional;
//              attribute /targets f_floor_hz): their PSDs summed give the line-of-sight budget
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "gfr/noise_model.hpp"

namespace graceloop::gfr {

/// Positions and velocities of the pair at common epochs.
struct PairOrbit {
  std::string source;                   ///< file it came from (for messages)
  std::vector<double> t_tt_s;           ///< epochs [s of TT since the scenario epoch]
  std::vector<Eigen::Vector3d> r_a_itrf_m, r_b_itrf_m;      ///< Earth-fixed positions [m]
  std::vector<Eigen::Vector3d> r_a_gcrf_m, r_b_gcrf_m;      ///< inertial positions [m] (may be empty)
  std::vector<Eigen::Vector3d> v_a_gcrf_m_s, v_b_gcrf_m_s;  ///< inertial velocities [m/s] (may be empty)
  std::vector<Eigen::Quaterniond> q_a_srf_gcrf, q_b_srf_gcrf;  ///< attitudes, v_srf = q v_gcrf (may be empty)
  std::optional<double> epoch_mjd_tt;   ///< the scenario epoch [MJD TT] (absent in files without it)
  /// How the orbit's gravity field followed time: "interpolated", "epoch", "none", or empty
  /// when the file does not say (dynamics::GravityModel::time_variable).
  std::string gravity_time_variable;
  std::string config_sha256;            ///< identity of the run that wrote it (root attribute; may be empty)
  std::string config_yaml;              ///< the resolved config of that run (root attribute; may be empty)
  std::string epoch_utc;                ///< /time attribute epoch_utc (may be empty)
  std::size_t size() const { return t_tt_s.size(); }
  bool has_inertial() const { return !v_a_gcrf_m_s.empty(); }
};

/// Noise series on the orbit's epochs.
struct NoiseSeries {
  std::string source;
  std::vector<double> t_tt_s;                              ///< epochs [s of TT since the scenario epoch]
  std::vector<double> lri_m_s2;                            ///< LRI range-acceleration noise [m/s^2] (may be empty)
  std::vector<Eigen::Vector3d> acc_a_srf_m_s2, acc_b_srf_m_s2;  ///< accelerometer noise, SRF axes [m/s^2] (may be empty)
  /// The line-of-sight noise PSD of the targets: LRI plus both accelerometers (each axis has
  /// the same target, so any projection has it too); empty when the file has no targets.
  NoisePsd target_psd;
  std::string orbit_config_sha256;  ///< identity of the orbit it was made for (root attribute; empty: none)
  std::string orbit_epoch_utc;      ///< that orbit's epoch (root attribute; empty: none)
};

/// Reads an orbit file; `inertial` also requires the GCRF positions and velocities (read
/// whenever present, with the attitudes, which the accelerometer noise needs).
PairOrbit read_pair_orbit(const std::string& path, bool inertial);
NoiseSeries read_noise(const std::string& path);

/// Writes an orbit file of this layout (serial; for tests and tools).
void write_pair_orbit(const std::string& path, const PairOrbit& orbit);
void write_noise(const std::string& path, const NoiseSeries& noise);

/// The constant sampling interval of a time series [s]; InputError naming `source` if the
/// series has fewer than 2 epochs or is not evenly sampled (relative tolerance 1e-9).
double uniform_sampling_s(const std::vector<double>& t_s, const std::string& source);

/// Checks that the noise lies on the orbit's epochs (same span and rate): InputError otherwise.
void check_same_epochs(const PairOrbit& orbit, const NoiseSeries& noise);

/// The total noise on the range acceleration, n values [m/s^2]:
/// lri + (acc_B - acc_A) . e_AB, the accelerometer noise rotated from SRF to GCRF with each
/// satellite's attitude and e_AB from the GCRF positions (InputError naming the orbit file
/// when the noise has accelerometer series and the orbit lacks positions or attitudes).
std::vector<double> line_of_sight_noise(const PairOrbit& orbit, const NoiseSeries& noise);

}  // namespace graceloop::gfr
