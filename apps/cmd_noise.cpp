// `graceloop noise budget INSTRUMENT.yaml [--orbit orbit.h5]`: the SGRS noise budget (and
// optionally the LRI) on a log frequency axis, to HDF5, with a short table on stdout.
// `graceloop noise series SETTINGS.yaml -o noise.h5`: per satellite 3-axis accelerometer
// noise in SRF and the LRI range-acceleration noise, as Gaussian series with the budgets'
// ASDs; blocks are shared out among the ranks, the bits do not depend on how many.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <optional>

#include "command.hpp"
#include "core/config.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "sensors/lri.hpp"
#include "sensors/noise.hpp"
#include "sensors/budget_file.hpp"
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

  std::printf("%s", budget_table(budget, oc, curves.actuation, lri, separation).c_str());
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
    inputs = {o.settings, job.spec.settings.accelerometer, job.spec.settings.lri, job.spec.settings.orbit.value_or("")};
    io::check_outputs({{o.output}}, inputs, "-o");
  });
  io::OutputClaim claim;
  parallel::collective(world, [&] {
    if (world.rank() == 0) claim = io::OutputClaim({{o.output}}, inputs, "-o", "graceloop noise series -o " + o.output);
  });
  write_noise(job, o.output, world);
  return 0;
}

const int schemas = (config::register_schema({"scenario.noise", "The noise section of a scenario (or the top level of a `noise series` settings file); in a campaign, scenario, sampling_s, duration_s and orbit come from the scenario and its orbit stage",
                                              [](const config::Node& n) { read_noise_settings(n); }}),
                     config::register_schema({"instrument.sgrs", "An accelerometer noise budget (configs/instruments/sgrs.yaml)",
                                              [](const config::Node& n) { read_sgrs(n); }}),
                     config::register_schema({"instrument.lri", "A laser ranging interferometer noise model (configs/instruments/lri_2033.yaml)",
                                              [](const config::Node& n) { read_lri(n); }}),
                     0);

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
