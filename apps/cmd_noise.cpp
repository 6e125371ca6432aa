// `graceloop noise budget INSTRUMENT.yaml [--orbit orbit.h5]`: the SGRS noise budget (and
// optionally the LRI) on a log frequency axis, to HDF5, with a short table on stdout.
// `graceloop noise series SETTINGS.yaml -o noise.h5`: per satellite 3-axis accelerometer
// noise in SRF and the LRI range-acceleration noise, as Gaussian series with the budgets'
// ASDs; blocks are shared out among the ranks, the bits do not depend on how many.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>

#include "closed_loop.hpp"
#include "command.hpp"
#include "core/hash.hpp"
#include "stages.hpp"
#include "core/config.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "sensors/lri.hpp"
#include "sensors/noise.hpp"
#include "sensors/noise_file.hpp"
#include "sensors/settings.hpp"
#include "sensors/sgrs.hpp"

namespace {

using namespace graceloop;
using namespace graceloop::sensors;

struct BudgetOptions {
  std::string instrument, orbit_file, satellite = "A", lri, output = "noise_budget.h5";
  std::optional<double> area_m2, c_d, density_kg_m3, height_m, mass_kg, separation_m;
  double f_min = 1e-5, f_max = 1.0;
  int points = 400;
};

/// Orbit conditions: the instrument file's, replaced by an orbit file's means, then by options.
OrbitConditions conditions(const BudgetOptions& o, const SgrsBudget& b) {
  OrbitConditions c = o.orbit_file.empty() ? b.orbit : read_orbit_file(o.orbit_file, o.satellite, o.c_d.value_or(b.orbit.c_d));
  auto set = [](double& v, const std::optional<double>& opt, const char* name) {
    if (!opt) return;
    if (!(*opt > 0)) throw InputError({"command line", 0, name}, "value " + std::to_string(*opt) + " must be > 0");
    v = *opt;
  };
  set(c.area_m2, o.area_m2, "--area");
  set(c.c_d, o.c_d, "--cd");
  set(c.density_kg_m3, o.density_kg_m3, "--density");
  set(c.height_m, o.height_m, "--height");
  set(c.mass_kg, o.mass_kg, "--mass");
  return c;
}

std::vector<double> checked_axis(const BudgetOptions& o) {
  if (o.points < 2) throw InputError({"command line", 0, "--points"}, "frequency axis is empty: --points " +
                                     std::to_string(o.points) + ", expected >= 2");
  if (!(o.f_min > 0 && o.f_min < o.f_max))
    throw InputError({"command line", 0, "--f-min"}, "frequency axis is empty: need 0 < --f-min < --f-max, got " +
                     std::to_string(o.f_min) + " .. " + std::to_string(o.f_max));
  return log_axis(o.f_min, o.f_max, o.points);
}

/// The short table on stdout: conditions, actuation, ASD of each component at 0.1..100 mHz.
void print_table(const SgrsBudget& budget, const OrbitConditions& oc, const ActuationState& act,
                 const std::optional<LriModel>& lri, double separation) {
  std::printf("%s: A_SC %.3f m^2, c_D %.2f, rho %.3e kg/m^3, h %.1f km, M %.3f kg\n", budget.name.c_str(), oc.area_m2,
              oc.c_d, oc.density_kg_m3, oc.height_m / 1e3, oc.mass_kg);
  std::printf("%s %.3e m/s^2, actuation voltage %.2f V, electrostatic stiffness %.3e 1/s^2\n",
              oc.compensated_m_s2 > 0 ? "drag compensated, residual (RMS)" : "drag", act.drag_m_s2, act.voltage_v, act.stiffness_s2);
  std::printf("%-18s %12s %12s %12s %12s   [m/s^2/sqrt(Hz)]\n", "component", "0.1 mHz", "1 mHz", "10 mHz", "100 mHz");
  const double table_f[4] = {1e-4, 1e-3, 1e-2, 1e-1};
  for (const Component& c : budget.components) {
    std::printf("%-18s", c.name.c_str());
    for (double ft : table_f) std::printf(" %12.3e", component_asd(c, budget.test_mass, oc, ft));
    std::printf("\n");
  }
  for (int axis = 0; axis < (budget.axes_alike() ? 1 : 3); ++axis) {
    std::printf("%-18s", budget.axes_alike() ? "total" : (std::string("total ") + axis_names[axis]).c_str());
    for (double ft : table_f) std::printf(" %12.3e", total_asd(budget, oc, ft, axis));
    std::printf("\n");
  }
  if (lri) {
    std::printf("%-18s", "LRI range acc.");
    for (double ft : table_f) std::printf(" %12.3e", lri_acceleration_asd(*lri, separation, ft));
    std::printf("\n");
  }
}

/// The SGRS part of the noise budget file (layout::noise_budget).
void write_sgrs_budget(io::Writer& w, const std::vector<double>& f, const BudgetCurves& curves, const OrbitConditions& oc) {
  namespace B = layout::noise_budget;
  auto write = [&w](const layout::Dataset& d, const std::vector<double>& v) { w.write(layout::path(d), v, d.units, d.description); };
  auto attribute = [&w](const layout::Attribute& a, double value) { w.attribute(a.object, a.name, value); };
  write(B::frequency_hz, f);
  write(B::sgrs_total_asd, curves.total[0]);
  std::vector<double> axes(f.size() * 3);
  for (std::size_t i = 0; i < f.size(); ++i)
    for (int axis = 0; axis < 3; ++axis) axes[i * 3 + axis] = curves.total[axis][i];
  w.write(layout::path(B::sgrs_axis_total_asd), axes, {f.size(), 3}, B::sgrs_axis_total_asd.units, B::sgrs_axis_total_asd.description);
  for (std::size_t i = 0; i < curves.names.size(); ++i)
    w.write(layout::at(B::sgrs_component, curves.names[i]), curves.components[i], B::sgrs_component.units, curves.sources[i]);
  w.write_strings(layout::path(B::sgrs_component_names), curves.names, B::sgrs_component_names.description);
  w.write_strings(layout::path(B::sgrs_component_sources), curves.sources, B::sgrs_component_sources.description);
  attribute(B::drag_m_s2, curves.actuation.drag_m_s2);
  attribute(B::actuation_voltage_v, curves.actuation.voltage_v);
  attribute(B::electrostatic_stiffness_s2, curves.actuation.stiffness_s2);
  attribute(B::area_m2, oc.area_m2);
  attribute(B::c_d, oc.c_d);
  attribute(B::density_kg_m3, oc.density_kg_m3);
  attribute(B::height_m, oc.height_m);
  attribute(B::mass_kg, oc.mass_kg);
}

/// The LRI part of the noise budget file (layout::noise_budget), at `separation` [m].
void write_lri_budget(io::Writer& w, const LriCurves& lc, const LriModel& lri, double separation) {
  namespace B = layout::noise_budget;
  auto write = [&w](const layout::Dataset& d, const std::vector<double>& v) { w.write(layout::path(d), v, d.units, d.description); };
  write(B::lri_range_asd, lc.total_range_m_rthz);
  write(B::lri_range_acceleration_asd, lc.total_acceleration_m_s2_rthz);
  for (std::size_t i = 0; i < lc.names.size(); ++i)
    w.write(layout::at(B::lri_component, lc.names[i]), lc.range_m_rthz[i], B::lri_component.units, lri.sources[i]);
  w.attribute(B::separation_m.object, B::separation_m.name, separation);
}

int run_budget(const BudgetOptions& o, const parallel::Comm& world) {
  const std::vector<std::filesystem::path> inputs = {o.instrument, o.orbit_file, o.lri};
  io::check_outputs({{o.output}}, inputs, "-o");
  const config::Node node = config::Node::load_file(o.instrument);
  const SgrsBudget budget = read_sgrs(node);
  node.finish();
  const OrbitConditions oc = conditions(o, budget);
  const std::vector<double> f = checked_axis(o);
  const BudgetCurves curves = evaluate(budget, oc, f);
  if (curves.actuation.voltage_v > budget.test_mass.reference_voltage_v)
    spdlog::warn("actuation voltage {:.2f} V exceeds the reference voltage {:.2f} V", curves.actuation.voltage_v,
                 budget.test_mass.reference_voltage_v);
  std::optional<LriModel> lri;
  if (!o.lri.empty()) lri = load_lri(o.lri);
  const double separation = o.separation_m.value_or(lri ? lri->separation_m : 0.0);
  if (world.rank() != 0) return 0;

  std::string resolved = node.resolved_yaml() + budget.table_identities() + (lri ? lri->table_identities() : "");
  resolved += "\norbit_used: {density_kg_m3: " + std::to_string(oc.density_kg_m3) + ", height_m: " +
              std::to_string(oc.height_m) + ", area_m2: " + std::to_string(oc.area_m2) + ", mass_kg: " +
              std::to_string(oc.mass_kg) + ", c_d: " + std::to_string(oc.c_d) + "}\n";
  const io::OutputClaim claim({{o.output}}, inputs, "-o", "graceloop noise budget -o " + o.output);
  io::Writer w(o.output, io::make_provenance("noise-budget", resolved));
  write_sgrs_budget(w, f, curves, oc);
  if (lri) write_lri_budget(w, evaluate_lri(*lri, separation, f), *lri, separation);
  w.commit();

  print_table(budget, oc, curves.actuation, lri, separation);
  std::printf("wrote %s\n", o.output.c_str());
  return 0;
}

// ---- noise series ----

struct SeriesOptions {
  std::string settings, output = "noise.h5";
};

int run_series(const SeriesOptions& o, const parallel::Comm& world) {
  NoiseJob job;
  std::vector<std::filesystem::path> inputs;
  parallel::collective(world, [&] {
    job = noise_job(config::Node::load_file(o.settings), "");
    inputs = {o.settings, job.settings.accelerometer, job.settings.lri, job.settings.orbit.value_or("")};
    io::check_outputs({{o.output}}, inputs, "-o");
  });
  io::OutputClaim claim;
  parallel::collective(world, [&] {
    if (world.rank() == 0) claim = io::OutputClaim({{o.output}}, inputs, "-o", "graceloop noise series -o " + o.output);
  });
  write_noise(job, o.output, world);
  return 0;
}

/// One noise sample per epoch of the orbit file, as the orbit file states its epochs
/// (/time/t_tt_s: count and uniform step): (sampling_s, duration_s = count * step).
std::pair<double, double> sampling_of_orbit(const std::filesystem::path& orbit) {
  const io::Reader r(orbit);
  const std::string time = layout::path(layout::orbit::t_tt_s);
  const std::vector<hsize_t> dims = r.dims(time);
  if (dims.size() != 1 || dims[0] < 2) throw InputError({orbit.string(), 0, time}, "expected at least two epochs");
  const std::vector<double> t = r.read_slab(time, {0}, {2});
  const double step = t[1] - t[0];
  if (!(step > 0)) throw InputError({orbit.string(), 0, time}, "epochs not increasing");
  return {step, static_cast<double>(dims[0]) * step};
}

/// The noise stage: the scenario's `noise` section; name, sampling, span and the orbit file
/// come from the scenario's orbit file (its own epochs) unless the section sets them; before
/// the orbit exists (checking a plan), from the scenario's keys.
config::Node noise_section(const campaign::StageContext& c, const std::filesystem::path& orbit) {
  YAML::Node derived;
  derived["scenario"] = c.scenario.name;
  if (std::filesystem::exists(orbit)) {
    const auto [step_s, duration_s] = sampling_of_orbit(orbit);
    derived["sampling_s"] = step_s;
    derived["duration_s"] = duration_s;
    derived["orbit"] = std::filesystem::absolute(orbit).string();
  } else {
    // One sample per orbit epoch, both ends of the span included.
    const app::PlannedEpochs epochs = app::planned_epochs(c);
    derived["sampling_s"] = epochs.step_s;
    derived["duration_s"] = static_cast<double>(epochs.count) * epochs.step_s;
  }
  return app::section_with(c, "noise", derived);
}

campaign::StageOutcome noise_stage(const campaign::StageContext& c) {
  const std::filesystem::path out = c.directory / layout::run::noise.path, orbit = c.directory / layout::run::orbit.path;
  const bool with_orbit = std::filesystem::exists(orbit);
  const NoiseJob job = noise_job(noise_section(c, orbit), with_orbit ? app::input_identity({orbit}) : "");
  if (io::is_complete_output(out, sha256_hex(job.resolved), c.comm)) return {out, true};
  std::filesystem::create_directories(c.directory);
  write_noise(job, out, c.comm);
  return {out, false};
}

const int schemas = (config::register_schema({"scenario.noise", "The noise section of a scenario (or the top level of a `noise series` settings file); in a campaign, scenario, sampling_s, duration_s and orbit come from the scenario and its orbit stage",
                                              [](const config::Node& n) { read_noise_settings(n); }}),
                     config::register_schema({"instrument.sgrs", "An accelerometer noise budget (configs/instruments/sgrs.yaml)",
                                              [](const config::Node& n) { read_sgrs(n); }}),
                     config::register_schema({"instrument.lri", "A laser ranging interferometer noise model (configs/instruments/lri_2033.yaml)",
                                              [](const config::Node& n) { read_lri(n); }}),
                     0);

/// The up-front check of the noise stage: its keys, and its satellites against the orbit's.
app::StageRegistration stage("noise", noise_stage, [](const campaign::StageContext& c) {
  const NoiseJob job = noise_job(noise_section(c, c.directory / layout::run::orbit.path), "");
  check_satellites(job.settings, {layout::orbit::satellites.begin(), layout::orbit::satellites.end()},
                   "the scenario's orbit");
});

app::Registration reg("noise", "Instrument noise: SGRS/LRI budgets (budget) and noise time series (series)",
                      [](CLI::App& cmd) -> app::Action {
  cmd.require_subcommand(1);
  auto b = std::make_shared<BudgetOptions>();
  CLI::App* budget = cmd.add_subcommand("budget", "SGRS noise budget (components and total) on a log frequency axis");
  budget->add_option("instrument", b->instrument, "Accelerometer instrument YAML (configs/instruments/sgrs.yaml)")->required();
  budget->add_option("--orbit", b->orbit_file, "Orbit HDF5: mean area, density, height, mass of --satellite");
  budget->add_option("--satellite", b->satellite, "Satellite group in the orbit file");
  budget->add_option("--lri", b->lri, "LRI instrument YAML to add its range-acceleration noise");
  budget->add_option("--separation", b->separation_m, "LRI separation [m] (default: the LRI file's)");
  budget->add_option("--area", b->area_m2, "Override the cross-sectional area A_SC [m^2]");
  budget->add_option("--cd", b->c_d, "Override the drag coefficient c_D [1]");
  budget->add_option("--density", b->density_kg_m3, "Override the air density [kg/m^3]");
  budget->add_option("--height", b->height_m, "Override the altitude [m]");
  budget->add_option("--mass", b->mass_kg, "Override the satellite mass [kg]");
  budget->add_option("--f-min", b->f_min, "Lowest frequency [Hz]");
  budget->add_option("--f-max", b->f_max, "Highest frequency [Hz]");
  budget->add_option("--points", b->points, "Number of log-spaced frequencies");
  budget->add_option("-o,--output", b->output, "Output HDF5");
  auto s = std::make_shared<SeriesOptions>();
  CLI::App* series = cmd.add_subcommand("series", "Noise time series: 3-axis SGRS per satellite and LRI range acceleration");
  series->add_option("settings", s->settings, "Noise settings YAML (keys: docs/sensors.md)")->required();
  series->add_option("-o,--output", s->output, "Output HDF5");
  return [b, s, budget, series](const parallel::Comm& world) {
    if (budget->parsed()) return run_budget(*b, world);
    return run_series(*s, world);
  };
});

}  // namespace

namespace graceloop::app {

bool noise_to_file(const config::Node& settings, const std::filesystem::path& output, const parallel::Comm& world) {
  sensors::NoiseJob job;
  parallel::collective(world, [&] { job = sensors::noise_job(settings, ""); });
  if (io::is_complete_output(output, sha256_hex(job.resolved), world)) return true;
  sensors::write_noise(job, output, world);
  return false;
}

}  // namespace graceloop::app
