#include "gfr/orbit.hpp"

#include <cmath>
#include <tuple>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"

namespace graceloop::gfr {

namespace {

std::vector<Eigen::Vector3d> read_vectors(const io::Reader& r, const std::string& name, std::size_t n,
                                          const std::string& units) {
  if (!r.has(name)) throw InputError({r.path().string(), 0, name}, "dataset missing (expected " + std::to_string(n) + " x 3 [" + units + "])");
  io::Dataset d = r.read(name);
  if (d.rows() != n || d.cols() != 3 || d.dims.size() != 2)
    throw InputError({r.path().string(), 0, name}, "dataset has shape " + std::to_string(d.rows()) + " x " +
                                                       std::to_string(d.cols()) + ", expected " + std::to_string(n) + " x 3");
  if (!units.empty() && d.units != units)
    throw InputError({r.path().string(), 0, name}, "units '" + d.units + "', expected '" + units + "'");
  std::vector<Eigen::Vector3d> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = {d.values[3 * i], d.values[3 * i + 1], d.values[3 * i + 2]};
  return v;
}

namespace L = layout::orbit;
const std::string kTime = layout::path(L::t_tt_s);

std::vector<double> read_time(const io::Reader& r) {
  if (!r.has(kTime)) throw InputError({r.path().string(), 0, kTime}, "dataset missing (epochs in s since the scenario epoch)");
  io::Dataset t = r.read(kTime);
  if (t.units != "s") throw InputError({r.path().string(), 0, kTime}, "units '" + t.units + "', expected 's'");
  return t.values;
}

std::vector<Eigen::Quaterniond> read_quaternions(const io::Reader& r, const std::string& name, std::size_t n) {
  io::Dataset d = r.read(name);
  if (d.rows() != n || d.cols() != 4 || d.dims.size() != 2)
    throw InputError({r.path().string(), 0, name}, "dataset has shape " + std::to_string(d.rows()) + " x " +
                                                       std::to_string(d.cols()) + ", expected " + std::to_string(n) + " x 4");
  std::vector<Eigen::Quaterniond> q(n);
  for (std::size_t i = 0; i < n; ++i)
    q[i] = Eigen::Quaterniond(d.values[4 * i], d.values[4 * i + 1], d.values[4 * i + 2], d.values[4 * i + 3]);
  return q;
}

std::vector<double> flatten(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

void write_vectors(io::Writer& w, const std::string& name, const std::vector<Eigen::Vector3d>& v, const std::string& units) {
  if (!v.empty()) w.write(name, flatten(v), std::vector<hsize_t>{v.size(), 3}, units);
}

}  // namespace

PairOrbit read_pair_orbit(const std::string& path, bool inertial) {
  io::Reader r(path);
  r.require_complete();
  PairOrbit o;
  o.source = path;
  const layout::Attribute& config = layout::every_file::config_sha256;
  if (r.has_attribute(config.object, config.name)) o.config_sha256 = r.attribute(config.object, config.name);
  const layout::Attribute& yaml = layout::every_file::config;
  if (r.has_attribute(yaml.object, yaml.name)) o.config_yaml = r.attribute(yaml.object, yaml.name);
  if (r.has_attribute(L::epoch_utc.object, L::epoch_utc.name)) o.epoch_utc = r.attribute(L::epoch_utc.object, L::epoch_utc.name);
  o.t_tt_s = read_time(r);
  std::size_t n = o.t_tt_s.size();
  auto vectors = [&r, n](const layout::Dataset& d, const char* sat) { return read_vectors(r, layout::at(d, sat), n, d.units); };
  o.r_a_itrf_m = vectors(L::r_itrf_m, "A");
  o.r_b_itrf_m = vectors(L::r_itrf_m, "B");
  if (inertial || r.has(layout::at(L::r_gcrf_m, "A"))) {
    o.r_a_gcrf_m = vectors(L::r_gcrf_m, "A");
    o.r_b_gcrf_m = vectors(L::r_gcrf_m, "B");
  }
  if (inertial) {
    o.v_a_gcrf_m_s = vectors(L::v_gcrf_m_s, "A");
    o.v_b_gcrf_m_s = vectors(L::v_gcrf_m_s, "B");
  }
  const std::string q_a = layout::at(L::q_srf_gcrf, "A"), q_b = layout::at(L::q_srf_gcrf, "B");
  if (r.has(q_a)) o.q_a_srf_gcrf = read_quaternions(r, q_a, n);
  if (r.has(q_b)) o.q_b_srf_gcrf = read_quaternions(r, q_b, n);
  if (r.has_attribute(L::epoch_mjd_tt.object, L::epoch_mjd_tt.name))
    o.epoch_mjd_tt = r.attribute_number(L::epoch_mjd_tt.object, L::epoch_mjd_tt.name);
  if (r.has_attribute(L::gravity_time_variable.object, L::gravity_time_variable.name))
    o.gravity_time_variable = r.attribute(L::gravity_time_variable.object, L::gravity_time_variable.name);
  return o;
}

namespace {

/// The summed target PSDs of the series present in the file (empty without /targets).
/// `series`: (series path, path of its target ASD).
NoisePsd read_target_psd(const io::Reader& r, const std::string& path,
                         const std::vector<std::pair<std::string, std::string>>& series) {
  namespace N = layout::noise;
  const std::string frequency = layout::path(N::target_frequency_hz);
  NoisePsd psd;
  if (!r.has(frequency)) return psd;
  psd.frequency_hz = r.read(frequency).values;
  psd.psd.assign(psd.frequency_hz.size(), 0.0);
  for (const auto& [name, target] : series) {
    if (!r.has(name)) continue;
    if (!r.has(target)) throw InputError({path, 0, target}, "missing: the file has " + std::string(N::f_floor_hz.object) + " but no target of " + name);
    const std::vector<double> asd = r.read(target).values;
    if (asd.size() != psd.frequency_hz.size())
      throw InputError({path, 0, target}, std::to_string(asd.size()) + " values, expected one per " + frequency + " (" +
                                              std::to_string(psd.frequency_hz.size()) + ")");
    for (std::size_t i = 0; i < asd.size(); ++i) psd.psd[i] += asd[i] * asd[i];
  }
  for (std::size_t i = 0; i < psd.psd.size(); ++i)
    if (!(psd.psd[i] > 0) || !(psd.frequency_hz[i] > 0) || (i > 0 && !(psd.frequency_hz[i] > psd.frequency_hz[i - 1])))
      throw InputError({path, 0, N::f_floor_hz.object}, "target spectrum at index " + std::to_string(i) +
                                                  ": expected increasing frequencies > 0 and ASDs > 0");
  psd.floor_hz = r.has_attribute(N::f_floor_hz.object, N::f_floor_hz.name) ? r.attribute_number(N::f_floor_hz.object, N::f_floor_hz.name)
                                                                           : psd.frequency_hz.front();
  return psd;
}

}  // namespace

NoiseSeries read_noise(const std::string& path) {
  io::Reader r(path);
  r.require_complete();
  NoiseSeries s;
  s.source = path;
  namespace N = layout::noise;
  for (const auto& [a, value] : {std::pair{&N::orbit_config_sha256, &s.orbit_config_sha256}, std::pair{&N::orbit_epoch_utc, &s.orbit_epoch_utc}})
    if (r.has_attribute(a->object, a->name)) *value = r.attribute(a->object, a->name);
  if (!r.has_attribute(N::sampling_s.object, N::sampling_s.name))
    throw InputError({path, 0, N::sampling_s.name}, "root attribute missing (sampling interval in s)");
  const double dt = r.attribute_number(N::sampling_s.object, N::sampling_s.name);
  const std::string lri = layout::path(N::lri), acc_a = layout::at(N::accelerometer, "A"), acc_b = layout::at(N::accelerometer, "B");
  std::size_t n = 0;
  for (const std::string& name : {lri, acc_a, acc_b})
    if (r.has(name)) n = r.dims(name).at(0);
  if (n == 0)
    throw InputError({path}, "no noise dataset: expected at least one of " + lri + ", " + acc_a + ", " + acc_b);
  for (std::size_t i = 0; i < n; ++i) s.t_tt_s.push_back(static_cast<double>(i) * dt);
  if (r.has(lri)) {
    io::Dataset d = r.read(lri);
    if (d.values.size() != n || d.units != N::lri.units)
      throw InputError({path, 0, lri}, "expected " + std::to_string(n) + " values in " + N::lri.units + ", got " +
                                           std::to_string(d.values.size()) + " in '" + d.units + "'");
    s.lri_m_s2 = d.values;
  }
  if (r.has(acc_a)) s.acc_a_srf_m_s2 = read_vectors(r, acc_a, n, N::accelerometer.units);
  if (r.has(acc_b)) s.acc_b_srf_m_s2 = read_vectors(r, acc_b, n, N::accelerometer.units);
  s.target_psd = read_target_psd(r, path, {{lri, layout::path(N::target_lri)}, {acc_a, layout::at(N::target_accelerometer, "A")},
                                           {acc_b, layout::at(N::target_accelerometer, "B")}});
  return s;
}

void write_pair_orbit(const std::string& path, const PairOrbit& o) {
  io::Writer w(path, io::make_provenance("orbit", "source: write_pair_orbit\n"));
  w.write(kTime, o.t_tt_s, L::t_tt_s.units, "epochs since the scenario epoch");
  if (o.epoch_mjd_tt) w.attribute(L::epoch_mjd_tt.object, L::epoch_mjd_tt.name, *o.epoch_mjd_tt);
  if (!o.gravity_time_variable.empty())
    w.attribute(L::gravity_time_variable.object, L::gravity_time_variable.name, o.gravity_time_variable);
  for (const auto& [d, a, b] : {std::tuple{&L::r_itrf_m, &o.r_a_itrf_m, &o.r_b_itrf_m},
                                std::tuple{&L::r_gcrf_m, &o.r_a_gcrf_m, &o.r_b_gcrf_m},
                                std::tuple{&L::v_gcrf_m_s, &o.v_a_gcrf_m_s, &o.v_b_gcrf_m_s}}) {
    write_vectors(w, layout::at(*d, "A"), *a, d->units);
    write_vectors(w, layout::at(*d, "B"), *b, d->units);
  }
  for (const auto& [sat, q] : {std::pair{"A", &o.q_a_srf_gcrf}, std::pair{"B", &o.q_b_srf_gcrf}}) {
    if (q->empty()) continue;
    std::vector<double> flat;
    for (const auto& x : *q) flat.insert(flat.end(), {x.w(), x.x(), x.y(), x.z()});
    w.write(layout::at(L::q_srf_gcrf, sat), flat, std::vector<hsize_t>{q->size(), 4}, L::q_srf_gcrf.units);
  }
  w.commit();
}

void write_noise(const std::string& path, const NoiseSeries& s) {
  io::Writer w(path, io::make_provenance("noise", "source: write_noise\n"));
  namespace N = layout::noise;
  w.attribute(N::sampling_s.object, N::sampling_s.name, uniform_sampling_s(s.t_tt_s, path));
  if (!s.lri_m_s2.empty()) w.write(layout::path(N::lri), s.lri_m_s2, N::lri.units);
  write_vectors(w, layout::at(N::accelerometer, "A"), s.acc_a_srf_m_s2, N::accelerometer.units);
  write_vectors(w, layout::at(N::accelerometer, "B"), s.acc_b_srf_m_s2, N::accelerometer.units);
  w.commit();
}

double uniform_sampling_s(const std::vector<double>& t_s, const std::string& source) {
  if (t_s.size() < 2) throw InputError({source, 0, kTime}, "fewer than 2 epochs");
  double dt = t_s[1] - t_s[0];
  if (!(dt > 0)) throw InputError({source, 0, kTime}, "epochs are not increasing");
  for (std::size_t i = 1; i < t_s.size(); ++i) {
    double d = t_s[i] - t_s[i - 1];
    if (std::abs(d - dt) > 1e-9 * dt)
      throw InputError({source, 0, kTime}, "not evenly sampled: step " + std::to_string(d) + " s at epoch " +
                                                     std::to_string(i) + ", expected " + std::to_string(dt) + " s");
  }
  return dt;
}

void check_same_epochs(const PairOrbit& orbit, const NoiseSeries& noise) {
  // A noise series made from an orbit (its areas, densities) belongs to that orbit.
  if (!noise.orbit_epoch_utc.empty() && !orbit.epoch_utc.empty() && noise.orbit_epoch_utc != orbit.epoch_utc)
    throw InputError({noise.source, 0, "orbit_epoch_utc"}, "the noise was made for an orbit starting " + noise.orbit_epoch_utc +
                                                               ", but " + orbit.source + " starts " + orbit.epoch_utc);
  if (!noise.orbit_config_sha256.empty() && !orbit.config_sha256.empty() && noise.orbit_config_sha256 != orbit.config_sha256)
    throw InputError({noise.source, 0, "orbit_config_sha256"},
                     "the noise was made for another orbit (config_sha256 " + noise.orbit_config_sha256.substr(0, 12) +
                         "..., " + orbit.source + " has " + orbit.config_sha256.substr(0, 12) + "...)");
  double dt_o = uniform_sampling_s(orbit.t_tt_s, orbit.source);
  double dt_n = uniform_sampling_s(noise.t_tt_s, noise.source);
  auto span = [](const std::vector<double>& t) { return std::to_string(t.front()) + ".." + std::to_string(t.back()) + " s"; };
  if (std::abs(dt_o - dt_n) > 1e-9 * dt_o)
    throw InputError({noise.source, 0, kTime}, "sampling " + std::to_string(dt_n) + " s differs from the orbit's " +
                                                         std::to_string(dt_o) + " s (" + orbit.source + ")");
  if (noise.t_tt_s.size() != orbit.t_tt_s.size() || std::abs(noise.t_tt_s.front() - orbit.t_tt_s.front()) > 1e-6 * dt_o)
    throw InputError({noise.source, 0, kTime}, "span " + span(noise.t_tt_s) + " (" + std::to_string(noise.t_tt_s.size()) +
                                                         " epochs) differs from the orbit's " + span(orbit.t_tt_s) + " (" +
                                                         std::to_string(orbit.t_tt_s.size()) + " epochs, " + orbit.source + ")");
}

std::vector<double> line_of_sight_noise(const PairOrbit& orbit, const NoiseSeries& noise) {
  check_same_epochs(orbit, noise);
  const bool acc = !noise.acc_a_srf_m_s2.empty() || !noise.acc_b_srf_m_s2.empty();
  if (acc && (orbit.r_a_gcrf_m.empty() || orbit.q_a_srf_gcrf.empty() || orbit.q_b_srf_gcrf.empty()))
    throw InputError({orbit.source, 0, layout::orbit::q_srf_gcrf.path},
                     "the accelerometer noise of " + noise.source +
                         " is in SRF axes: the orbit file needs the GCRF positions and attitudes to project it");
  const std::size_t n = orbit.size();
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double v = noise.lri_m_s2.empty() ? 0.0 : noise.lri_m_s2[i];
    if (acc) {
      const Eigen::Vector3d e_gcrf = (orbit.r_b_gcrf_m[i] - orbit.r_a_gcrf_m[i]).normalized();
      // v_srf = q v_gcrf, so v_gcrf = q^-1 v_srf.
      if (!noise.acc_b_srf_m_s2.empty()) v += (orbit.q_b_srf_gcrf[i].conjugate() * noise.acc_b_srf_m_s2[i]).dot(e_gcrf);
      if (!noise.acc_a_srf_m_s2.empty()) v -= (orbit.q_a_srf_gcrf[i].conjugate() * noise.acc_a_srf_m_s2[i]).dot(e_gcrf);
    }
    out[i] = v;
  }
  return out;
}

}  // namespace graceloop::gfr
