// Spherical-harmonic synthesis (see field.hpp).
#include "gravity/field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstring>

#include "core/error.hpp"

namespace graceloop::gravity {

namespace {

using detail::HarmonicSeries;
using detail::tri;

constexpr int kLanes = 4;
std::size_t padded(int count) { return static_cast<std::size_t>((count + kLanes - 1) / kLanes * kLanes); }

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

/// Position of the real weight of output q at padded position `at` (= row offset + m): the
/// weights are interleaved per block of 4 orders, [Re G_0 (4), Im G_0 (4), Re G_1 (4), ...],
/// so that the kernel reads one stream. The imaginary weight is kLanes further.
std::size_t weight_at(int outputs, int q, std::size_t at) {
  return (at / kLanes * 2 * static_cast<std::size_t>(outputs) + 2 * static_cast<std::size_t>(q)) * kLanes + at % kLanes;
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

using detail::load4;
using detail::store4;
using detail::v4;

/// Weights that replace the rows 0..rows of a table: base + w rate (the time-variable field's
/// interval, see TimeVariableField), in the table's layout.
struct WeightPrefix {
  const double* base = nullptr;
  const double* rate = nullptr;
  int rows = -1;
  double w = 0;
};

/// out[q] = sum_{n<=lmax,k<=n} Re[G_q(n,k) Ebar_nk(point)] for the Q outputs of table t
/// (with TV, the weights of rows n <= pre.rows are pre.base + pre.w pre.rate instead).
/// Orders below the first extended-exponent sectorial run row by row, 4 orders per vector
/// (V and W rows of degrees n, n-1, n-2 in scratch; recursion and accumulation fused, the
/// accumulators in registers); the others column by column with rescaling (solid.hpp).
template <int Q, bool TV = false>
std::array<double, Q> synthesize(const detail::WeightTable& t, const detail::Recurrence& rec,
                                 const detail::PointTerms& p, const WeightPrefix& pre = {}) {
  thread_local Scratch s;
  const int lmax = t.lmax;
  s.fit(lmax);
  const int split = detail::sectorials(rec, p, lmax, s.sre, s.sim, s.sexp);
  const std::size_t width = padded(lmax + 1) + kLanes;
  double* v[3] = {s.rows.data(), s.rows.data() + width, s.rows.data() + 2 * width};
  double* w[3] = {s.rows.data() + 3 * width, s.rows.data() + 4 * width, s.rows.data() + 5 * width};
  std::fill(s.rows.begin(), s.rows.begin() + static_cast<std::ptrdiff_t>(6 * width), 0.0);
  const double* g = t.g.data();
  v4 acc[Q];
  for (int q = 0; q < Q; ++q) acc[q] = v4{0, 0, 0, 0};
  const v4 trho = v4{1, 1, 1, 1} * p.trho, rho2 = v4{1, 1, 1, 1} * p.rho2;
  const v4 lane = {0, 1, 2, 3};
  for (int n = 0; n <= lmax; ++n) {
    double* cv = v[n % 3];
    double* cw = w[n % 3];
    const double* pv = v[(n + 2) % 3];
    const double* pw = w[(n + 2) % 3];
    const double* ppv = v[(n + 1) % 3];
    const double* ppw = w[(n + 1) % 3];
    const std::size_t off = t.row[static_cast<std::size_t>(n)];
    const double* a = t.a.data() + off;
    const double* b = t.b.data() + off;
    const double* gn = g + off * 2 * Q;
    const int mrec = std::min(n, split);        // orders from the column recursion
    const int mlim = std::min(n + 1, split);    // orders summed in this row
    const int blocks = (mlim + kLanes - 1) / kLanes;
    const double sect_v = n < split ? s.sre[static_cast<std::size_t>(n)] : 0.0;
    const double sect_w = n < split ? s.sim[static_cast<std::size_t>(n)] : 0.0;
    for (int bi = 0; bi < blocks; ++bi) {
      const int m0 = bi * kLanes;
      // Holmes & Featherstone 2002 eq. 11 for solid harmonics, 4 orders at once
      const v4 fa = load4(a + m0) * trho, fb = load4(b + m0) * rho2;
      v4 cvv = fa * load4(pv + m0) - fb * load4(ppv + m0);
      v4 cww = fa * load4(pw + m0) - fb * load4(ppw + m0);
      if (bi == blocks - 1) {  // the sectorial (m = n) and orders beyond the split
        const v4 m = lane + static_cast<double>(m0);
        const v4 zero = {0, 0, 0, 0};
        cvv = m < static_cast<double>(mrec) ? cvv : (m == static_cast<double>(n) ? zero + sect_v : zero);
        cww = m < static_cast<double>(mrec) ? cww : (m == static_cast<double>(n) ? zero + sect_w : zero);
      }
      store4(cv + m0, cvv);
      store4(cw + m0, cww);
      if constexpr (TV) {
        if (n <= pre.rows) {
          const std::size_t at = (off + static_cast<std::size_t>(m0)) * 2 * Q;
          const double *bb = pre.base + at, *rb = pre.rate + at;
          const v4 wv = v4{1, 1, 1, 1} * pre.w;
          for (int q = 0; q < Q; ++q)
            acc[q] += (load4(bb + 8 * q) + wv * load4(rb + 8 * q)) * cvv -
                      (load4(bb + 8 * q + 4) + wv * load4(rb + 8 * q + 4)) * cww;
          continue;
        }
      }
      const double* gb = gn + static_cast<std::size_t>(m0) * 2 * Q;
      for (int q = 0; q < Q; ++q) acc[q] += load4(gb + 8 * q) * cvv - load4(gb + 8 * q + 4) * cww;
    }
  }
  std::array<double, Q> out{};
  for (int q = 0; q < Q; ++q) out[q] = (acc[q][0] + acc[q][1]) + (acc[q][2] + acc[q][3]);
  // Columns with extended-exponent sectorials (high orders near the poles).
  for (int m = split; m <= lmax; ++m) {
    const auto km = static_cast<std::size_t>(m);
    const double mr = s.sre[km], mi = s.sim[km];
    if (mr == 0.0 && mi == 0.0) continue;  // exactly on the axis: no contribution
    int e = s.sexp[km];
    double cr[Q] = {}, ci[Q] = {};
    double r1 = 1.0, r2 = 0.0;
    for (int n = m; n <= lmax; ++n) {
      const std::size_t at = t.row[static_cast<std::size_t>(n)] + km;
      if (n > m) {
        const double r0 = t.a[at] * p.trho * r1 - t.b[at] * p.rho2 * r2;
        r2 = r1, r1 = r0;
        if (std::abs(r1) > detail::kScaleUp) {
          r1 *= detail::kScaleDown, r2 *= detail::kScaleDown, e += detail::kScaleBits;
          for (int q = 0; q < Q; ++q) cr[q] *= detail::kScaleDown, ci[q] *= detail::kScaleDown;
        }
      }
      for (int q = 0; q < Q; ++q) {
        const std::size_t k = weight_at(Q, q, at);
        if (TV && n <= pre.rows) {
          cr[q] += (pre.base[k] + pre.w * pre.rate[k]) * r1, ci[q] += (pre.base[k + kLanes] + pre.w * pre.rate[k + kLanes]) * r1;
        } else {
          cr[q] += g[k] * r1, ci[q] += g[k + kLanes] * r1;
        }
      }
    }
    for (int q = 0; q < Q; ++q) out[q] += std::ldexp(cr[q] * mr - ci[q] * mi, e);
  }
  return out;
}

}  // namespace

SphericalHarmonicField::SphericalHarmonicField(const Coefficients& cf, Outputs outputs)
    : degree_(cf.degree), gm_m3_s2_(cf.gm_m3_s2), radius_m_(cf.radius_m), rec_(cf.degree + 2) {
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
  const auto o = synthesize<4>(acc_, rec_, checked_terms(r_itrf_m, radius_m_, min_radius_m_));
  return {o[0], {o[1], o[2], o[3]}};
}

GravityGradient SphericalHarmonicField::gravity_gradient(const Eigen::Vector3d& r_itrf_m) const {
  GRACELOOP_REQUIRE(full_.outputs == 10, "field built with Outputs::acceleration has no gradient tensor");
  const auto o = synthesize<10>(full_, rec_, checked_terms(r_itrf_m, radius_m_, min_radius_m_));
  GravityGradient out{o[0], {o[1], o[2], o[3]}, Eigen::Matrix3d()};
  out.gradient_itrf_1_s2 << o[4], o[5], o[6], o[5], o[7], o[8], o[6], o[8], o[9];
  return out;
}

TimeVariableField::TimeVariableField(const IcgemModel& model, double epoch_mjd_tt, double step_s, double t_begin_s,
                                     double t_end_s)
    : model_(model),
      epoch_mjd_tt_(epoch_mjd_tt),
      step_s_(step_s),
      tv_degree_(model.time_variable_degree()),
      first_node_(0),
      static_(model.at_epoch_mjd_tt(epoch_mjd_tt), SphericalHarmonicField::Outputs::acceleration) {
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
    const SphericalHarmonicField f(low, SphericalHarmonicField::Outputs::acceleration);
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
  const auto terms = checked_terms(r_itrf_m, static_.radius_m_, static_.min_radius_m_);
  if (rows_ < 0) {
    const auto o = synthesize<4>(static_.acc_, static_.rec_, terms);
    return {o[0], {o[1], o[2], o[3]}};
  }
  const WeightPrefix pre{base_.data() + j * prefix_, rate_.data() + j * prefix_, rows_, w};
  const auto o = synthesize<4, true>(static_.acc_, static_.rec_, terms, pre);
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

}  // namespace graceloop::gravity
