// `graceloop export l1b`: a scenario's simulated mission as GRACE-FO Level-1B ASCII files
// (io/l1b.hpp), per satellite (A as GRACE C, B as GRACE D) and GPS day, from its orbit file
// and, when given, its noise file:
//   GNV1B  positions and velocities in the ITRF (coord_ref E), formal errors 0 (the truth);
//   SCA1B  the attitude quaternion from the SRF to the GCRF (scalar first), the conjugate of
//          the orbit file's q_srf_gcrf;
//   ACT1B  what the accelerometer reads, in the SRF: drag + SRP + thrust / mass (the
//          platform's), plus the accelerometer noise; the angular acceleration is the time
//          derivative of the angular velocity (9-point Lagrange derivative);
//   LRI1B  (satellite letter Y: the pair) range, range rate and range acceleration between the
//          centres of mass from the GCRF states: rho = |r_B - r_A|, rho' = e.(v_B - v_A),
//          rho'' the 9-point derivative of rho' (its error at 5 s sampling is far below the
//          noise: docs/export.md), plus the LRI noise (in the range acceleration, and its
//          integrals from the first epoch in the range rate and range). Light-time,
//          antenna-offset and ionosphere corrections are 0: there is no light time and no
//          antenna offset in the simulation.
#include "io/l1b_export.hpp"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <cstdio>

#include "core/error.hpp"
#include "core/lagrange.hpp"
#include "io/hdf5.hpp"
#include "io/l1b.hpp"
#include "io/layout.hpp"

