#include "gfr/gfr_file.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"

namespace graceloop::gfr {

namespace G = layout::gfr;

namespace {

/// The noise file of a pair as the file states it.
std::string noise_file_text(const PairRecord& p) {
  return p.noise_file.empty() ? std::string("none (noise-free)") : p.noise_file.string();
}

/// (L+1) x (L+1) row-major matrices [n][m] of the C and S parts of a parameter-ordered vector.
std::pair<std::vector<double>, std::vector<double>> as_triangles(const Parameters& params, const std::vector<double>& x) {
  std::size_t l1 = static_cast<std::size_t>(params.max_degree()) + 1;
  std::vector<double> c(l1 * l1, 0.0), s(l1 * l1, 0.0);
  for (int i = 0; i < params.size(); ++i) {
    const auto& p = params[i];
    (p.sine ? s : c)[static_cast<std::size_t>(p.n) * l1 + static_cast<std::size_t>(p.m)] = x[static_cast<std::size_t>(i)];
  }
  return {c, s};
}

/// A declared dataset of the gfr file, written whole (1-D, or with `dims`).
void put(io::Writer& out, const layout::Dataset& d, const std::vector<double>& values, const std::vector<hsize_t>& dims = {}) {
  if (dims.empty()) out.write(layout::path(d), values, d.units, d.description);
  else out.write(layout::path(d), values, dims, d.units, d.description);
}

/// x as the C and S triangles [n][m] of the declared datasets c_set and s_set.
void write_triangles(io::Writer& out, const layout::Dataset& c_set, const layout::Dataset& s_set, const Parameters& params,
                     const std::vector<double>& x) {
  auto [c, s] = as_triangles(params, x);
  hsize_t l1 = static_cast<hsize_t>(params.max_degree()) + 1;
  put(out, c_set, c, {l1, l1});
  put(out, s_set, s, {l1, l1});
}

/// Every owned block of N as a row-major slab; the same number of collective calls on every rank.
void write_normal_matrix(io::Writer& out, const parallel::Comm& comm, const NormalEquations& ne) {
  const auto& l = ne.n.layout();
  hsize_t n = static_cast<hsize_t>(l.rows);
  const std::string name = layout::path(G::normals_N);
  out.create(name, {n, n}, G::normals_N.units, G::normals_N.description);
  std::vector<std::pair<int, int>> blocks;  // local (row, col) starts of owned blocks
  for (int lc = 0; lc < l.local_cols; lc += l.nb)
    for (int lr = 0; lr < l.local_rows; lr += l.nb) blocks.emplace_back(lr, lc);
  long calls = static_cast<long>(comm.max(static_cast<double>(blocks.size())));
  auto loc = ne.n.local();
  for (long b = 0; b < calls; ++b) {
    if (b < static_cast<long>(blocks.size())) {
      auto [lr, lc] = blocks[static_cast<std::size_t>(b)];
      int nr = std::min(l.nb, l.local_rows - lr), nc = std::min(l.nb, l.local_cols - lc);
      int gr = l.global_row(lr), gc = l.global_col(lc);
      std::vector<double> buf(static_cast<std::size_t>(nr) * static_cast<std::size_t>(nc));
      for (int i = 0; i < nr; ++i)
        for (int j = 0; j < nc; ++j)
          buf[static_cast<std::size_t>(i) * static_cast<std::size_t>(nc) + static_cast<std::size_t>(j)] =
              gr + i <= gc + j ? loc(lr + i, lc + j) : 0.0;
      out.write_slab(name, {static_cast<hsize_t>(gr), static_cast<hsize_t>(gc)},
                     {static_cast<hsize_t>(nr), static_cast<hsize_t>(nc)}, buf.data());
    } else {
      out.write_slab(name, {0, 0}, {0, 0}, nullptr);
    }
  }
  Eigen::VectorXd w = ne.w.gather(comm).col(0);
  put(out, G::normals_w, std::vector<double>(w.data(), w.data() + w.size()));
  put(out, G::normals_lPl, {ne.lpl});
}

/// ASDs of a list of PSDs as one [rows][f] dataset.
std::vector<double> asd_rows(const std::vector<const std::vector<double>*>& rows) {
  std::vector<double> flat;
  for (const auto* r : rows)
    for (double p : *r) flat.push_back(std::sqrt(p));
  return flat;
}

/// The stochastic model of every iteration next to the residuals' spectrum and the target.
void write_stochastic(io::Writer& out, const Recovery& r) {
  const hsize_t nf = r.spectrum_hz.size(), ni = r.iterations.size();
  put(out, G::stochastic_frequency_hz, r.spectrum_hz);
  std::vector<const std::vector<double>*> model, resid;
  for (const auto& it : r.iterations) {
    model.push_back(&it.model_psd);
    resid.push_back(&it.residual_psd);
  }
  put(out, G::model_asd, asd_rows(model), {ni, nf});
  put(out, G::residual_asd, asd_rows(resid), {ni, nf});
  if (!r.target_psd.empty()) put(out, G::target_asd, asd_rows({&r.target_psd}));
  std::vector<double> redundancy;
  for (const auto& it : r.iterations) redundancy.push_back(static_cast<double>(it.redundancy));
  put(out, G::redundancy, redundancy);
  std::vector<double> degree;
  for (const auto& it : r.iterations) degree.push_back(static_cast<double>(it.max_degree));
  put(out, G::iteration_max_degree, degree);
  if (r.arc_parameter_count > 0) {
    const hsize_t k = static_cast<hsize_t>(r.arc_parameter_count);
    put(out, G::arc_parameters, r.arc_parameters, {r.arc_parameters.size() / k, k});
  }
}

/// The per-arc fields (layout::gfr::arc_field_*), when the recovery had them.
void write_arc_fields(io::Writer& out, const Settings& settings, const Recovery& r) {
  if (r.arc_field_degree == 0) return;
  const Parameters fields(settings.min_degree, r.arc_field_degree);
  const hsize_t k = static_cast<hsize_t>(fields.size()), arcs = r.arc_fields.size() / k;
  out.write_strings(layout::path(G::arc_field_names), fields.names(), G::arc_field_names.description);
  put(out, G::arc_field_x, r.arc_fields, {arcs, k});
  std::vector<double> formal(r.arc_field_variance.size());
  const double sigma0 = r.iterations.back().sigma0_m_s2;
  for (std::size_t i = 0; i < formal.size(); ++i) formal[i] = sigma0 * std::sqrt(r.arc_field_variance[i]);
  put(out, G::arc_field_formal_x, formal, {arcs, k});
  put(out, G::arc_field_start_t_tt_s, r.arc_starts_t_tt_s);
  out.attribute(G::arc_field_degree.object, G::arc_field_degree.name, static_cast<double>(r.arc_field_degree));
}

/// The recovery's result and the first pair's series.
void write_result(io::Writer& out, const parallel::Comm& comm, const Settings& settings, const Parameters& params,
                  const Coefficients& reference, const PairOrbit& orbit, const Observations& obs, const Recovery& r) {
  std::vector<double> ref = params.values(reference);
  std::vector<double> diff(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) diff[i] = r.x[i] - ref[i];

  out.write_strings(layout::path(G::parameter_names), params.names(), G::parameter_names.description);
  std::vector<long> deg, ord, sine;
  for (const auto& p : params.list()) {
    deg.push_back(p.n);
    ord.push_back(p.m);
    sine.push_back(p.sine ? 1 : 0);
  }
  hsize_t np = static_cast<hsize_t>(params.size());
  for (const auto& [d, v] : {std::pair{&G::parameter_degree, &deg}, std::pair{&G::parameter_order, &ord},
                             std::pair{&G::parameter_is_sine, &sine}})
    out.write_int(layout::path(*d), *v, {np}, d->units, d->description);

  put(out, G::solution_x, r.x);
  write_triangles(out, G::solution_C, G::solution_S, params, r.x);
  write_triangles(out, G::reference_C, G::reference_S, params, ref);
  write_triangles(out, G::difference_C, G::difference_S, params, diff);
  if (!r.formal.empty()) {
    put(out, G::formal_x, r.formal);
    write_triangles(out, G::formal_C, G::formal_S, params, r.formal);
  }
  std::vector<double> degrees;
  for (int n = 0; n <= params.max_degree(); ++n) degrees.push_back(n);
  put(out, G::degree, degrees);
  put(out, G::geoid_height_m, degree_rms_geoid_m(params, diff, reference.radius_m));
  if (!r.formal.empty()) put(out, G::formal_geoid_height_m, degree_rms_geoid_m(params, r.formal, reference.radius_m));
  put(out, G::reference_geoid_height_m, degree_rms_geoid_m(params, ref, reference.radius_m));

  std::vector<double> sigma0, order;
  for (const auto& it : r.iterations) {
    sigma0.push_back(it.sigma0_m_s2);
    order.push_back(it.filter_order);
  }
  put(out, G::sigma0, sigma0);
  put(out, G::filter_order, order);
  write_stochastic(out, r);
  write_arc_fields(out, settings, r);
  if (settings.refinement_steps > 0) {
    std::vector<double> dx;
    for (const auto& it : r.iterations) {
      dx.insert(dx.end(), it.refinement_dx.begin(), it.refinement_dx.end());
      dx.resize(dx.size() + static_cast<std::size_t>(settings.refinement_steps) - it.refinement_dx.size(), 0.0);
    }
    put(out, G::refinement_dx, dx, {r.iterations.size(), static_cast<hsize_t>(settings.refinement_steps)});
  }
  put(out, G::t_tt_s, orbit.t_tt_s);
  put(out, G::reduced_m_s2, obs.l_m_s2);
  put(out, G::noise_m_s2, obs.noise_m_s2);
  if (!obs.background_m_s2.empty()) put(out, G::background_m_s2, obs.background_m_s2);
  put(out, G::centrifugal_m_s2, obs.centrifugal_m_s2);
  put(out, G::residuals_m_s2, r.residuals_m_s2);
  if (r.normals) write_normal_matrix(out, comm, *r.normals);

  auto attr = [&out](const layout::Attribute& a, const auto& value) { out.attribute(a.object, a.name, value); };
  attr(G::functional_model, to_string(settings.model));
  attr(G::min_degree, static_cast<double>(params.min_degree()));
  attr(G::max_degree, static_cast<double>(params.max_degree()));
  attr(G::gm_m3_s2, reference.gm_m3_s2);
  attr(G::radius_m, reference.radius_m);
  attr(G::ranks, static_cast<double>(comm.size()));
  attr(G::refinement_steps, static_cast<double>(settings.refinement_steps));
  attr(G::stochastic_model, std::string(settings.stochastic->name));
  attr(G::arc_polynomial_degree, static_cast<double>(settings.arc_polynomial_degree));
}

/// The second and further pairs' parts (layout::gfr::pair_*) and the count of pairs.
void write_pairs(io::Writer& out, const InputRecord& in, const Recovery& r) {
  out.attribute(G::pairs.object, G::pairs.name, static_cast<double>(in.pairs.size()));
  if (in.pairs.size() < 2) return;
  for (std::size_t k = 0; k < in.pairs.size(); ++k) {
    const std::string id = std::to_string(k + 1);
    const auto put_pair = [&](const layout::Dataset& d, const std::vector<double>& v) { out.write(layout::at(d, id), v, d.units, d.description); };
    put_pair(G::pair_reduced_m_s2, in.pairs[k].observations->l_m_s2);
    put_pair(G::pair_noise_m_s2, in.pairs[k].observations->noise_m_s2);
    put_pair(G::pair_residuals_m_s2, r.pairs[k].residuals_m_s2);
    put_pair(G::pair_sigma0, r.pairs[k].sigma0_m_s2);
    put_pair(G::pair_weight, r.pairs[k].weight);
    out.attribute(layout::at(G::pair_orbit_file.object, id), G::pair_orbit_file.name, in.pairs[k].orbit_file.string());
    out.attribute(layout::at(G::pair_noise_file.object, id), G::pair_noise_file.name, noise_file_text(in.pairs[k]));
  }
}

/// What the file states of the inputs: the reference field, the background, the signal.
void write_inputs(io::Writer& out, const InputRecord& in) {
  if (!in.monthly_signal_m.empty()) {
    put(out, G::monthly_signal_geoid_height_m, in.monthly_signal_m);
    out.attribute(G::signal_year.object, G::signal_year.name, static_cast<double>(in.signal_year));
  }
  auto attr = [&out](const layout::Attribute& a, const auto& value) { out.attribute(a.object, a.name, value); };
  attr(G::reference_field, in.reference_field);
  attr(G::reference_time, in.reference_time);
  attr(G::reference_tide_system, in.reference_tide_system);
  attr(G::background, in.background);
  attr(G::aliasing, in.aliasing);
  attr(G::orbit_file, in.pairs.front().orbit_file.string());
  attr(G::noise_file, noise_file_text(in.pairs.front()));
}

}  // namespace

void write_gfr_file(const std::filesystem::path& output, const io::Provenance& provenance, const parallel::Comm& comm,
                    const Settings& settings, const Parameters& params, const Coefficients& reference, const InputRecord& inputs,
                    const Recovery& result, std::chrono::steady_clock::time_point started) {
  GRACELOOP_REQUIRE(result.ok(), "write_gfr_file needs a successful recovery");
  GRACELOOP_REQUIRE(!inputs.pairs.empty() && inputs.pairs.size() == std::max<std::size_t>(1, result.pairs.size()),
                    "one input record per pair of the recovery");
  io::Writer out(output, provenance, comm);
  const PairRecord& first = inputs.pairs.front();
  write_result(out, comm, settings, params, reference, *first.orbit, *first.observations, result);
  write_pairs(out, inputs, result);
  write_inputs(out, inputs);
  out.attribute(G::wall_time_s.object, G::wall_time_s.name, seconds_since(started));
  out.commit();
}

}  // namespace graceloop::gfr
