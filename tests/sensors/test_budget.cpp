// SGRS noise budget: Leipner et al.'s actuation model and its scaling, the readout dynamics, RSS,
// the orbit file reader, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/config.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "sensors/sgrs.hpp"
#include "testing/testing.hpp"

namespace graceloop::sensors {
namespace {

const std::filesystem::path sgrs_yaml = std::filesystem::path(GRACELOOP_SOURCE_DIR) / "configs/instruments/sgrs.yaml";

const Component& find(const SgrsBudget& b, const std::string& name) {
  for (const auto& c : b.components)
    if (c.name == name) return c;
  throw std::runtime_error("no component " + name);
}

OrbitConditions standard() { return {1e-12, 470e3, 1.16, 601.214, 2.25}; }

// Guards the drag acceleration and Leipner et al.'s 2 a dV/V. Reference: Leipner et al.'s
// equations evaluated independently in Python (GM = 3.986004418e14, R = 6378137 m):
// a = 1/2 rho GM/(R+h) c_D A / M = 1.2634171338361855e-07 m/s^2, 2 a 0.6e-6 = 1.5161005606e-13.
TEST(SgrsBudget, ActuationMatchesPaperFormula) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  EXPECT_NEAR(drag_acceleration_m_s2(standard()) / 1.2634171338361855e-07, 1.0, 1e-12);
  EXPECT_NEAR(component_asd(find(b, "actuation"), b.test_mass, standard(), 3e-3) / 1.5161005606034224e-13, 1.0, 1e-12);
}

// Guards the voltage: the implementation uses V^2 = 2 m a d^2/(eps0 A_el); the reference is
// Leipner et al.'s closed form V = sqrt(d^2/(eps0 A_el) m/M c_D A_SC rho GM/(R+h)), evaluated in
// Python with m = 0.04^3 * 19810 kg, A_el = 8e-4 m^2: 6.725138693693433 V.
TEST(SgrsBudget, VoltageMatchesPaperClosedForm) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  EXPECT_NEAR(actuation_state(b.test_mass, standard()).voltage_v, 6.725138693693433, 1e-9);
}

// Acceptance: actuation noise scales exactly with c_D * A_SC (Leipner et al.'s areas 1.16, 1.32,
// 1.47 m^2 with c_D 2.25, 3.0, 3.0) and with rho; the other components do not depend on area
// except the readout through the electrostatic stiffness.
TEST(SgrsBudget, ActuationScalesWithDragAreaAndDensity) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  const Component& act = find(b, "actuation");
  const OrbitConditions s = standard();
  OrbitConditions single = s, dbl = s, dense = s;
  single.area_m2 = 1.32, single.c_d = 3.0;
  dbl.area_m2 = 1.47, dbl.c_d = 3.0;
  dense.density_kg_m3 = 3.7e-12;
  const double f = 5e-3;
  const double a0 = component_asd(act, b.test_mass, s, f);
  EXPECT_NEAR(component_asd(act, b.test_mass, single, f) / a0, (3.0 * 1.32) / (2.25 * 1.16), 1e-14);
  EXPECT_NEAR(component_asd(act, b.test_mass, dbl, f) / a0, (3.0 * 1.47) / (2.25 * 1.16), 1e-14);
  EXPECT_NEAR(component_asd(act, b.test_mass, dense, f) / a0, 3.7, 1e-14);
  EXPECT_DOUBLE_EQ(component_asd(find(b, "thermal"), b.test_mass, dbl, f),
                   component_asd(find(b, "thermal"), b.test_mass, s, f));
  // the totals of the three shapes are ordered above 1 mHz (paper's figure)
  EXPECT_LT(total_asd(b, s, f, 0), total_asd(b, single, f, 0));
  EXPECT_LT(total_asd(b, single, f, 0), total_asd(b, dbl, f, 0));
}

// Guards the readout dynamics: a = x_n ((2 pi f)^2 + omega^2), omega^2 = parasitic + 2 a/d.
// Reference: analytic, with the YAML's x_n = 1e-12 m/sqrt(Hz) (corner 1 mHz, p = 2), 6e-5 s^-2.
TEST(SgrsBudget, ReadoutThroughTestMassDynamics) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  const double f = 0.05, w = 2 * std::numbers::pi * f;
  const double omega2 = 6e-5 + 2.0 * 1.2634171338361855e-07 / 1e-3;
  const double x = 1e-12 * std::sqrt(1 + std::pow(1e-3 / f, 2));
  EXPECT_NEAR(component_asd(find(b, "optical_readout"), b.test_mass, standard(), f) / (x * (w * w + omega2)), 1.0, 1e-12);
}