namespace graceloop::io {

namespace {

namespace O = layout::orbit;
namespace N = layout::noise;

/// "%.16e" of each value, blank-separated: 17 significant digits, the double read back.
std::string numbers(std::initializer_list<double> values) {
  std::string out;
  char b[32];
  for (double v : values) {
    std::snprintf(b, sizeof b, "%.16e", v);
    if (!out.empty()) out += ' ';
    out += b;
  }
  return out;
}

/// An N x k dataset of the file (k columns).
std::vector<double> columns(const io::Reader& r, const std::string& name, std::size_t rows, std::size_t k) {
  const io::Dataset d = r.read(name);
  if (d.rows() != rows || d.cols() != k)
    throw InputError({r.path().string(), 0, name}, std::to_string(d.rows()) + " x " + std::to_string(d.cols()) + " values, expected " +
                                                      std::to_string(rows) + " x " + std::to_string(k));
  return d.values;
}

/// One satellite's series of the orbit (and noise) file.
struct Satellite {
  std::string letter;  // C or D
  std::vector<double> r_itrf, v_itrf, r_gcrf, v_gcrf, q_srf_gcrf, omega, a_ng, noise;
};

Satellite read_satellite(const io::Reader& orbit, const io::Reader* noise, const std::string& sat, std::size_t n) {
  Satellite s;
  s.letter = sat == "A" ? "C" : "D";
  auto vec = [&](const layout::Dataset& d) { return columns(orbit, layout::at(d, sat), n, 3); };
  s.r_itrf = vec(O::r_itrf_m), s.v_itrf = vec(O::v_itrf_m_s), s.r_gcrf = vec(O::r_gcrf_m), s.v_gcrf = vec(O::v_gcrf_m_s);
  s.q_srf_gcrf = columns(orbit, layout::at(O::q_srf_gcrf, sat), n, 4);
  s.omega = vec(O::omega_srf_rad_s);
  const std::vector<double> drag = vec(O::a_drag_srf_m_s2), srp = vec(O::a_srp_srf_m_s2);
  const double mass = orbit.read(layout::at(O::mass_kg, sat)).values.at(0);
  // FALLBACK: an orbit file from before drag compensation has no thrust (a free platform).
  const bool thrust = orbit.has(layout::at(O::thrust_srf_N, sat));
  const std::vector<double> f = thrust ? vec(O::thrust_srf_N) : std::vector<double>(3 * n, 0.0);
  const std::vector<double> used = thrust ? columns(orbit, layout::at(O::propellant_used_kg, sat), n, 1) : std::vector<double>(n, 0.0);
  s.a_ng.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k) s.a_ng[3 * i + k] = drag[3 * i + k] + srp[3 * i + k] + f[3 * i + k] / (mass - used[i]);
  s.noise = noise ? columns(*noise, layout::at(N::accelerometer, sat), n, 3) : std::vector<double>(3 * n, 0.0);
  return s;
}

/// Column k of an n x 3 series, as a series.
std::vector<double> column(const std::vector<double>& v, std::size_t k) {
  std::vector<double> c(v.size() / 3);
  for (std::size_t i = 0; i < c.size(); ++i) c[i] = v[3 * i + k];
  return c;
}

/// The running trapezoid integral of y from 0 at the first sample (step dt).
std::vector<double> integral(const std::vector<double>& y, double dt) {
  std::vector<double> s(y.size(), 0.0);
  for (std::size_t i = 1; i < y.size(); ++i) s[i] = s[i - 1] + 0.5 * dt * (y[i - 1] + y[i]);
  return s;
}

io::l1b::Variable var(std::string name, std::string long_name, std::string units = "",
                      std::string type = "physicalMeasurement") {
  return {std::move(name), std::move(long_name), std::move(units), std::move(type)};
}

std::vector<io::l1b::Variable> xyz(const std::string& stem, const std::string& what, const std::string& units, const std::string& suffix = "") {
  return {var(stem + "x" + suffix, what + ", x", units), var(stem + "y" + suffix, what + ", y", units), var(stem + "z" + suffix, what + ", z", units)};
}

template <class... V>
std::vector<io::l1b::Variable> join(V... parts) {
  std::vector<io::l1b::Variable> out;
  (out.insert(out.end(), parts.begin(), parts.end()), ...);
  return out;
}

const io::l1b::Variable id_var = var("GRACEFO_id", "GRACE-FO satellite identifier (graceloop's A: C, B: D)", "", "referenceInformation");
const io::l1b::Variable flag_var = var("qualflg", "data quality flag, 8 bits (all 0: simulated, no event)", "", "qualityInformation");

std::vector<std::filesystem::path> write_satellite(const std::filesystem::path& dir, const Satellite& s, const std::vector<long>& gps,
                                                   double dt, const std::string& source, bool noisy) {
  std::vector<std::filesystem::path> files;
  auto add = [&](const io::l1b::Product& p, const std::function<std::string(std::size_t)>& rec) {
    const auto f = io::l1b::write_days(dir, p, gps, rec, source);
    files.insert(files.end(), f.begin(), f.end());
  };
  const std::string sat = s.letter;
  add({"GNV1B", sat, "GRACE-FO Level-1B GPS navigation data (simulated)", "GPS",
       "Simulated orbit: position and velocity of the centre of mass in the ITRF (coord_ref E); formal errors 0",
       join(std::vector{id_var, var("coord_ref", "coordinate reference frame (E: Earth-fixed, ITRF)", "", "referenceInformation")},
            xyz("", "position", "m", "pos"), xyz("", "formal error of the position", "m", "pos_err"), xyz("", "velocity", "m/s", "vel"),
            xyz("", "formal error of the velocity", "m/s", "vel_err"), std::vector{flag_var})},
      [&](std::size_t i) {
        const double* r = &s.r_itrf[3 * i];
        const double* v = &s.v_itrf[3 * i];
        return sat + " E " + numbers({r[0], r[1], r[2], 0, 0, 0, v[0], v[1], v[2], 0, 0, 0}) + " 00000000";
      });
  add({"SCA1B", sat, "GRACE-FO Level-1B star camera attitude (simulated)", "STAR CAMERA",
       "Simulated attitude: quaternion (scalar first) of the rotation from the SRF to the inertial frame (GCRF)",
       join(std::vector{id_var, var("sca_id", "star camera identifier (1: the combined attitude)", "", "referenceInformation"),
                        var("quatangle", "cosine of half the rotation angle (scalar part)"), var("quaticoeff", "quaternion i part"),
                        var("quatjcoeff", "quaternion j part"), var("quatkcoeff", "quaternion k part"),
                        var("qual_rss", "root sum of squares of the quaternion residuals (0: the truth)"), flag_var})},
      [&](std::size_t i) {
        const double* q = &s.q_srf_gcrf[4 * i];  // (w, x, y, z) of R_srf_gcrf; its conjugate is R_gcrf_srf
        return sat + " 1 " + numbers({q[0], -q[1], -q[2], -q[3], 0}) + " 00000000";
      });
  std::vector<std::vector<double>> alpha(3);
  for (std::size_t k = 0; k < 3; ++k) alpha[k] = lagrange_derivative<9>(column(s.omega, k), dt);
  add({"ACT1B", sat, "GRACE-FO Level-1B calibrated accelerometer data (simulated)", "ACC",
       std::string("Simulated accelerometer reading in the SRF: drag + SRP + thrust / mass") + (noisy ? " + the accelerometer noise" : " (no noise file)") +
           "; angular acceleration: the time derivative of the simulated angular velocity",
       join(std::vector{id_var}, xyz("lin_accl_", "linear acceleration", "m/s2"), xyz("ang_accl_", "angular acceleration", "rad/s2"),
            xyz("acl_", "residual of the linear acceleration (0)", "m/s2", "_res"), std::vector{flag_var})},
      [&](std::size_t i) {
        const double* a = &s.a_ng[3 * i];
        const double* e = &s.noise[3 * i];
        return sat + " " + numbers({a[0] + e[0], a[1] + e[1], a[2] + e[2], alpha[0][i], alpha[1][i], alpha[2][i], 0, 0, 0}) + " 00000000";
      });
  return files;
}

std::vector<std::filesystem::path> write_lri(const std::filesystem::path& dir, const Satellite& a, const Satellite& b, const std::vector<double>& lri_noise,
                                             const std::vector<long>& gps, double dt, const std::string& source, bool noisy) {
  const std::size_t n = gps.size();
  std::vector<double> range(n), rate(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d dr = Eigen::Map<const Eigen::Vector3d>(&b.r_gcrf[3 * i]) - Eigen::Map<const Eigen::Vector3d>(&a.r_gcrf[3 * i]);
    const Eigen::Vector3d dv = Eigen::Map<const Eigen::Vector3d>(&b.v_gcrf[3 * i]) - Eigen::Map<const Eigen::Vector3d>(&a.v_gcrf[3 * i]);
    range[i] = dr.norm();
    rate[i] = dr.dot(dv) / range[i];
  }
  const std::vector<double> accel = lagrange_derivative<9>(rate, dt);
  const std::vector<double> noise_rate = integral(lri_noise, dt), noise_range = integral(noise_rate, dt);
  const io::l1b::Product p{
      "LRI1B", "Y", "GRACE-FO Level-1B laser ranging data (simulated)", "LRI",
      std::string("Simulated inter-satellite range between the centres of mass from the GCRF states") +
          (noisy ? " + the LRI noise (range acceleration; its integrals from the first epoch in range rate and range)" : " (no noise file)") +
          "; light-time, antenna-offset and ionosphere corrections and SNRs are 0 (none in the simulation)",
      {var("biased_range", "range (no bias in the simulation)", "m"), var("range_rate", "range rate", "m/s"),
       var("range_accl", "range acceleration", "m/s2"), var("iono_corr", "ionosphere correction (0)", "m"),
       var("lighttime_corr", "light-time correction of the range (0)", "m"), var("lighttime_rate", "light-time correction of the range rate (0)", "m/s"),
       var("lighttime_accl", "light-time correction of the range acceleration (0)", "m/s2"),
       var("ant_centr_corr", "antenna-offset correction of the range (0)", "m"), var("ant_centr_rate", "antenna-offset correction of the range rate (0)", "m/s"),
       var("ant_centr_accl", "antenna-offset correction of the range acceleration (0)", "m/s2"), var("K_A_SNR", "signal to noise ratio, C (0)"),
       var("Ka_A_SNR", "signal to noise ratio, C (0)"), var("K_B_SNR", "signal to noise ratio, D (0)"), var("Ka_B_SNR", "signal to noise ratio, D (0)"),
       flag_var}};
  return io::l1b::write_days(dir, p, gps, [&](std::size_t i) {
    return numbers({range[i] + noise_range[i], rate[i] + noise_rate[i], accel[i] + lri_noise[i], 0, 0, 0, 0, 0, 0, 0}) + " 0 0 0 0 00000000";
  }, source);
}

}  // namespace

