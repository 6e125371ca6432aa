#include "sensors/lri.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/constants.hpp"

namespace graceloop::sensors {

namespace {

/// The names of the model's own terms, in the order of terms() (the user's follow).
const std::vector<std::string> model_terms{"laser_frequency", "readout", "clock", "tilt_to_length"};

/// The four parametric terms, then the user's, at f [m/sqrt(Hz)].
std::vector<double> terms(const LriModel& m, double separation_m, double f) {
  GRACELOOP_REQUIRE(f > 0, "noise ASD needs a frequency > 0");
  const double nu0 = constants::speed_of_light_m_s / m.wavelength_m;
  std::vector<double> t{separation_m * m.frequency_noise.at(f) / nu0, m.readout.at(f),
                        m.range_rate_m_s * m.clock.at(f) / (2.0 * std::numbers::pi * f),
                        m.ttl_coupling_m_rad * m.pointing_jitter.at(f)};
  for (const UserTerm& u : m.terms) t.push_back(u.asd.at(f));
  return t;
}

}  // namespace

LriModel read_lri(const config::Node& n) {
  LriModel m;
  m.name = n.get<std::string>("name", "LRI", "", "instrument name");
  n.get<std::string>("type", "lri", "", "instrument type", config::one_of({"lri"}));
  m.separation_m = n.get<double>("separation_m", 200e3, "m", "mean separation (design point 200 km)", config::positive);
  m.wavelength_m = n.get<double>("wavelength_m", 1064.5e-9, "m", "laser wavelength (Nd:YAG)", config::positive);
  auto section = [&](const std::string& key, const std::string& what, const std::string& level_key,
                     const std::string& unit, double level) {
    const config::Node c = n.child(key, what);
    ShapedLevel s = read_shaped_level(c, level_key, unit, what, level);
    m.sources.push_back(c.require<std::string>("source", "", "literature or 'assumption: why'"));
    return std::pair{s, c};
  };
  auto [freq, fn] = section("laser_frequency_noise", "laser frequency noise", "level_hz_rthz", "Hz/sqrt(Hz)", 1.0);
  fn.finish();
  auto [ro, rn] = section("readout", "readout/phasemeter noise", "level_m_rthz", "m/sqrt(Hz)", 1e-11);
  rn.finish();
  auto [clk, cn] = section("clock", "clock fractional frequency noise", "level_rthz", "1/sqrt(Hz)", 1e-13);
  m.range_rate_m_s = cn.get<double>("range_rate_m_s", 1.0, "m/s", "typical |range rate|", config::non_negative);
  cn.finish();
  auto [jit, tn] = section("tilt_to_length", "pointing jitter", "jitter_rad_rthz", "rad/sqrt(Hz)", 1e-6);
  m.ttl_coupling_m_rad = tn.get<double>("coupling_m_rad", 1e-5, "m/rad", "tilt-to-length coupling", config::non_negative);
  tn.finish();
  // Optional; read only when given, so that a file without it keeps its resolved text (and the
  // identity of the noise files made from it).
  if (n.documenting() || n.has("terms")) {
    m.terms_location = n.location("terms");
    for (const config::Node& t : n.sequence("terms", "range noise terms of the user's own (optional): name, source, points | file | expression")) {
      UserTerm u = read_user_term(t, "m/sqrt(Hz)", "range noise");
      const bool repeated = std::any_of(m.terms.begin(), m.terms.end(), [&](const UserTerm& o) { return o.name == u.name; });
      if (!t.documenting() && (repeated || std::find(model_terms.begin(), model_terms.end(), u.name) != model_terms.end()))
        t.fail("name", "value '" + u.name + "' is taken: every LRI term needs its own name (the model's are laser_frequency, readout, clock, tilt_to_length)");
      m.sources.push_back(u.source);
      m.terms.push_back(std::move(u));
      t.finish();
    }
  }
  m.frequency_noise = freq;
  m.readout = ro;
  m.clock = clk;
  m.pointing_jitter = jit;
  return m;
}

std::string LriModel::table_identities() const {
  std::vector<const UserAsd*> list;
  for (const UserTerm& t : terms) list.push_back(&t.asd);
  return identity_lines(list);
}

LriModel load_lri(const std::filesystem::path& file) {
  const config::Node n = config::Node::load_file(file.string());
  LriModel m = read_lri(n);
  n.finish();
  return m;
}

double lri_range_asd(const LriModel& m, double separation_m, double f) {
  double s = 0;
  for (double t : terms(m, separation_m, f)) s += t * t;
  return std::sqrt(s);
}

double lri_acceleration_asd(const LriModel& m, double separation_m, double f) {
  const double w = 2.0 * std::numbers::pi * f;
  return w * w * lri_range_asd(m, separation_m, f);
}

LriCurves evaluate_lri(const LriModel& m, double separation_m, const std::vector<double>& f) {
  GRACELOOP_REQUIRE(!f.empty(), "the frequency axis is empty");
  LriCurves c;
  c.frequency_hz = f;
  c.names = model_terms;
  for (const UserTerm& u : m.terms) c.names.push_back(u.name);
  c.range_m_rthz.assign(c.names.size(), std::vector<double>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto t = terms(m, separation_m, f[i]);
    for (std::size_t k = 0; k < t.size(); ++k) c.range_m_rthz[k][i] = t[k];
    c.total_range_m_rthz.push_back(lri_range_asd(m, separation_m, f[i]));
    c.total_acceleration_m_s2_rthz.push_back(lri_acceleration_asd(m, separation_m, f[i]));
  }
  return c;
}

}  // namespace graceloop::sensors
