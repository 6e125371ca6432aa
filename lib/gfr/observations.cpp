#include "gfr/observations.hpp"

#include <algorithm>
#include <memory>

#include "core/error.hpp"
#include "parallel/block_cyclic.hpp"

namespace graceloop::gfr {

std::string to_string(FunctionalModel m) {
  return m == FunctionalModel::gradient_only ? "gradient_only" : "with_centrifugal";
}

GradientBasis gravity_basis(double gm_m3_s2, double radius_m, int nmax) {
  auto kernel = std::make_shared<const gravity::BasisGradient>(gm_m3_s2, radius_m, nmax);
  return {nmax,
          [kernel](const Eigen::Vector3d& r, const Eigen::Vector3d& e, std::span<double> dc, std::span<double> ds) {
            kernel->projected(r, e, dc, ds);
          },
          [gm_m3_s2, radius_m](int degree) { return gravity_basis(gm_m3_s2, radius_m, degree); }};
}

namespace {
Coefficients to_gfr(const gravity::Coefficients& c) {
  Coefficients f = Coefficients::zero(c.gm_m3_s2, c.radius_m, c.degree);
  for (int n = 0; n <= c.degree; ++n)
    for (int m = 0; m <= n; ++m) {
      f.c[tri(n, m)] = c.cnm(n, m);
      f.s[tri(n, m)] = c.snm(n, m);
    }
  return f;
}
}  // namespace

Coefficients reference_from_icgem(const gravity::IcgemModel& model) { return to_gfr(model.static_part()); }

Reference reference_for_orbit(const gravity::IcgemModel& model, const PairOrbit& orbit) {
  const std::string& mode = orbit.gravity_time_variable;
  if (!model.time_variable() || !orbit.epoch_mjd_tt || orbit.t_tt_s.empty() || (mode != "interpolated" && mode != "epoch"))
    return {reference_from_icgem(model), model.time_variable() ? "static part of the model (the orbit file does not say how its "
                                                                 "gravity followed time)"
                                                               : "static model"};
  const double epoch = *orbit.epoch_mjd_tt;
  if (mode == "epoch") return {to_gfr(model.at_epoch_mjd_tt(epoch)), "coefficients at the epoch MJD " + std::to_string(epoch) + " (TT)"};
  const double begin = epoch + orbit.t_tt_s.front() / 86400.0, end = epoch + orbit.t_tt_s.back() / 86400.0;
  return {to_gfr(model.mean_over_mjd_tt(begin, end)),
          "mean of the time-variable coefficients over MJD " + std::to_string(begin) + " .. " + std::to_string(end) + " (TT)"};
}

double centrifugal_term(const Eigen::Vector3d& r_ab_m, const Eigen::Vector3d& v_ab_m_s) {
  // edot = (v - (v.e) e) / rho, so rdot . edot = (|v|^2 - (v.e)^2) / rho.
  double rho = r_ab_m.norm();
  double ve = v_ab_m_s.dot(r_ab_m) / rho;
  return (v_ab_m_s.squaredNorm() - ve * ve) / rho;
}

LineOfSightBasis::LineOfSightBasis(int degree)
    : dc_(tri(degree + 1, 0)), ds_(tri(degree + 1, 0)), work_c_(tri(degree + 1, 0)), work_s_(tri(degree + 1, 0)) {}

void LineOfSightBasis::compute(const GradientBasis& basis, const Eigen::Vector3d& r_a, const Eigen::Vector3d& r_b) {
  Eigen::Vector3d e = (r_b - r_a).normalized();
  basis.projected(r_b, e, dc_, ds_);
  basis.projected(r_a, e, work_c_, work_s_);
  for (std::size_t k = 0; k < dc_.size(); ++k) {
    dc_[k] -= work_c_[k];
    ds_[k] -= work_s_[k];
  }
}

double LineOfSightBasis::contract(std::span<const double> c, std::span<const double> s, int lo, int hi) const {
  GRACELOOP_REQUIRE(hi < 0 || (tri(hi, hi) < c.size() && tri(hi, hi) < s.size() && tri(hi, hi) < dc_.size()),
                    "contract: coefficients or basis below the degree asked for");
  long double sum = 0;
  for (int n = lo; n <= hi; ++n)
    for (int m = 0; m <= n; ++m)
      sum += static_cast<long double>(c[tri(n, m)]) * dc_[tri(n, m)] + static_cast<long double>(s[tri(n, m)]) * ds_[tri(n, m)];
  return static_cast<double>(sum);
}

std::pair<std::size_t, std::size_t> my_epochs(std::size_t n, const parallel::Comm& comm) {
  const std::size_t per = (n + static_cast<std::size_t>(comm.size()) - 1) / static_cast<std::size_t>(comm.size());
  const std::size_t lo = std::min(n, per * static_cast<std::size_t>(comm.rank()));
  return {lo, std::min(n, lo + per)};
}

Eigen::MatrixXd design_rows(const GradientBasis& basis, const Parameters& params, const PairOrbit& orbit,
                            std::size_t first, std::size_t count, std::span<const double> last_column) {
  DesignRows rows(basis, params, orbit);
  return rows.compute(first, count, last_column);
}

DesignRows::DesignRows(const GradientBasis& basis, const Parameters& params, const PairOrbit& orbit)
    : basis_(basis), params_(params), orbit_(orbit) {
  GRACELOOP_REQUIRE(basis.max_degree >= params.max_degree(), "basis degree below the parameters' degree");
  for (const auto& c : params.list()) {
    index_.push_back(tri(c.n, c.m));
    sine_.push_back(c.sine);
  }
  std::size_t size = tri(basis.max_degree + 1, 0);
  dc_.resize(size);
  ds_.resize(size);
  work_c_.resize(size);
  work_s_.resize(size);
}

const Eigen::MatrixXd& DesignRows::compute(std::size_t first, std::size_t count, std::span<const double> last_column) {
  GRACELOOP_REQUIRE(first + count <= orbit_.size(), "design rows beyond the orbit");
  GRACELOOP_REQUIRE(last_column.empty() || last_column.size() == count, "extra column of the wrong length");
  const std::size_t np = index_.size();
  const std::size_t width = np + (last_column.empty() ? 0 : 1);
  parallel::resize_advised(a_, static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(width));  // keeps storage if same size
  // Rows are built for a tile of epochs in a row-major buffer, then stored column-major tile
  // by tile (each store a contiguous run of `tile` values), avoiding a strided transpose.
  constexpr std::size_t tile = 16;
  tile_.resize(tile * width);
  for (std::size_t i0 = 0; i0 < count; i0 += tile) {
    std::size_t nt = std::min(tile, count - i0);
    for (std::size_t t = 0; t < nt; ++t) {
      const Eigen::Vector3d& r_a = orbit_.r_a_itrf_m[first + i0 + t];
      const Eigen::Vector3d& r_b = orbit_.r_b_itrf_m[first + i0 + t];
      Eigen::Vector3d e = (r_b - r_a).normalized();
      basis_.projected(r_b, e, dc_, ds_);
      basis_.projected(r_a, e, work_c_, work_s_);
      double* row = tile_.data() + t * width;
      for (std::size_t j = 0; j < np; ++j)
        row[j] = sine_[j] ? ds_[index_[j]] - work_s_[index_[j]] : dc_[index_[j]] - work_c_[index_[j]];
      if (!last_column.empty()) row[np] = last_column[i0 + t];
    }
    for (std::size_t j = 0; j < width; ++j) {
      double* col = a_.col(static_cast<Eigen::Index>(j)).data() + i0;
      for (std::size_t t = 0; t < nt; ++t) col[t] = tile_[t * width + j];
    }
  }
  return a_;
}

Observations synthesise(const GradientBasis& basis, const Parameters& params, const Coefficients& reference,
                        const PairOrbit& orbit, const std::vector<double>& noise, FunctionalModel model,
                        const parallel::Comm& comm, int model_degree, const std::vector<double>& background) {
  const std::size_t n = orbit.size();
  GRACELOOP_REQUIRE(noise.empty() || noise.size() == n, "noise series length differs from the orbit");
  GRACELOOP_REQUIRE(background.empty() || background.size() == n, "background series length differs from the orbit");
  GRACELOOP_REQUIRE(model == FunctionalModel::gradient_only || orbit.has_inertial(),
                    "the with_centrifugal model needs inertial positions and velocities");
  const int degree = params.max_degree();
  GRACELOOP_REQUIRE(reference.max_degree >= degree && basis.max_degree >= degree, "reference or basis degree too low");
  Observations obs;
  obs.model = model;
  obs.l_m_s2.assign(n, 0.0);
  obs.signal_m_s2.assign(n, 0.0);
  obs.centrifugal_m_s2.assign(n, 0.0);
  obs.noise_m_s2 = noise.empty() ? std::vector<double>(n, 0.0) : noise;
  obs.background_m_s2 = background;
  const bool split = model_degree >= params.min_degree() && model_degree < degree;
  obs.model_degree = split ? model_degree : degree;
  if (split) obs.l_model_m_s2.assign(n, 0.0);
  LineOfSightBasis d(basis.max_degree);
  // This rank's share of the epochs; the others stay zero and the sum fills them.
  const auto [lo, hi] = my_epochs(n, comm);
  for (std::size_t i = lo; i < hi; ++i) {
    d.compute(basis, orbit.r_a_itrf_m[i], orbit.r_b_itrf_m[i]);
    double known = params.min_degree() > 0 ? d.contract(reference.c, reference.s, 0, params.min_degree() - 1) : 0.0;
    double unknown = d.contract(reference.c, reference.s, params.min_degree(), degree);
    double c = 0;
    if (model == FunctionalModel::with_centrifugal)
      c = centrifugal_term(orbit.r_b_gcrf_m[i] - orbit.r_a_gcrf_m[i], orbit.v_b_gcrf_m_s[i] - orbit.v_a_gcrf_m_s[i]);
    obs.signal_m_s2[i] = known + unknown;
    obs.centrifugal_m_s2[i] = c;
    // Observed: signal + centrifugal + noise; reduced by the modelled centrifugal term and the
    // known low degrees. In the closed loop the modelled terms equal the synthesised ones, so
    // the reduced observation is formed directly as unknown part + noise: subtracting the
    // ~0.25 m/s^2 central term from the total would add a rounding error of ~5e-17 m/s^2, a
    // numerical artefact far below any instrument noise but above the noise-free test's
    // tolerance.
    obs.l_m_s2[i] = unknown + obs.noise_m_s2[i];
    if (split) obs.l_model_m_s2[i] = d.contract(reference.c, reference.s, params.min_degree(), model_degree) + obs.noise_m_s2[i];
    if (!background.empty()) {
      obs.l_m_s2[i] += background[i];
      if (split) obs.l_model_m_s2[i] += background[i];
    }
  }
  if (split) comm.sum_in_place(obs.l_model_m_s2);
  comm.sum_in_place(obs.l_m_s2);
  comm.sum_in_place(obs.signal_m_s2);
  comm.sum_in_place(obs.centrifugal_m_s2);
  return obs;
}

}  // namespace graceloop::gfr