// Guards the thermal shape (1e-10 m/s^2/sqrt(Hz) at 0.1 mHz, paper) and the total of all seven
// components of configs/instruments/sgrs.yaml. Reference: the documented formulas
// (docs/sensors.md) with the YAML's parameters evaluated independently in Python (GM =
// 3.986004418e14, R = 6378137 m, k_B and m_u of SI/CODATA 2018): at 1 mHz (thermal 1e-12
// dominates; actuation 1.516e-13, cross-coupling 1e-14) the root sum of squares is
// 1.0114805010248268e-12 m/s^2/sqrt(Hz); at 0.1 Hz (readout 3.951e-13 and actuation dominate)
// 4.233316719000225e-13 m/s^2/sqrt(Hz).
TEST(SgrsBudget, ThermalLevelAndTotalAgainstIndependentValues) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  EXPECT_NEAR(component_asd(find(b, "thermal"), b.test_mass, standard(), 1e-4), 1e-10, 1e-22);
  EXPECT_NEAR(total_asd(b, standard(), 1e-3, 0) / 1.0114805010248268e-12, 1.0, 1e-12);
  EXPECT_NEAR(total_asd(b, standard(), 1e-1, 0) / 4.233316719000225e-13, 1.0, 1e-12);
  const BudgetCurves c = evaluate(b, standard(), {1e-3, 1e-1});
  ASSERT_EQ(c.total[0].size(), 2u);
  EXPECT_NEAR(c.total[0][0] / 1.0114805010248268e-12, 1.0, 1e-12);
  EXPECT_NEAR(c.total[0][1] / 4.233316719000225e-13, 1.0, 1e-12);
  const std::vector<double> f = log_axis(1e-5, 1.0, 50);
  ASSERT_EQ(f.size(), 50u);
  EXPECT_NEAR(f.front(), 1e-5, 1e-20);
  EXPECT_NEAR(f[1] / f[0], std::pow(1e5, 1.0 / 49), 1e-14);
  EXPECT_NEAR(f.back(), 1.0, 1e-14);
}

// Guards the gas-damping term's pressure scaling ASD ~ sqrt(p) (Cavalleri et al. 2009) and its
// order: for the LISA Pathfinder test mass (46 mm, 1.928 kg, water, 293 K, no enhancement) at
// 1e-6 Pa the formula gives ~0.3 fm/s^2/sqrt(Hz), the infinite-volume value of that paper's
// order (a sanity band, not a precise reference).
TEST(SgrsBudget, BrownianScalesWithSqrtPressure) {
  Component c{"gas", "test", false, {true, true, true}, Brownian{1e-6, 293, 18.015 * 1.66053906660e-27, 1.0}};
  TestMass lpf;
  lpf.side_m = 0.046;
  lpf.density_kg_m3 = 1.928 / std::pow(0.046, 3);
  const double a1 = component_asd(c, lpf, standard(), 1e-3);
  std::get<Brownian>(c.model).pressure_pa = 4e-6;
  EXPECT_NEAR(component_asd(c, lpf, standard(), 1e-3) / a1, 2.0, 1e-12);
  EXPECT_GT(a1, 1e-16);
  EXPECT_LT(a1, 1e-15);
}

// Guards the orbit-file reader: means of the documented datasets, c_D fallback. Reference:
// the means of the values the test writes.
TEST(OrbitConditions, ReadsMeansFromOrbitFile) {
  const auto dir = test::temp_dir("orbit_conditions");
  const auto path = dir / "orbit.h5";
  io::Writer w(path, io::make_provenance("orbit", "test: 1\n"));
  namespace L = layout::orbit;
  w.write(layout::at(L::cross_section_area_m2, "A"), std::vector<double>{1.0, 1.2, 1.4, 1.6}, "m^2");
  w.write(layout::at(L::density_kg_m3, "A"), std::vector<double>{1e-12, 3e-12, 2e-12, 2e-12}, "kg/m^3");
  w.write(layout::at(L::height_m, "A"), std::vector<double>{480e3, 470e3, 460e3, 470e3}, "m");
  w.write(layout::at(L::mass_kg, "A"), std::vector<double>{609.014}, "kg");
  w.commit();
  const OrbitConditions o = read_orbit_file(path, "A", 3.0);
  EXPECT_NEAR(o.area_m2, 1.3, 1e-14);
  EXPECT_NEAR(o.density_kg_m3, 2e-12, 1e-26);
  EXPECT_NEAR(o.height_m, 470e3, 1e-8);
  EXPECT_NEAR(o.mass_kg, 609.014, 1e-12);
  EXPECT_EQ(o.c_d, 3.0);
  try {
    read_orbit_file(path, "B", 3.0);
    FAIL() << "satellite B is not in the file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(layout::at(L::cross_section_area_m2, "B")), std::string::npos) << e.what();
  }
}

// Bad input: a negative ASD parameter is an InputError naming the key, the value and the file.
TEST(SgrsBudget, NegativeParameterIsClearError) {
  const std::string yaml =
      "components:\n"
      "  - kind: power_law\n"
      "    name: thermal\n"
      "    source: test\n"
      "    level_m_s2_rthz: -1.0e-10\n";
  try {
    const config::Node n = config::Node::from_string(yaml, "bad_sgrs.yaml");
    read_sgrs(n);
    FAIL() << "negative level accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_sgrs.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("level_m_s2_rthz"), std::string::npos) << m;
    EXPECT_NE(m.find("-1"), std::string::npos) << m;
  }
}

// Bad input: an unknown component kind and an unknown key are errors naming them.
TEST(SgrsBudget, UnknownKindAndKeyAreErrors) {
  EXPECT_THROW(read_sgrs(config::Node::from_string("components:\n  - {kind: magic, name: x, source: y}\n", "k.yaml")),
               InputError);
  EXPECT_THROW(read_sgrs(config::Node::from_string(
                   "components:\n  - {kind: actuation, name: x, source: y, relative_noise: 1}\n", "k.yaml")),
               InputError);
}

// Bad input: an empty frequency axis is refused (not an empty result).
TEST(SgrsBudget, EmptyFrequencyAxisIsRefused) {
  const SgrsBudget b = load_sgrs(sgrs_yaml);
  EXPECT_THROW(evaluate(b, standard(), {}), PreconditionError);
  EXPECT_THROW(log_axis(1e-5, 1.0, 1), PreconditionError);
  EXPECT_THROW(log_axis(1.0, 1e-5, 10), PreconditionError);
}

}  // namespace
}  // namespace graceloop::sensors
