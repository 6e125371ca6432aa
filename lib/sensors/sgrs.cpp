#include "sensors/sgrs.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/constants.hpp"

namespace graceloop::sensors {

namespace {

TestMass read_test_mass(const config::Node& n) {
  TestMass t;
  t.side_m = n.get<double>("side_m", t.side_m, "m", "cube side (Leipner et al.: 40 mm)", config::positive);
  t.density_kg_m3 = n.get<double>("density_kg_m3", t.density_kg_m3, "kg/m^3",
                                  "Au-Pt density (LISA Pathfinder: 1.928 kg for a 46 mm cube)", config::positive);
  t.gap_m = n.get<double>("gap_m", t.gap_m, "m", "gap to the electrodes (Leipner et al.: 1 mm)", config::positive);
  t.electrode_area_m2 = n.get<double>("electrode_area_m2", t.electrode_area_m2, "m^2",
                                      "actuation electrode area on one axis (assumption)", config::positive);
  t.reference_voltage_v = n.get<double>("reference_voltage_v", t.reference_voltage_v, "V",
                                        "reference voltage (Leipner et al.: 10 V)", config::positive);
  return t;
}

std::array<bool, 3> read_axes(const config::Node& n) {
  const auto names = n.get<std::vector<std::string>>("axes", {"x", "y", "z"}, "", "the SRF axes the component acts on (x along the line of sight)");
  std::array<bool, 3> on{false, false, false};
  for (const std::string& a : names) {
    const auto it = std::find(axis_names.begin(), axis_names.end(), a);
    if (it == axis_names.end()) n.fail("axes", "value '" + a + "' is not an axis: expected x, y or z");
    if (on[static_cast<std::size_t>(it - axis_names.begin())]) n.fail("axes", "value '" + a + "' is named twice");
    on[static_cast<std::size_t>(it - axis_names.begin())] = true;
  }
  if (names.empty() && !n.documenting()) n.fail("axes", "the list is empty: expected one or more of x, y, z");
  return on;
}

Component read_component(const config::Node& n) {
  Component c;
  const std::string kind = n.require<std::string>(
      "kind", "", "power_law, readout, actuation, brownian or user_asd",
      config::one_of({"power_law", "readout", "actuation", "brownian", "user_asd"}));
  c.name = n.require<std::string>("name", "", "component name");
  c.source = n.require<std::string>("source", "", "literature the values come from, or 'assumption: why'");
  c.assumption = n.get<bool>("assumption", false, "", "true where no source gives the value");
  // In documentation mode every kind's keys are declared (and the last model kept).
  const bool doc = n.documenting();
  // `axes` is read only when given, so that a component without it keeps its resolved text
  // (and the identity of the noise files made from it).
  if (doc || n.has("axes")) c.axes = read_axes(n);
  if (doc || kind == "power_law") {
    PowerLaw p;
    p.level = n.require<double>("level_m_s2_rthz", "m/s^2/sqrt(Hz)", "ASD at f_ref", config::non_negative);
    p.f_ref_hz = n.get<double>("f_ref_hz", 1.0, "Hz", "reference frequency", config::positive);
    p.exponent = n.get<double>("exponent", 0.0, "1", "ASD ~ (f_ref/f)^exponent", config::non_negative);
    c.model = p;
  }
  if (doc || kind == "readout") {
    Readout r;
    r.displacement = read_shaped_level(n, "displacement_m_rthz", "m/sqrt(Hz)", "readout displacement noise", 1e-12);
    r.parasitic_stiffness_s2 = n.get<double>("parasitic_stiffness_s2", 0.0, "1/s^2",
                                             "magnitude of other (parasitic) stiffness", config::non_negative);
    r.electrostatic_stiffness = n.get<bool>("electrostatic_stiffness", true, "",
                                            "add the actuation stiffness 2 a_drag / d");
    c.model = r;
  }
  if (doc || kind == "actuation") {
    c.model = Actuation{read_shaped_level(n, "relative_voltage_noise_rthz", "1/sqrt(Hz)",
                                          "reference voltage stability dV/V", 0.6e-6)};
  }
  if (doc || kind == "brownian") {
    Brownian b;
    b.pressure_pa = n.get<double>("pressure_pa", 1e-6, "Pa", "residual gas pressure", config::non_negative);
    b.temperature_k = n.get<double>("temperature_k", 293.0, "K", "housing temperature", config::positive);
    b.molecule_mass_kg = n.get<double>("molecule_mass_kg", 18.015 * constants::atomic_mass_kg, "kg",
                                       "mass of a gas molecule (default water)", config::positive);
    b.proximity_factor = n.get<double>("proximity_factor", 1.0, "1", "PSD enhancement by the narrow gap",
                                       config::positive);
    c.model = b;
  }
  if (doc || kind == "user_asd") c.model = UserAsd::read(n, "m/s^2/sqrt(Hz)", "acceleration noise");
  n.finish();
  return c;
}

}  // namespace

SgrsBudget read_sgrs(const config::Node& n) {
  SgrsBudget b;
  b.name = n.get<std::string>("name", "SGRS", "", "instrument name");
  n.get<std::string>("type", "accelerometer", "", "instrument type", config::one_of({"accelerometer"}));
  const config::Node tm = n.child_or_empty("test_mass", "test mass and electrode housing");
  b.test_mass = read_test_mass(tm);
  tm.finish();
  const config::Node orbit = n.child_or_empty("orbit", "default orbit conditions (an orbit file overrides them)");
  b.orbit = read_orbit_conditions(orbit);
  orbit.finish();
  b.components_location = n.location("components");
  for (const config::Node& c : n.sequence("components", "noise components (total = root sum of squares)"))
    b.components.push_back(read_component(c));
  if (b.components.empty() && !n.documenting()) n.fail("components", "needs at least one noise component");
  for (int axis = 0; axis < 3 && !n.documenting(); ++axis)
    if (std::none_of(b.components.begin(), b.components.end(), [axis](const Component& c) { return c.axes[axis]; }))
      n.fail("components", std::string("no component acts on the axis ") + axis_names[axis] + ": every axis needs one");
  return b;
}

std::string SgrsBudget::table_identities() const {
  std::vector<const UserAsd*> terms;
  for (const Component& c : components)
    if (const auto* u = std::get_if<UserAsd>(&c.model)) terms.push_back(u);
  return identity_lines(terms);
}

bool SgrsBudget::axes_alike() const {
  return std::all_of(components.begin(), components.end(), [](const Component& c) { return c.axes[0] && c.axes[1] && c.axes[2]; });
}

SgrsBudget load_sgrs(const std::filesystem::path& file) {
  const config::Node n = config::Node::load_file(file.string());
  SgrsBudget b = read_sgrs(n);
  n.finish();
  return b;
}

ActuationState actuation_state(const TestMass& tm, const OrbitConditions& o) {
  ActuationState s;
  s.drag_m_s2 = balanced_acceleration_m_s2(o);
  // F = m a = 1/2 eps0 A_el V^2 / d^2 (Josselin et al. 1999, as in Leipner et al.).
  s.voltage_v = std::sqrt(2.0 * tm.mass_kg() * s.drag_m_s2 * tm.gap_m * tm.gap_m / (constants::epsilon0_f_m * tm.electrode_area_m2));
  // dF/dd = eps0 A_el V^2 / d^3 = 2 F / d, per unit test-mass mass.
  s.stiffness_s2 = 2.0 * s.drag_m_s2 / tm.gap_m;
  return s;
}

double component_asd(const Component& c, const TestMass& tm, const OrbitConditions& o, double f) {
  GRACELOOP_REQUIRE(f > 0, "noise ASD needs a frequency > 0");
  if (const auto* p = std::get_if<PowerLaw>(&c.model)) return p->level * std::pow(p->f_ref_hz / f, p->exponent);
  if (const auto* r = std::get_if<Readout>(&c.model)) {
    const double w = 2.0 * std::numbers::pi * f;
    const double omega2 = r->parasitic_stiffness_s2 + (r->electrostatic_stiffness ? actuation_state(tm, o).stiffness_s2 : 0.0);
    return r->displacement.at(f) * (w * w + omega2);
  }
  if (const auto* a = std::get_if<Actuation>(&c.model))
    return 2.0 * balanced_acceleration_m_s2(o) * a->relative_voltage_noise.at(f);
  if (const auto* u = std::get_if<UserAsd>(&c.model)) return u->at(f);
  const auto& b = std::get<Brownian>(c.model);
  const double s = tm.side_m;
  const double sf = b.pressure_pa * s * s * (1.0 + std::numbers::pi / 8.0) *
                    std::sqrt(512.0 * b.molecule_mass_kg * constants::boltzmann_j_k * b.temperature_k / std::numbers::pi) *
                    b.proximity_factor;
  return std::sqrt(sf) / tm.mass_kg();
}

double total_asd(const SgrsBudget& b, const OrbitConditions& o, double f, int axis) {
  GRACELOOP_REQUIRE(axis >= 0 && axis < 3, "an SRF axis is 0, 1 or 2");
  double sum = 0;
  for (const Component& c : b.components) {
    if (!c.axes[axis]) continue;
    const double a = component_asd(c, b.test_mass, o, f);
    sum += a * a;
  }
  return std::sqrt(sum);
}

BudgetCurves evaluate(const SgrsBudget& b, const OrbitConditions& o, const std::vector<double>& f) {
  GRACELOOP_REQUIRE(!f.empty(), "the frequency axis is empty");
  BudgetCurves out;
  out.frequency_hz = f;
  out.actuation = actuation_state(b.test_mass, o);
  for (auto& t : out.total) t.assign(f.size(), 0.0);
  for (const Component& c : b.components) {
    out.names.push_back(c.name);
    out.sources.push_back(c.source);
    std::vector<double> v(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      v[i] = component_asd(c, b.test_mass, o, f[i]);
      for (int axis = 0; axis < 3; ++axis)
        if (c.axes[axis]) out.total[axis][i] += v[i] * v[i];
    }
    out.components.push_back(std::move(v));
  }
  for (auto& t : out.total)
    for (double& x : t) x = std::sqrt(x);
  return out;
}

std::vector<double> log_axis(double f_min_hz, double f_max_hz, int n) {
  GRACELOOP_REQUIRE(n >= 2, "a frequency axis needs at least 2 points");
  GRACELOOP_REQUIRE(f_min_hz > 0 && f_min_hz < f_max_hz, "a frequency axis needs 0 < f_min < f_max");
  std::vector<double> f(static_cast<std::size_t>(n));
  const double g = std::log(f_max_hz / f_min_hz);
  for (int i = 0; i < n; ++i) f[i] = f_min_hz * std::exp(g * i / (n - 1));
  return f;
}

}  // namespace graceloop::sensors
