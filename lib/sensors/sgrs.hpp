// Noise budget of the simplified gravitational reference sensor (SGRS), the optical
// accelerometer of Leipner et al. (sec. 2.3; parameters after Davila Alvarez et al. 2022 and
// Kupriyanov et al. 2023): a list of acceleration noise components, each an amplitude spectral
// density [m/s^2/sqrt(Hz)] with its parameters and source from the instrument YAML; the total
// is their root sum of squares. Component kinds:
//   power_law  level * (f_ref/f)^exponent           (thermal drift like MicroSTAR; magnetic,
//                                                     charge, cross-coupling terms, flat)
//   readout    x_n(f) * ((2 pi f)^2 + omega^2)       optical displacement readout noise through
//              the test-mass dynamics (LISA Pathfinder: Delta g = x'' + omega^2 x, Armano et al.
//              2016, PRL 116:231101), with omega^2 = |parasitic stiffness| + the electrostatic
//              stiffness of the actuation, k/m = eps0 A_el V^2 / (m d^3) = 2 a_drag / d
//   actuation  2 a_drag (dV/V)(f)                    reference-voltage noise on the voltage that
//              balances drag (Leipner et al.: F = 1/2 eps0 A_el V^2/d^2, V from eq. for V)
//   brownian   sqrt(S_F)/m, S_F = p s^2 (1 + pi/8) sqrt(512 m0 k_B T / pi) * proximity
//              (gas damping of a cube, Cavalleri et al. 2009, PRL 103:140601; the enhancement
//              in a narrow housing, Dolesi et al. 2011, PRD 84:063007, as a factor)
//   user_asd   a table or an expression of f of the user's own (sensors/user_asd.hpp)
// Each component acts on the SRF axes of its `axes` (x, y, z: all three unless given), so
// that a budget may differ per axis; the total of an axis is the root sum of squares of its
// components.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/config.hpp"
#include "sensors/orbit_conditions.hpp"
#include "sensors/shape.hpp"
#include "sensors/user_asd.hpp"

namespace graceloop::sensors {

/// The cubic test mass and its electrode housing.
struct TestMass {
  double side_m = 0.04;               ///< cube side s [m]
  double density_kg_m3 = 19810;       ///< Au-Pt alloy density [kg/m^3]
  double gap_m = 1e-3;                ///< test mass to electrode gap d [m]
  double electrode_area_m2 = 8e-4;    ///< area A_el of the actuation electrode(s) on one axis [m^2]
  double reference_voltage_v = 10.0;  ///< reference voltage [V]
  double mass_kg() const { return side_m * side_m * side_m * density_kg_m3; }  ///< m [kg]
};

struct PowerLaw {
  double level = 0;     ///< ASD at f_ref [m/s^2/sqrt(Hz)]
  double f_ref_hz = 1;  ///< reference frequency [Hz]
  double exponent = 0;  ///< ASD ~ (f_ref/f)^exponent [1]
};
struct Readout {
  ShapedLevel displacement;         ///< displacement readout noise x_n(f) [m/sqrt(Hz)]
  double parasitic_stiffness_s2 = 0;  ///< |omega_p^2| of other stiffness sources [1/s^2]
  bool electrostatic_stiffness = true;  ///< add the actuation stiffness 2 a_drag / d
};
struct Actuation {
  ShapedLevel relative_voltage_noise;  ///< dV/V of the reference [1/sqrt(Hz)]
};
struct Brownian {
  double pressure_pa = 1e-6;       ///< residual gas pressure p [Pa]
  double temperature_k = 293;      ///< housing temperature T [K]
  double molecule_mass_kg = 0;     ///< mass m0 of a gas molecule [kg]
  double proximity_factor = 1;     ///< PSD enhancement by the narrow gap [1]
};

/// The SRF axes x, y, z (x along the line of sight, the axis the ranging sees).
inline constexpr std::array<const char*, 3> axis_names{"x", "y", "z"};

struct Component {
  std::string name;        ///< e.g. "actuation"
  std::string source;      ///< literature or "assumption: ..."
  bool assumption = false; ///< true where no source gives the value
  std::array<bool, 3> axes{true, true, true};  ///< the SRF axes it acts on
  std::variant<PowerLaw, Readout, Actuation, Brownian, UserAsd> model;
};

struct SgrsBudget {
  std::string name;
  TestMass test_mass;
  std::vector<Component> components;
  OrbitConditions orbit;  ///< default orbit conditions (from the YAML's `orbit` section)
  InputLocation components_location;  ///< the file and key of `components`, for later checks
  /// Whether every component acts on all three axes (then the axes share one budget).
  bool axes_alike() const;
  /// The identities of the components' table files, one comment line each (UserAsd::identity).
  std::string table_identities() const;
};

/// Reads an accelerometer instrument config (see configs/instruments/sgrs.yaml).
SgrsBudget read_sgrs(const config::Node& n);
/// Loads and reads a file, rejecting unknown keys.
SgrsBudget load_sgrs(const std::filesystem::path& file);

/// What the actuation has to do for given orbit conditions.
struct ActuationState {
  double drag_m_s2 = 0;       ///< along-track acceleration a the actuation balances: the drag, or what its compensation leaves [m/s^2]
  double voltage_v = 0;       ///< voltage V that balances it (Leipner et al.) [V]
  double stiffness_s2 = 0;    ///< electrostatic stiffness k/m = 2 a / d [1/s^2]
};
ActuationState actuation_state(const TestMass& tm, const OrbitConditions& o);

/// ASD of one component at f > 0 [m/s^2/sqrt(Hz)].
double component_asd(const Component& c, const TestMass& tm, const OrbitConditions& o, double f_hz);
/// Root sum of squares of the components on SRF axis `axis` (0 x, 1 y, 2 z) at f > 0 [m/s^2/sqrt(Hz)].
double total_asd(const SgrsBudget& b, const OrbitConditions& o, double f_hz, int axis);

/// The budget on a frequency axis.
struct BudgetCurves {
  std::vector<double> frequency_hz;               ///< [Hz]
  std::vector<std::string> names, sources;
  std::vector<std::vector<double>> components;    ///< per component, per frequency [m/s^2/sqrt(Hz)]
  std::array<std::vector<double>, 3> total;       ///< per SRF axis x, y, z, per frequency [m/s^2/sqrt(Hz)]
  ActuationState actuation;
};
/// Evaluates every component on the axis (PreconditionError when it is empty or not > 0).
BudgetCurves evaluate(const SgrsBudget& b, const OrbitConditions& o, const std::vector<double>& f_hz);

/// n log-spaced frequencies from f_min to f_max [Hz] (PreconditionError unless n >= 2 and
/// 0 < f_min < f_max).
std::vector<double> log_axis(double f_min_hz, double f_max_hz, int n);

}  // namespace graceloop::sensors
