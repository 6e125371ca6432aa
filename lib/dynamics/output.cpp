// Row log and HDF5 orbit file (see output.hpp).
#include "dynamics/output.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "io/hdf5.hpp"

namespace graceloop::dynamics {

const std::vector<Column>& satellite_columns() {
  static const std::vector<Column> columns{
      {"r_gcrf_m", 3, "m", "position, GCRF"},
      {"v_gcrf_m_s", 3, "m/s", "velocity, GCRF"},
      {"r_itrf_m", 3, "m", "position, ITRF"},
      {"v_itrf_m_s", 3, "m/s", "velocity, ITRF (relative to the rotating Earth)"},
      {"q_gcrf_to_srf", 4, "1", "attitude quaternion (w, x, y, z), rotation matrix R_srf_gcrf"},
      {"omega_srf_rad_s", 3, "rad/s", "angular velocity w.r.t. GCRF, SRF axes"},
      {"a_drag_srf_m_s2", 3, "m/s^2", "drag acceleration, SRF"},
      {"a_srp_srf_m_s2", 3, "m/s^2", "solar radiation pressure acceleration, SRF"},
      {"torque_control_srf_N_m", 3, "N m", "control (wheel) torque on the body, SRF (held from this time for one controller period)"},
      {"torque_drag_srf_N_m", 3, "N m", "drag torque about the centre of mass, SRF"},
      {"torque_srp_srf_N_m", 3, "N m", "SRP torque about the centre of mass, SRF"},
      {"torque_gravity_gradient_srf_N_m", 3, "N m", "gravity-gradient torque (point-mass Earth), SRF"},
      {"wheel_momentum_srf_N_m_s", 3, "N m s", "accumulated wheel angular momentum, SRF"},
      {"wheel_unloadings", 1, "1", "number of wheel momentum dumps so far (attitude.unload_threshold_N_m_s)"},
      {"pointing_error_srf_rad", 3, "rad", "rotation from the LoS reference to the body attitude (rotation vector, SRF)"},
      {"density_kg_m3", 1, "kg/m^3", "air density (0 when drag is off)"},
      {"latitude_rad", 1, "rad", "geodetic latitude, GRS80"},
      {"longitude_rad", 1, "rad", "geodetic longitude (east), GRS80"},
      {"height_m", 1, "m", "geodetic height, GRS80"},
      {"cross_section_area_m2", 1, "m^2", "projected area along the relative wind"},
      {"sunlight_fraction", 1, "1", "fraction of the solar disc visible (1 sunlit, 0 umbra)"},
      {"eclipse", 1, "1", "eclipse flag: 1 when in (partial) shadow, else 0"},
  };
  return columns;
}

int satellite_width() {
  int w = 0;
  for (const auto& c : satellite_columns()) w += c.width;
  return w;
}

int row_width() { return 1 + 2 * satellite_width(); }

void pack(const SatelliteSample& s, double* o) {
  auto put3 = [&o](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) *o++ = v[i];
  };
  put3(s.r_gcrf_m);
  put3(s.v_gcrf_m_s);
  put3(s.r_itrf_m);
  put3(s.v_itrf_m_s);
  *o++ = s.q_gcrf_to_srf.w();
  *o++ = s.q_gcrf_to_srf.x();
  *o++ = s.q_gcrf_to_srf.y();
  *o++ = s.q_gcrf_to_srf.z();
  put3(s.omega_srf_rad_s);
  put3(s.a_drag_srf_m_s2);
  put3(s.a_srp_srf_m_s2);
  put3(s.torque_control_srf_N_m);
  put3(s.torque_drag_srf_N_m);
  put3(s.torque_srp_srf_N_m);
  put3(s.torque_gravity_gradient_srf_N_m);
  put3(s.wheel_momentum_srf_N_m_s);
  *o++ = s.wheel_unloadings;
  put3(s.pointing_error_srf_rad);
  *o++ = s.density_kg_m3;
  *o++ = s.latitude_rad;
  *o++ = s.longitude_rad;
  *o++ = s.height_m;
  *o++ = s.cross_section_area_m2;
  *o++ = s.sunlight_fraction;
  *o++ = s.sunlight_fraction < 1.0 ? 1.0 : 0.0;
}

