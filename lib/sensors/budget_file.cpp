#include "sensors/budget_file.hpp"

#include <fmt/printf.h>

#include "io/layout.hpp"

namespace graceloop::sensors {

std::string budget_table(const SgrsBudget& budget, const OrbitConditions& oc, const ActuationState& act,
                         const std::optional<LriModel>& lri, double separation) {
  std::string out;
  out += fmt::sprintf("%s: A_SC %.3f m^2, c_D %.2f, rho %.3e kg/m^3, h %.1f km, M %.3f kg\n", budget.name.c_str(), oc.area_m2,
                      oc.c_d, oc.density_kg_m3, oc.height_m / 1e3, oc.mass_kg);
  out += fmt::sprintf("%s %.3e m/s^2, actuation voltage %.2f V, electrostatic stiffness %.3e 1/s^2\n",
                      oc.compensated_m_s2 > 0 ? "drag compensated, residual (RMS)" : "drag", act.drag_m_s2, act.voltage_v, act.stiffness_s2);
  out += fmt::sprintf("%-18s %12s %12s %12s %12s   [m/s^2/sqrt(Hz)]\n", "component", "0.1 mHz", "1 mHz", "10 mHz", "100 mHz");
  const double table_f[4] = {1e-4, 1e-3, 1e-2, 1e-1};
  for (const Component& c : budget.components) {
    out += fmt::sprintf("%-18s", c.name.c_str());
    for (double ft : table_f) out += fmt::sprintf(" %12.3e", component_asd(c, budget.test_mass, oc, ft));
    out += "\n";
  }
  for (int axis = 0; axis < (budget.axes_alike() ? 1 : 3); ++axis) {
    out += fmt::sprintf("%-18s", budget.axes_alike() ? "total" : (std::string("total ") + axis_names[axis]).c_str());
    for (double ft : table_f) out += fmt::sprintf(" %12.3e", total_asd(budget, oc, ft, axis));
    out += "\n";
  }
  if (lri) {
    out += fmt::sprintf("%-18s", "LRI range acc.");
    for (double ft : table_f) out += fmt::sprintf(" %12.3e", lri_acceleration_asd(*lri, separation, ft));
    out += "\n";
  }
  return out;
}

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

void write_lri_budget(io::Writer& w, const LriCurves& lc, const LriModel& lri, double separation) {
  namespace B = layout::noise_budget;
  auto write = [&w](const layout::Dataset& d, const std::vector<double>& v) { w.write(layout::path(d), v, d.units, d.description); };
  write(B::lri_range_asd, lc.total_range_m_rthz);
  write(B::lri_range_acceleration_asd, lc.total_acceleration_m_s2_rthz);
  for (std::size_t i = 0; i < lc.names.size(); ++i)
    w.write(layout::at(B::lri_component, lc.names[i]), lc.range_m_rthz[i], B::lri_component.units, lri.sources[i]);
  w.attribute(B::separation_m.object, B::separation_m.name, separation);
}

}  // namespace graceloop::sensors
