#include "sensors/orbit_conditions.hpp"

#include <cmath>
#include <numeric>

#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "core/constants.hpp"
#include "platform/platform.hpp"

namespace graceloop::sensors {

OrbitConditions read_orbit_conditions(const config::Node& n) {
  OrbitConditions o;
  o.density_kg_m3 = n.get<double>("density_kg_m3", 1.0e-12, "kg/m^3",
                                  "mean air density rho(h) (assumption until Harris-Priester/the orbit file gives it)",
                                  config::positive);
  o.height_m = n.get<double>("height_m", 470.0e3, "m", "mean altitude h (GRACE, January 2008)", config::positive);
  o.area_m2 = n.get<double>("area_m2", 1.16, "m^2", "mean cross-sectional area A_SC (paper: 1.16 standard)",
                            config::positive);
  o.mass_kg = n.get<double>("mass_kg", constants::standard_shape::mass_kg, "kg", "satellite mass M (GRACE-FO standard shape)", config::positive);
  o.c_d = n.get<double>("c_d", constants::standard_shape::c_d, "1", "drag coefficient c_D (paper: 2.25 standard, 3.0 panels)", config::positive);
  o.compensated_m_s2 = n.get<double>("compensated_m_s2", 0.0, "m/s^2",
                                     "RMS along-track acceleration left by drag compensation, which the actuation balances "
                                     "instead of the drag (0: free flight; the orbit file gives it)",
                                     config::non_negative);
  return o;
}

namespace {

double mean_of(const io::Reader& r, const std::string& name) {
  if (!r.has(name)) throw InputError({r.path().string(), 0, name}, "orbit file has no dataset " + name);
  const io::Dataset d = r.read(name);
  if (d.values.empty()) throw InputError({r.path().string(), 0, name}, "dataset " + name + " is empty");
  const double m = std::accumulate(d.values.begin(), d.values.end(), 0.0) / static_cast<double>(d.values.size());
  if (!std::isfinite(m) || m <= 0)
    throw InputError({r.path().string(), 0, name}, "mean of " + name + " is " + std::to_string(m) + ", expected > 0");
  return m;
}

}  // namespace

OrbitConditions read_orbit_file(const std::filesystem::path& file, const std::string& satellite,
                                double c_d_fallback) {
  const io::Reader r(file);
  r.require_complete();
  namespace L = layout::orbit;
  OrbitConditions o;
  o.area_m2 = mean_of(r, layout::at(L::cross_section_area_m2, satellite));
  o.density_kg_m3 = mean_of(r, layout::at(L::density_kg_m3, satellite));
  o.height_m = mean_of(r, layout::at(L::height_m, satellite));
  o.mass_kg = mean_of(r, layout::at(L::mass_kg, satellite));
  const std::string c_d = layout::at(L::c_d, satellite);  // the orbit stage writes it; older files may lack it
  o.c_d = r.has(c_d) ? mean_of(r, c_d) : c_d_fallback;
  const std::string object = layout::at(L::platform.object, satellite);
  const std::string compensated = platform::mode_name(platform::Mode::drag_compensated);
  if (r.has_attribute(object, L::platform.name) && r.attribute(object, L::platform.name) == compensated)
    o.compensated_m_s2 = mean_of(r, layout::at(L::along_track_rms_m_s2, satellite));
  return o;
}

double circular_speed_m_s(double height_m) { return std::sqrt(constants::gm_earth_iers2010_tcg_m3_s2 / (constants::earth_equatorial_radius_grs80_m + height_m)); }

double balanced_acceleration_m_s2(const OrbitConditions& o) {
  return o.compensated_m_s2 > 0 ? o.compensated_m_s2 : drag_acceleration_m_s2(o);
}

double drag_acceleration_m_s2(const OrbitConditions& o) {
  const double v = circular_speed_m_s(o.height_m);
  return 0.5 * o.density_kg_m3 * v * v * o.c_d * o.area_m2 / o.mass_kg;
}

}  // namespace graceloop::sensors