namespace {
/// FNV-1a 64-bit: prime 2^40 + 2^8 + 0xb3 (Fowler, Noll, Vo; IETF draft-eastlake-fnv).
std::uint64_t fnv1a(std::uint64_t h, const char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}
}  // namespace

RowLog::RowLog(std::filesystem::path path, long keep_rows) : path_(std::move(path)) {
  if (keep_rows >= 0) {
    if (!std::filesystem::exists(path_)) throw InputError({path_.string()}, "--resume: the row log is missing");
    auto bytes = static_cast<std::uintmax_t>(keep_rows) * row_width() * sizeof(double);
    if (std::filesystem::file_size(path_) < bytes)
      throw InputError({path_.string()}, "--resume: the row log is shorter than its checkpoint says");
    std::filesystem::resize_file(path_, bytes);
    std::ifstream in(path_, std::ios::binary);
    std::vector<char> buf(1 << 20);
    for (std::uintmax_t left = bytes; left > 0;) {
      const auto n = static_cast<std::size_t>(std::min<std::uintmax_t>(left, buf.size()));
      in.read(buf.data(), static_cast<std::streamsize>(n));
      GRACELOOP_REQUIRE(in.good(), "reading the row log " + path_.string());
      fnv_ = fnv1a(fnv_, buf.data(), n);
      left -= n;
    }
    out_.open(path_, std::ios::binary | std::ios::app);
    rows_ = keep_rows;
  } else {
    out_.open(path_, std::ios::binary | std::ios::trunc);
  }
  GRACELOOP_REQUIRE(out_.good(), "cannot open the row log " + path_.string());
}

void RowLog::append(const std::vector<double>& row) {
  GRACELOOP_REQUIRE(static_cast<int>(row.size()) == row_width(), "row width");
  const char* bytes = reinterpret_cast<const char*>(row.data());
  out_.write(bytes, static_cast<std::streamsize>(row.size() * sizeof(double)));
  fnv_ = fnv1a(fnv_, bytes, row.size() * sizeof(double));
  ++rows_;
}

void RowLog::flush() {
  out_.flush();
  if (!out_.good()) throw Error("writing the row log " + path_.string() + " failed (disk full?)");
}

namespace {

/// Per-revolution diagnostics, node (z: - to +) to node, accumulated while streaming.
struct Revolutions {
  std::vector<double> start_t_s, end_t_s, max_height_m, max_height_t_s, min_distance_m, max_distance_m;
  bool started = false;
  double prev_z = std::numeric_limits<double>::quiet_NaN();
  double cur_start = 0, cur_max_h = -1e300, cur_max_h_t = 0, cur_min_d = 1e300, cur_max_d = -1e300;
  void add(double t, double z, double vz, double h, double distance) {
    bool node = !std::isnan(prev_z) && prev_z < 0 && z >= 0 && vz > 0;
    prev_z = z;
    if (node) {
      if (started) {
        start_t_s.push_back(cur_start);
        end_t_s.push_back(t);
        max_height_m.push_back(cur_max_h);
        max_height_t_s.push_back(cur_max_h_t);
        min_distance_m.push_back(cur_min_d);
        max_distance_m.push_back(cur_max_d);
      }
      started = true;
      cur_start = t;
      cur_max_h = -1e300;
      cur_min_d = 1e300;
      cur_max_d = -1e300;
    }
    if (h > cur_max_h) {
      cur_max_h = h;
      cur_max_h_t = t;
    }
    cur_min_d = std::min(cur_min_d, distance);
    cur_max_d = std::max(cur_max_d, distance);
  }
};

int column_offset(const std::string& name) {
  int off = 0;
  for (const auto& c : satellite_columns()) {
    if (c.name == name) return off;
    off += c.width;
  }
  GRACELOOP_REQUIRE(false, "no column " + name);
  return -1;
}

}  // namespace