std::vector<std::filesystem::path> export_l1b(const std::filesystem::path& orbit_path, const std::optional<std::filesystem::path>& noise_path,
                                              const std::filesystem::path& dir) {
  const io::Reader orbit(orbit_path);
  orbit.require_complete();
  const auto& stage = layout::every_file::stage;
  if (orbit.attribute(stage.object, stage.name) != O::kind.name)
    throw InputError({orbit_path.string()}, "stage '" + orbit.attribute(stage.object, stage.name) + "'; export l1b needs the orbit stage's file");
  const std::vector<double> t = orbit.read(layout::path(O::t_tt_s)).values;
  const std::size_t n = t.size();
  if (n < 9) throw InputError({orbit_path.string(), 0, layout::path(O::t_tt_s)}, std::to_string(n) + " epochs: the export needs at least 9");
  const double dt = t[1] - t[0];
  std::optional<io::Reader> noise;
  if (noise_path) {
    noise.emplace(*noise_path);
    noise->require_complete();
    const double samples = noise->attribute_number(N::samples.object, N::samples.name);
    const double step = noise->attribute_number(N::sampling_s.object, N::sampling_s.name);
    if (samples != static_cast<double>(n) || std::abs(step - dt) > 1e-9 * dt)
      throw InputError({noise_path->string()}, "a noise series of " + std::to_string(static_cast<long>(samples)) + " samples at " + std::to_string(step) +
                                                   " s; the orbit has " + std::to_string(n) + " epochs at " + std::to_string(dt) + " s");
  }
  const double epoch_mjd_tt = orbit.attribute_number(O::epoch_mjd_tt.object, O::epoch_mjd_tt.name);
  std::vector<long> gps(n);
  for (std::size_t i = 0; i < n; ++i) gps[i] = io::l1b::gps_seconds(epoch_mjd_tt, t[i], {orbit_path.string(), 0, layout::path(O::t_tt_s)});
  const io::Provenance p = orbit.provenance();
  const std::string source = "graceloop " + p.version + ", orbit " + orbit_path.string() + " (config_sha256 " + p.config_hash + ")" +
                             (noise_path ? ", noise " + noise_path->string() + " (config_sha256 " + noise->provenance().config_hash + ")" : "");
  std::filesystem::create_directories(dir);
  const io::Reader* nr = noise ? &*noise : nullptr;
  const Satellite a = read_satellite(orbit, nr, "A", n), b = read_satellite(orbit, nr, "B", n);
  std::vector<std::filesystem::path> files = write_satellite(dir, a, gps, dt, source, nr != nullptr);
  const auto fb = write_satellite(dir, b, gps, dt, source, nr != nullptr);
  files.insert(files.end(), fb.begin(), fb.end());
  const std::vector<double> lri = nr ? columns(*nr, layout::path(N::lri), n, 1) : std::vector<double>(n, 0.0);
  const auto fl = write_lri(dir, a, b, lri, gps, dt, source, nr != nullptr);
  files.insert(files.end(), fl.begin(), fl.end());
  return files;
}

}  // namespace graceloop::io
