// Spherical-harmonic synthesis (see field.hpp).
#include "gravity/field.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/error.hpp"
#include "gravity/kernels.hpp"

namespace graceloop::gravity {

namespace {

using detail::HarmonicSeries;
using detail::tri;

using detail::kLanes;
using detail::padded;
using detail::weight_at;

/// An empty table for `outputs` outputs with Ebar up to degree lmax.
detail::WeightTable make_table(int outputs, const detail::Recurrence& rec, int lmax) {
  detail::WeightTable t;
  t.lmax = lmax;
  t.outputs = outputs;
  t.row.resize(static_cast<std::size_t>(lmax) + 2);
  std::size_t off = 0;
  for (int n = 0; n <= lmax; ++n) t.row[static_cast<std::size_t>(n)] = off, off += padded(n + 1);
  t.row[static_cast<std::size_t>(lmax) + 1] = off;
  t.stride = off;
  t.g.assign(2 * static_cast<std::size_t>(outputs) * off, 0.0);  // see weight_at()
  t.a.assign(off, 0.0), t.b.assign(off, 0.0);
  for (int n = 0; n <= lmax; ++n)
    for (int m = 0; m < n; ++m) {
      const std::size_t at = t.row[static_cast<std::size_t>(n)] + static_cast<std::size_t>(m);
      t.a[at] = rec.a(n, m), t.b[at] = rec.b(n, m);
    }
  return t;
}

/// Writes the weights of one series as output q of the table.
void fill(detail::WeightTable& t, int q, const HarmonicSeries& f) {
  for (int n = 0; n <= std::min(f.degree, t.lmax); ++n)
    for (int m = 0; m <= n; ++m) {
      const std::size_t at = weight_at(t.outputs, q, t.row[static_cast<std::size_t>(n)] + static_cast<std::size_t>(m));
      t.g[at] = f.k[tri(n, m)].real();
      t.g[at + kLanes] = f.k[tri(n, m)].imag();
    }
}

/// Per-thread scratch of the kernel, grown on first use only.
struct Scratch {
  std::vector<double> sre, sim, rows;
  std::vector<int> sexp;
  void fit(int lmax) {
    const std::size_t n = static_cast<std::size_t>(lmax) + 1;
    if (sre.size() < n) sre.resize(n), sim.resize(n), sexp.resize(n);
    const std::size_t r = 6 * (padded(lmax + 1) + kLanes);
    if (rows.size() < r) rows.resize(r);
  }
};

/// The kernel's view of a table.
detail::TableView view(const detail::WeightTable& t, const detail::Recurrence& rec) {
  return {t.lmax, t.row.data(), t.g.data(), t.a.data(), t.b.data(), rec.c_data()};
}

/// This thread's scratch for a table of degree lmax.
detail::Workspace workspace(int lmax) {
  thread_local Scratch s;
  s.fit(lmax);
  return {s.sre.data(), s.sim.data(), s.sexp.data(), s.rows.data()};
}

}  // namespace

SphericalHarmonicField::SphericalHarmonicField(const Coefficients& cf, Outputs outputs, Isa isa)
    : degree_(cf.degree),
      gm_m3_s2_(cf.gm_m3_s2),
      radius_m_(cf.radius_m),
      rec_(cf.degree + 2),
      kernels_(&detail::kernels(isa)) {
  GRACELOOP_REQUIRE(cf.degree >= 0 && cf.c.size() == tri(cf.degree, cf.degree) + 1 && cf.s.size() == cf.c.size(),
                    "coefficient arrays must hold degree 0..N in triangular order");
  GRACELOOP_REQUIRE(cf.gm_m3_s2 > 0 && cf.radius_m > 0, "GM and R must be positive");
  min_radius_m_ = radius_m_ * std::exp2(-900.0 / (degree_ + 3));
  // U = GM/R sum Re[(Cbar - i Sbar) Ebar_nm]
  HarmonicSeries u{degree_, std::vector<std::complex<double>>(cf.c.size())};
  for (std::size_t k = 0; k < cf.c.size(); ++k) u.k[k] = gm_m3_s2_ / radius_m_ * std::complex<double>(cf.c[k], -cf.s[k]);
  using detail::Axis;
  const HarmonicSeries ax = detail::derivative(u, Axis::x, radius_m_);
  const HarmonicSeries ay = detail::derivative(u, Axis::y, radius_m_);
  const HarmonicSeries az = detail::derivative(u, Axis::z, radius_m_);
  acc_ = make_table(4, rec_, degree_ + 1);
  const HarmonicSeries* first[4] = {&u, &ax, &ay, &az};
  for (int q = 0; q < 4; ++q) fill(acc_, q, *first[q]);
  if (outputs == Outputs::acceleration) return;
  full_ = make_table(10, rec_, degree_ + 2);
  for (int q = 0; q < 4; ++q) fill(full_, q, *first[q]);
  // T_xx, T_xy, T_xz, T_yy, T_yz, T_zz: derivative rules applied twice
  const std::pair<const HarmonicSeries*, Axis> second[6] = {{&ax, Axis::x}, {&ax, Axis::y}, {&ax, Axis::z},
                                                            {&ay, Axis::y}, {&ay, Axis::z}, {&az, Axis::z}};
  for (int q = 0; q < 6; ++q) fill(full_, 4 + q, detail::derivative(*second[q].first, second[q].second, radius_m_));
}

namespace {
detail::PointTerms checked_terms(const Eigen::Vector3d& r, double radius_m, double min_radius_m) {
  GRACELOOP_REQUIRE(r.allFinite() && r.norm() >= min_radius_m, "point must be finite and not deep inside the Earth");
  return detail::point_terms(r.x(), r.y(), r.z(), radius_m);
}
}  // namespace

PotentialAcceleration SphericalHarmonicField::potential_acceleration(const Eigen::Vector3d& r_itrf_m) const {
  const auto terms = checked_terms(r_itrf_m, radius_m_, min_radius_m_);
  double o[4];
  kernels_->acceleration(view(acc_, rec_), terms, workspace(acc_.lmax), o);
  return {o[0], {o[1], o[2], o[3]}};
}

GravityGradient SphericalHarmonicField::gravity_gradient(const Eigen::Vector3d& r_itrf_m) const {
  GRACELOOP_REQUIRE(full_.outputs == 10, "field built with Outputs::acceleration has no gradient tensor");
  const auto terms = checked_terms(r_itrf_m, radius_m_, min_radius_m_);
  double o[10];
  kernels_->gradient(view(full_, rec_), terms, workspace(full_.lmax), o);
  GravityGradient out{o[0], {o[1], o[2], o[3]}, Eigen::Matrix3d()};
  out.gradient_itrf_1_s2 << o[4], o[5], o[6], o[5], o[7], o[8], o[6], o[8], o[9];
  return out;
}

namespace {
/// Doubles of rows 0..rows of a table.
std::size_t prefix_size(const detail::WeightTable& t, int rows) {
  return 2 * static_cast<std::size_t>(t.outputs) * t.row[static_cast<std::size_t>(rows) + 1];
}

/// alpha_plus, alpha_minus, alpha_z (solid.hpp) for n <= lmax in triangular order: values of
/// (n, m) only, computed once per thread and grown on demand (the derivative rules' sqrt
/// would otherwise dominate a correction's weights).
struct Alphas {
  std::vector<double> plus, minus, z;
  int lmax = -1;
};
const Alphas& alphas(int lmax) {
  thread_local Alphas a;
  if (lmax > a.lmax) {
    const std::size_t size = tri(lmax, lmax) + 1;
    a.plus.resize(size), a.minus.resize(size), a.z.resize(size);
    for (int n = a.lmax + 1; n <= lmax; ++n)
      for (int m = 0; m <= n; ++m) {
        const std::size_t k = tri(n, m);
        a.plus[k] = detail::alpha_plus(n, m), a.minus[k] = m >= 1 ? detail::alpha_minus(n, m) : 0.0, a.z[k] = detail::alpha_z(n, m);
      }
    a.lmax = lmax;
  }
  return a;
}
}  // namespace

void SphericalHarmonicField::add_weights(const Coefficients& delta, int rows, std::vector<double>& g) const {
  // The weights of U = GM/R sum Re[(C - iS) Ebar] and of its x, y, z derivatives (the rules of
  // detail::derivative, fused, written into the acceleration table's layout): coefficient
  // (n, m) enters U's row n and the acceleration rows n + 1.
  using C = std::complex<double>;
  const int degree = std::min({delta.degree, degree_, rows});
  GRACELOOP_REQUIRE(delta.c.size() >= tri(degree, degree) + 1 && delta.s.size() == delta.c.size(),
                    "a coefficient correction must hold degree 0..N in triangular order");
  const Alphas& al = alphas(degree);
  auto add = [&](int q, int n, int m, C w) {
    if (n > rows) return;
    const std::size_t at = weight_at(4, q, acc_.row[static_cast<std::size_t>(n)] + static_cast<std::size_t>(m));
    g[at] += w.real(), g[at + kLanes] += w.imag();
  };
  const C half_over_i(0.0, -0.5);
  for (int n = 0; n <= degree; ++n)
    for (int m = 0; m <= n; ++m) {
      const std::size_t i = tri(n, m);
      if (delta.c[i] == 0.0 && delta.s[i] == 0.0) continue;
      const C u = gm_m3_s2_ / radius_m_ * C(delta.c[i], -delta.s[i]), k = u / radius_m_;
      add(0, n, m, u);
      add(3, n + 1, m, -al.z[i] * k);
      const C kp[2] = {0.5 * k, half_over_i * k}, km[2] = {0.5 * k, -half_over_i * k};  // x, y: weights on D+ E, D- E
      for (int q = 0; q < 2; ++q) {
        add(1 + q, n + 1, m + 1, -al.plus[i] * kp[q]);
        if (m >= 1) add(1 + q, n + 1, m - 1, al.minus[i] * km[q]);
        else add(1 + q, n + 1, 1, -al.plus[i] * std::conj(km[q]));
      }
    }
}

WeightPrefix SphericalHarmonicField::corrected(const Coefficients& delta) const {
  WeightPrefix p;
  p.rows = std::min(delta.degree, degree_) + 1;
  p.g.assign(acc_.g.begin(), acc_.g.begin() + static_cast<std::ptrdiff_t>(prefix_size(acc_, p.rows)));
  add_weights(delta, p.rows, p.g);
  return p;
}

PotentialAcceleration SphericalHarmonicField::potential_acceleration(const Eigen::Vector3d& r_itrf_m, const WeightPrefix& prefix) const {
  GRACELOOP_REQUIRE(prefix.rows >= 0 && prefix.rows <= acc_.lmax && prefix.g.size() == prefix_size(acc_, prefix.rows),
                    "a weight prefix must come from this field's corrected()");
  const auto terms = checked_terms(r_itrf_m, radius_m_, min_radius_m_);
  const detail::PrefixView pre{prefix.g.data(), prefix.g.data(), prefix.rows, 0.0};
  double o[4];
  kernels_->acceleration_tv(view(acc_, rec_), pre, terms, workspace(acc_.lmax), o);
  return {o[0], {o[1], o[2], o[3]}};
}

PotentialAcceleration SphericalHarmonicField::potential_acceleration(const Eigen::Vector3d& r_itrf_m, const WeightPrefix& base,
                                                                   const WeightPrefix& rate, double w) const {
  GRACELOOP_REQUIRE(base.rows >= 0 && base.rows <= acc_.lmax && base.g.size() == prefix_size(acc_, base.rows) && rate.rows == base.rows &&
                        rate.g.size() == base.g.size(),
                    "interpolated weight prefixes must come from this field's corrected(), with equal rows");
  const auto terms = checked_terms(r_itrf_m, radius_m_, min_radius_m_);
  const detail::PrefixView pre{base.g.data(), rate.g.data(), base.rows, w};
  double o[4];
  kernels_->acceleration_tv(view(acc_, rec_), pre, terms, workspace(acc_.lmax), o);
  return {o[0], {o[1], o[2], o[3]}};
}

TimeVariableField::TimeVariableField(const IcgemModel& model, double epoch_mjd_tt, double step_s, double t_begin_s,
                                     double t_end_s, Isa isa)
    : model_(model),
      epoch_mjd_tt_(epoch_mjd_tt),
      step_s_(step_s),
      tv_degree_(model.time_variable_degree()),
      first_node_(0),
      static_(model.at_epoch_mjd_tt(epoch_mjd_tt), SphericalHarmonicField::Outputs::acceleration, isa) {
  GRACELOOP_REQUIRE(std::isfinite(epoch_mjd_tt), "time-variable field: the epoch must be finite");
  GRACELOOP_REQUIRE(step_s > 0 && std::isfinite(step_s), "time-variable field: the node step must be > 0 s");
  GRACELOOP_REQUIRE(std::isfinite(t_begin_s) && std::isfinite(t_end_s) && t_begin_s <= t_end_s,
                    "time-variable field: the span must be finite with begin <= end");
  first_node_ = static_cast<long>(std::floor(t_begin_s / step_s));
  const long last_node = static_cast<long>(std::floor(t_end_s / step_s)) + 1;
  intervals_ = static_cast<std::size_t>(last_node - first_node_);
  if (tv_degree_ < 0) return;
  // Acceleration rows n depend on the coefficients of degree n - 1 (and the potential's on
  // degree n): rows 0 .. L + 1 carry the time variation of degrees 0 .. L.
  rows_ = std::min(tv_degree_ + 1, static_.acc_.lmax);
  const int truncate = std::min(rows_, static_.degree());
  prefix_ = 2 * static_cast<std::size_t>(static_.acc_.outputs) * static_.acc_.row[static_cast<std::size_t>(rows_) + 1];
  auto prefix_at = [&](long k) {
    Coefficients c = model.at_epoch_mjd_tt(epoch_mjd_tt + static_cast<double>(k) * step_s / 86400.0);
    Coefficients low = c;
    low.degree = truncate;
    low.c.resize(tri(truncate, truncate) + 1), low.s.resize(low.c.size());
    low.sigma_c.clear(), low.sigma_s.clear();
    const SphericalHarmonicField f(low, SphericalHarmonicField::Outputs::acceleration, isa);
    return std::vector<double>(f.acc_.g.begin(), f.acc_.g.begin() + static_cast<std::ptrdiff_t>(prefix_));
  };
  base_.resize(intervals_ * prefix_), rate_.resize(intervals_ * prefix_);
  std::vector<double> next = prefix_at(first_node_);
  for (std::size_t j = 0; j < intervals_; ++j) {
    const std::vector<double> here = std::move(next);
    next = prefix_at(first_node_ + static_cast<long>(j) + 1);
    for (std::size_t i = 0; i < prefix_; ++i) base_[j * prefix_ + i] = here[i], rate_[j * prefix_ + i] = next[i] - here[i];
  }
}

std::pair<std::size_t, double> TimeVariableField::interval(double t_s) const {
  const double k = std::floor(t_s / step_s_);
  const double j = k - static_cast<double>(first_node_);
  GRACELOOP_REQUIRE(std::isfinite(t_s) && j >= 0 && j < static_cast<double>(intervals_),
                    "time-variable field evaluated at t = " + std::to_string(t_s) + " s, outside its span " +
                        std::to_string(static_cast<double>(first_node_) * step_s_) + " .. " +
                        std::to_string(static_cast<double>(first_node_ + static_cast<long>(intervals_)) * step_s_) + " s");
  return {static_cast<std::size_t>(j), (t_s - k * step_s_) / step_s_};
}

PotentialAcceleration TimeVariableField::potential_acceleration(double t_s, const Eigen::Vector3d& r_itrf_m) const {
  const auto [j, w] = interval(t_s);
  if (rows_ < 0) return static_.potential_acceleration(r_itrf_m);
  const auto terms = checked_terms(r_itrf_m, static_.radius_m_, static_.min_radius_m_);
  const detail::PrefixView pre{base_.data() + j * prefix_, rate_.data() + j * prefix_, rows_, w};
  double o[4];
  static_.kernels_->acceleration_tv(view(static_.acc_, static_.rec_), pre, terms, workspace(static_.acc_.lmax), o);
  return {o[0], {o[1], o[2], o[3]}};
}

Coefficients TimeVariableField::coefficients_at(double t_s) const {
  const auto [j, w] = interval(t_s);
  const long k = first_node_ + static_cast<long>(j);
  auto at = [&](long node) { return model_.at_epoch_mjd_tt(epoch_mjd_tt_ + static_cast<double>(node) * step_s_ / 86400.0); };
  Coefficients c = at(k);
  const Coefficients next = at(k + 1);
  for (std::size_t i = 0; i < c.c.size(); ++i) c.c[i] += w * (next.c[i] - c.c[i]), c.s[i] += w * (next.s[i] - c.s[i]);
  return c;
}

WeightPrefix TimeVariableField::corrected(double t_s, const Coefficients& delta) const {
  const auto [j, w] = interval(t_s);
  WeightPrefix p;
  p.rows = std::max(rows_, std::min(delta.degree, static_.degree()) + 1);
  p.g.assign(static_.acc_.g.begin(), static_.acc_.g.begin() + static_cast<std::ptrdiff_t>(prefix_size(static_.acc_, p.rows)));
  const double* base = base_.data() + j * prefix_;
  const double* rate = rate_.data() + j * prefix_;
  for (std::size_t i = 0; i < prefix_; ++i) p.g[i] = base[i] + w * rate[i];
  static_.add_weights(delta, p.rows, p.g);
  return p;
}

std::vector<std::complex<double>> solid_harmonics(const Eigen::Vector3d& r_m, double radius_m, int lmax) {
  GRACELOOP_REQUIRE(lmax >= 0 && r_m.allFinite() && r_m.norm() > 0 && radius_m > 0,
                    "solid_harmonics: lmax >= 0, a finite nonzero point and R > 0 expected");
  const detail::Recurrence rec(lmax);
  std::vector<double> v(tri(lmax, lmax) + 1), w(v.size());
  detail::solid_harmonics(rec, r_m.x(), r_m.y(), r_m.z(), radius_m, lmax, v, w, detail::kernels(active_isa()));
  std::vector<std::complex<double>> e(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) e[i] = {v[i], w[i]};
  return e;
}

}  // namespace graceloop::gravity