OrbitSummary write_orbit_file(const std::filesystem::path& output, const std::filesystem::path& rows_path, long rows,
                      const RunInfo& info, const io::Provenance& provenance) {
  const int W = row_width(), S = satellite_width();
  const hsize_t N = static_cast<hsize_t>(rows);
  io::Writer w(output, provenance);
  w.attribute("/", "scenario", info.scenario_name);
  // How the gravity field followed time (the recovery's reference follows it, docs/gfr.md).
  w.attribute("/", "gravity_time_variable", info.gravity_time_variable);
  w.attribute("/", "gravity_time_variable_step_s", info.gravity_time_variable_step_s);
  w.group("/time");
  w.attribute("/time", "epoch_utc", info.epoch_utc_iso);
  w.attribute("/time", "epoch_mjd_tt", info.epoch_mjd_tt);
  w.attribute("/time", "epoch_mjd_utc", info.epoch_mjd_utc);
  w.attribute("/time", "scale", "TT");
  w.create("/time/t_tt_s", {N}, "s", "TT seconds since the epoch (the integrator's time variable)");
  w.create("/time/mjd_tt", {N}, "d", "Modified Julian Date, TT");
  w.create("/time/mjd_utc", {N}, "d", "Modified Julian Date, UTC (TAI-UTC constant over the run, see attribute)");
  w.attribute("/time", "tai_minus_utc_s", info.tai_minus_utc_s);
  const std::array<std::string, 2> names{"A", "B"};
  for (int k = 0; k < 2; ++k) {
    std::string g = "/satellites/" + names[k];
    for (const auto& c : satellite_columns()) {
      std::vector<hsize_t> dims = c.width == 1 ? std::vector<hsize_t>{N} : std::vector<hsize_t>{N, hsize_t(c.width)};
      w.create(g + "/" + c.name, dims, c.units, c.description);
    }
  }

  std::ifstream in(rows_path, std::ios::binary);
  GRACELOOP_REQUIRE(in.good(), "cannot read the row log " + rows_path.string());
  const long chunk = 8192;
  std::vector<double> buf, col;
  std::array<Revolutions, 2> rev;
  std::array<double, 2> area_sum{0, 0}, wheel_max{0, 0}, error_max{0, 0};
  const int o_r = column_offset("r_gcrf_m"), o_v = column_offset("v_gcrf_m_s"), o_h = column_offset("height_m");
  const int o_a = column_offset("cross_section_area_m2"), o_w = column_offset("wheel_momentum_srf_N_m_s");
  const int o_e = column_offset("pointing_error_srf_rad"), o_u = column_offset("wheel_unloadings");
  std::array<double, 2> unloadings{0, 0};
  for (long start = 0; start < rows; start += chunk) {
    long n = std::min(chunk, rows - start);
    buf.resize(static_cast<std::size_t>(n) * W);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(double)));
    GRACELOOP_REQUIRE(in.good(), "row log " + rows_path.string() + " is short");
    col.resize(n);
    for (long i = 0; i < n; ++i) col[i] = buf[i * W];
    w.write_slab("/time/t_tt_s", {hsize_t(start)}, {hsize_t(n)}, col.data());
    for (long i = 0; i < n; ++i) col[i] = info.epoch_mjd_tt + buf[i * W] / 86400.0;
    w.write_slab("/time/mjd_tt", {hsize_t(start)}, {hsize_t(n)}, col.data());
    for (long i = 0; i < n; ++i) col[i] = info.epoch_mjd_utc + buf[i * W] / 86400.0;
    w.write_slab("/time/mjd_utc", {hsize_t(start)}, {hsize_t(n)}, col.data());
    for (int k = 0; k < 2; ++k) {
      int off = 1 + k * S;
      for (const auto& c : satellite_columns()) {
        col.resize(static_cast<std::size_t>(n) * c.width);
        for (long i = 0; i < n; ++i)
          for (int j = 0; j < c.width; ++j) col[i * c.width + j] = buf[i * W + off + j];
        std::vector<hsize_t> o = c.width == 1 ? std::vector<hsize_t>{hsize_t(start)} : std::vector<hsize_t>{hsize_t(start), 0};
        std::vector<hsize_t> cnt = c.width == 1 ? std::vector<hsize_t>{hsize_t(n)} : std::vector<hsize_t>{hsize_t(n), hsize_t(c.width)};
        w.write_slab("/satellites/" + names[k] + "/" + c.name, o, cnt, col.data());
        off += c.width;
      }
    }
    for (long i = 0; i < n; ++i) {
      const double* row = &buf[i * W];
      Eigen::Vector3d ra(row + 1 + o_r), rb(row + 1 + S + o_r);
      double dist = (ra - rb).norm();
      for (int k = 0; k < 2; ++k) {
        const double* s = row + 1 + k * S;
        rev[k].add(row[0], s[o_r + 2], s[o_v + 2], s[o_h], dist);
        area_sum[k] += s[o_a];
        wheel_max[k] = std::max(wheel_max[k], Eigen::Vector3d(s + o_w).norm());
        error_max[k] = std::max(error_max[k], Eigen::Vector3d(s + o_e).norm());
        unloadings[k] = s[o_u];
      }
    }
  }

  for (int k = 0; k < 2; ++k) {
    std::string g = "/satellites/" + names[k];
    const SatelliteBody& b = info.bodies[k];
    w.write(g + "/mass_kg", std::vector<double>{b.mass_kg}, "kg", "satellite mass");
    w.write(g + "/c_d", std::vector<double>{b.c_d}, "1", "drag coefficient");
    Eigen::Matrix3d I = b.inertia_kg_m2;
    w.write(g + "/inertia_kg_m2", std::vector<double>(I.data(), I.data() + 9), {3, 3}, "kg m^2", "inertia tensor about the centre of mass, SRF");
    w.attribute(g, "surface", info.surface_sources[k]);
    std::string d = "/diagnostics/" + names[k];
    w.write(d + "/revolution_start_t_s", rev[k].start_t_s, "s", "ascending node starting each complete revolution (TT s since epoch)");
    w.write(d + "/revolution_end_t_s", rev[k].end_t_s, "s", "next ascending node");
    w.write(d + "/max_height_m", rev[k].max_height_m, "m", "maximum geodetic height per revolution (node to node)");
    w.write(d + "/max_height_t_s", rev[k].max_height_t_s, "s", "time of the maximum height");
    double mean_area = rows > 0 ? area_sum[k] / rows : 0.0;
    w.write(d + "/mean_cross_section_area_m2", std::vector<double>{mean_area}, "m^2", "mean cross-sectional area over the run (monthly mean for a month)");
    w.write(d + "/max_wheel_momentum_N_m_s", std::vector<double>{wheel_max[k]}, "N m s", "largest |accumulated wheel momentum|");
    w.write(d + "/wheel_unloadings", std::vector<double>{unloadings[k]}, "1", "wheel momentum dumps over the run");
    w.write(d + "/max_pointing_error_rad", std::vector<double>{error_max[k]}, "rad", "largest |pointing error| at the output times");
  }
  OrbitSummary summary;
  summary.min_distance_m = 1e300;
  summary.max_distance_m = -1e300;
  for (int k = 0; k < 2; ++k) {
    summary.mean_area_m2[k] = rows > 0 ? area_sum[k] / rows : 0.0;
    summary.revolutions[k] = static_cast<long>(rev[k].max_height_m.size());
    if (!rev[k].max_height_m.empty()) {
      summary.first_max_height_m[k] = rev[k].max_height_m.front();
      summary.last_max_height_m[k] = rev[k].max_height_m.back();
    }
    summary.max_pointing_error_rad[k] = error_max[k];
    summary.max_wheel_momentum_N_m_s[k] = wheel_max[k];
    summary.wheel_unloadings[k] = unloadings[k];
  }
  for (std::size_t i = 0; i < rev[0].min_distance_m.size(); ++i) {
    summary.min_distance_m = std::min(summary.min_distance_m, rev[0].min_distance_m[i]);
    summary.max_distance_m = std::max(summary.max_distance_m, rev[0].max_distance_m[i]);
  }
  w.write("/diagnostics/distance_revolution_start_t_s", rev[0].start_t_s, "s", "revolutions of satellite A (node to node)");
  w.write("/diagnostics/distance_min_m", rev[0].min_distance_m, "m", "minimum inter-satellite distance per revolution of A");
  w.write("/diagnostics/distance_max_m", rev[0].max_distance_m, "m", "maximum inter-satellite distance per revolution of A");
  w.group("/integrator");
  w.attribute("/integrator", "steps", double(info.stats.steps));
  w.attribute("/integrator", "rhs_evaluations", double(info.stats.rhs_evaluations));
  w.attribute("/integrator", "error_test_failures", double(info.stats.error_test_failures));
  w.attribute("/integrator", "wall_time_s", info.wall_s);
  w.attribute("/", "wall_time_s", info.wall_s);
  w.commit();
  return summary;
}

}  // namespace graceloop::dynamics
