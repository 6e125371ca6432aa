// Mission lifetime (`graceloop lifetime`, issue 24): each satellite of a scenario propagated
// from its initial state until the mean geodetic height of a revolution falls below a floor, the
// span reaches max_years, or the drag compensation's tank is empty, at the fidelity a lifetime
// needs and no more:
//   - gravity: the scenario's field to degree and order `gravity_degree` (8), held at the epoch
//     (no time-variable terms, no tides);
//   - drag (and SRP) from the satellite's surface (its force table) at the nominal attitude, the
//     LoS frame towards a virtual partner at the scenario's initial separation along the orbit
//     (so that a lone satellite keeps the pair's pointing), with the scenario's density model
//     and its space weather: CSSI's file is observed to its last day, then daily and monthly
//     predictions (to 2044 in the shipped file); a run ends at the file's last month;
//   - Earth rotation: uniform at the nominal rate from the ERA of the epoch (UT1 = UTC), which
//     keeps local solar time, the density's phase, to 4e-3 deg per year;
//   - the fixed-step Adams method at `step_s` (30 s), no attitude dynamics, Sun and Moon off.
// A drag-compensated platform runs its loop (platform/platform.hpp) once per step, without
// thrust noise, its bandwidth kept within what the step samples (f_c T <= 0.25).
// The satellites run are `satellites` (both; a pair of one shape at one height may need only
// one: A and B of the paper's pair agree to 0.2 %).
// Every run is repeated with c_D times each sensitivity factor (0.8, 1.2: c_D is uncertain by
// tens of per cent, and a lifetime through a solar maximum is sensitive to it).
// The scenario's section `lifetime` holds the settings; other sections are the orbit stage's.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "dynamics/gravitation.hpp"
#include "dynamics/scenario.hpp"

namespace graceloop::lifetime {

struct Settings {
  double floor_height_m = 150e3;             ///< the run ends when a revolution's mean height is below it [m]
  double max_years = 25;                     ///< the longest run [a, 365.25 d]
  double step_s = 30;                        ///< propagator step [s]
  int gravity_degree = 8;                    ///< degree and order of the field [1]
  std::vector<double> c_d_factors{0.8, 1.2}; ///< sensitivity runs at c_D times these [1]
  bool srp = true;                           ///< include the scenario's SRP
  std::vector<std::string> satellites{"A", "B"}; ///< the satellites run, by name, in this order
  /// Reads the scenario's section `lifetime` (absent: the defaults).
  static Settings read(const config::Node& section);
};

enum class Reason { floor, max_years, propellant };
std::string reason_name(Reason r);

/// One satellite's run at one c_D.
struct Run {
  std::string satellite;
  double c_d_factor = 1;                          ///< [1]
  Reason reason = Reason::max_years;
  double end_t_s = 0;                             ///< TT s since the epoch [s]
  std::vector<double> revolution_t_s;             ///< middle of each complete revolution [s]
  std::vector<double> mean_height_m;              ///< its mean geodetic height [m]
  double propellant_used_kg = 0;                  ///< [kg]
  double mean_thrust_N = 0;                       ///< [N]
  long steps = 0;                                 ///< propagator steps [1]
  double wall_s = 0;                              ///< [s]
  double years() const;                           ///< end_t_s in Julian years [a]
};

/// What every run of a scenario shares, built once (the Sun and Moon table of 25 years alone
/// takes 9 s): the reduced field, the uniform rotation and the Sun and Moon over `span_s`, the
/// most a run may go (max_years, or less where the data end) [s], and the satellites' bodies.
class Span {
 public:
  Span(const dynamics::Scenario& scenario, const Settings& settings, double span_s);
  ~Span();
  Span(const Span&) = delete;
  Span& operator=(const Span&) = delete;
  double span_s() const { return span_s_; }
  const dynamics::Gravitation& gravitation() const { return *gravitation_; }
  /// The scenario's satellites with their surface models built (dynamics::build_bodies).
  const std::array<dynamics::SatelliteBody, 2>& bodies() const { return bodies_; }

 private:
  double span_s_;
  std::unique_ptr<const dynamics::Gravitation> gravitation_;
  std::array<dynamics::SatelliteBody, 2> bodies_;
};

/// The lifetime of satellite k (0: A, 1: B) of the scenario at c_D x factor, over the span.
Run propagate(const dynamics::Scenario& scenario, const Settings& settings, const Span& span, int k, double c_d_factor, bool progress);

/// The longest span the scenario's data allow from its epoch, at most max_years: the space
/// weather file's last day for an NRLMSISE-00 drag [s].
double span_limit_s(const dynamics::Scenario& scenario, const Settings& settings);

/// The one line per satellite of the command:
///   A end_utc=YYYY-MM-DDThh:mm:ss years=Y.YY reason=floor|max_years|propellant years_c_d_x0.80=.. reason_c_d_x0.80=..
std::string summary_line(const dynamics::Scenario& scenario, const Run& nominal, const std::vector<Run>& sensitivity);

/// What a lifetime depends on, as text: the scenario's resolved config and the settings and
/// span (the lifetime file's provenance config; its SHA-256 is the file's identity).
std::string configuration(const dynamics::Scenario& scenario, const Settings& settings, double span_s);

/// Writes the lifetime file (layout::lifetime): per satellite the nominal run and its sensitivity.
void write_lifetime_file(const std::filesystem::path& output, const dynamics::Scenario& scenario, const Settings& settings,
                         double span_s, const std::vector<Run>& nominal, const std::vector<std::vector<Run>>& sensitivity);

}  // namespace graceloop::lifetime
