#include "frames/earth_rotation.hpp"

#include <erfa.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/lagrange.hpp"
#include "frames/subdaily_eop.hpp"

namespace graceloop::frames {

namespace {

Eigen::Matrix3d to_eigen(const double m[3][3]) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

/// Rotation about z by angle a (the R3 of IERS Conventions eq. 5.1) and its derivative d/da.
Eigen::Matrix3d r3(double a) {
  Eigen::Matrix3d m;
  m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
  return m;
}
Eigen::Matrix3d dr3(double a) {
  Eigen::Matrix3d m;
  m << -std::sin(a), std::cos(a), 0, -std::cos(a), -std::sin(a), 0, 0, 0, 0;
  return m;
}

/// Q^T (GCRS -> CIRS, from CIP X, Y and s) and W^T (TIRS -> ITRS, from polar motion and s').
struct SlowParts {
  Eigen::Matrix3d c2i, pom;
};

SlowParts slow_parts(double x, double y, double s, const time::TimeTT& tt, const EopValues& eop) {
  double rc2i[3][3], rpom[3][3];
  eraC2ixys(x, y, s, rc2i);
  eraPom00(eop.xp_rad, eop.yp_rad, eraSp00(tt.jd1(), tt.jd2()), rpom);
  return {to_eigen(rc2i), to_eigen(rpom)};
}

/// R = W^T R3(ERA) Q^T with its derivative: the fast part from the rotation rate, the slow
/// parts (precession-nutation, polar motion: ~1e-7 of the rate) by central differences of
/// `before` and `after`, taken `h_s` seconds either side.
EarthRotation assemble(const SlowParts& now, const SlowParts& before, const SlowParts& after, double h_s,
                       const time::TimeUT1& ut1, const EopValues& eop) {
  EarthRotation out;
  out.era_rad = eraEra00(ut1.jd1(), ut1.jd2());
  out.omega_rad_s = constants::earth_rotation_rate_rad_s * (1.0 - eop.lod_s / time::seconds_per_day);
  out.xp_rad = eop.xp_rad, out.yp_rad = eop.yp_rad;
  Eigen::Matrix3d rot = r3(out.era_rad);
  out.R_itrf_gcrf = now.pom * rot * now.c2i;
  Eigen::Matrix3d dc2i = (after.c2i - before.c2i) / (2 * h_s), dpom = (after.pom - before.pom) / (2 * h_s);
  out.dR_itrf_gcrf = now.pom * dr3(out.era_rad) * now.c2i * out.omega_rad_s + dpom * rot * now.c2i +
                     now.pom * rot * dc2i;
  return out;
}

constexpr double slow_step_s = 60.0;

/// The slow parts at tt with EOP e, from the full series.
SlowParts exact_parts(const time::TimeTT& tt, const EopValues& e) {
  double x = 0, y = 0;
  eraXy06(tt.jd1(), tt.jd2(), &x, &y);
  x += e.dx_rad;
  y += e.dy_rad;
  return slow_parts(x, y, eraS06(tt.jd1(), tt.jd2(), x, y), tt, e);
}

}  // namespace

EarthRotation earth_rotation(const time::TimeTT& tt, const time::TimeUT1& ut1, const EopValues& eop) {
  // Constant EOP over +-60 s: their rates enter only through the caller's EOP series.
  return assemble(exact_parts(tt, eop), exact_parts(tt.plus_seconds(-slow_step_s), eop),
                  exact_parts(tt.plus_seconds(slow_step_s), eop), slow_step_s, ut1, eop);
}

EarthOrientation::EarthOrientation(EopSeries eop, bool subdaily_eop) : eop_(std::move(eop)), subdaily_(subdaily_eop) {}

namespace {
constexpr double subdaily_node_step_s = 900.0;
std::array<double, 3> subdaily_exact(const time::TimeTT& tt) {
  const SubdailyEop d = subdaily_eop(tt);
  return {d.dxp_rad, d.dyp_rad, d.dut1_s};
}
}  // namespace

EarthOrientation::EarthOrientation(EopSeries eop, const time::TimeUTC& utc_start, const time::TimeUTC& utc_end,
                                   bool subdaily_eop, double node_step_s)
    : eop_(std::move(eop)), subdaily_(subdaily_eop) {
  // Nodes from 5 steps before the start to beyond the end (the 8-point stencil needs 3-4 either side).
  auto nodes = [&](double step_s, auto&& value) {
    Table t;
    t.step_s = step_s;
    t.start = time::to_tt(utc_start).plus_seconds(-5 * step_s);
    const double span_s = time::to_tt(utc_end).seconds_since(t.start);
    const auto n = static_cast<std::size_t>(std::ceil(span_s / step_s)) + 6;
    t.nodes.reserve(n);
    for (std::size_t k = 0; k < n; ++k) t.nodes.push_back(value(t.start.plus_seconds(static_cast<double>(k) * step_s)));
    return t;
  };
  cip_ = nodes(node_step_s, [](const time::TimeTT& tt) {
    double x = 0, y = 0;
    eraXy06(tt.jd1(), tt.jd2(), &x, &y);
    // s is tabulated as s + XY/2, the series part of eraS06 (IERS Conventions 2010 eq. 5.16).
    return std::array<double, 3>{x, y, eraS06(tt.jd1(), tt.jd2(), x, y) + 0.5 * x * y};
  });
  if (subdaily_) subdaily_table_ = nodes(subdaily_node_step_s, subdaily_exact);
}

std::optional<std::array<double, 3>> EarthOrientation::Table::at(const time::TimeTT& tt) const {
  if (nodes.size() < 8) return std::nullopt;
  const double u = tt.seconds_since(start) / step_s;
  const auto i0 = static_cast<long>(std::floor(u)) - 3;  // nodes i0 .. i0+7 around u
  if (i0 < 0 || static_cast<std::size_t>(i0 + 7) >= nodes.size()) return std::nullopt;
  std::array<double, 3> c{0, 0, 0};
  const auto weights = lagrange_weights<8>(u - static_cast<double>(i0));
  for (std::size_t a = 0; a < 8; ++a) {
    const auto& node = nodes[static_cast<std::size_t>(i0) + a];
    for (std::size_t j = 0; j < 3; ++j) c[j] += weights[a] * node[j];
  }
  return c;
}

std::array<double, 3> EarthOrientation::subdaily_terms(const time::TimeTT& tt) const {
  if (auto v = subdaily_table_.at(tt)) return *v;
  return subdaily_exact(tt);
}

EopValues EarthOrientation::eop_at(const time::TimeUTC& utc) const { return eop_at(utc, false); }

EopValues EarthOrientation::eop_at(const time::TimeUTC& utc, bool exact) const {
  EopValues e = eop_at_without_rate(utc, exact);
  if (!subdaily_) return e;
  // The LOD follows from the rate of the UT1 term (LOD = -86400 s d(UT1-TAI)/dt), by central
  // differences over +-60 s (error ~1e-5 of it).
  const time::TimeTT tt = time::to_tt(utc);
  constexpr double h_s = 60.0;
  auto ut1_term = [&](double dt_s) {
    const time::TimeTT t = tt.plus_seconds(dt_s);
    return (exact ? subdaily_exact(t) : subdaily_terms(t))[2];
  };
  e.lod_s -= (ut1_term(h_s) - ut1_term(-h_s)) / (2 * h_s) * time::seconds_per_day;
  return e;
}

EopValues EarthOrientation::eop_at_without_rate(const time::TimeUTC& utc, bool exact) const {
  EopValues e = eop_.at(utc);
  if (!subdaily_) return e;
  // IERS Conventions 2010 eq. 5.11.
  const time::TimeTT tt = time::to_tt(utc);
  const auto d = exact ? subdaily_exact(tt) : subdaily_terms(tt);
  e.xp_rad += d[0];
  e.yp_rad += d[1];
  e.ut1_minus_utc_s += d[2];
  return e;
}

EarthRotation EarthOrientation::at(const time::TimeUTC& utc) const {
  time::TimeTT tt = time::to_tt(utc);
  if (!cip_.at(tt.plus_seconds(-slow_step_s)) || !cip_.at(tt.plus_seconds(slow_step_s))) return exact(utc);
  auto parts = [&](double dt_s) {
    time::TimeTT t = tt.plus_seconds(dt_s);
    const auto cip = *cip_.at(t);
    // Only x_p, y_p, dX, dY enter the slow parts: no LOD needed here.
    EopValues e = eop_at_without_rate(utc.plus_seconds(dt_s), false);
    // dX, dY enter X and Y additively; s = (tabulated series part) - XY/2 as in eraS06.
    double x = cip[0] + e.dx_rad, y = cip[1] + e.dy_rad;
    return slow_parts(x, y, cip[2] - 0.5 * x * y, t, e);
  };
  EopValues e = eop_at(utc, false);
  return assemble(parts(0), parts(-slow_step_s), parts(slow_step_s), slow_step_s,
                  time::to_ut1(utc, e.ut1_minus_utc_s), e);
}

EarthRotation EarthOrientation::exact(const time::TimeUTC& utc) const {
  time::TimeTT tt = time::to_tt(utc);
  EopValues e = eop_at(utc, true);
  auto parts = [&](double dt_s) {
    return exact_parts(tt.plus_seconds(dt_s), eop_at_without_rate(utc.plus_seconds(dt_s), true));
  };
  return assemble(parts(0), parts(-slow_step_s), parts(slow_step_s), slow_step_s,
                  time::to_ut1(utc, e.ut1_minus_utc_s), e);
}

double gmst_rad(double mjd_ut1, const time::TimeTT& tt) { return eraGmst06(2400000.5, mjd_ut1, tt.jd1(), tt.jd2()); }

}  // namespace graceloop::frames
