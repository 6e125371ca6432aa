// Truth and background (see background.hpp).
#include "background/background.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "core/log.hpp"
#include "core/datadir.hpp"
#include "core/error.hpp"
#include "dynamics/gravitation.hpp"
#include "gfr/observations.hpp"
#include "gravity/icgem.hpp"
#include "time/time.hpp"

namespace graceloop::background {

namespace {

/// The registered kinds that correct the central field.
std::vector<const dynamics::ForceKind*> correction_kinds() {
  std::vector<const dynamics::ForceKind*> kinds;
  for (const dynamics::ForceKind& k : dynamics::force_kinds())
    if (k.corrects_field) kinds.push_back(&k);
  return kinds;
}

/// a - b, to the higher of their degrees (a's GM and R).
gravity::Coefficients minus(gravity::Coefficients a, gravity::Coefficients b) {
  for (double& v : b.c) v = -v;
  for (double& v : b.s) v = -v;
  return gravity::plus(std::move(a), b);
}

/// The orbit's resolved config, or an InputError saying why it cannot serve as the truth.
config::Node truth_config(const gfr::PairOrbit& orbit) {
  const std::string what = orbit.source + " (its root attribute config)";
  if (orbit.config_yaml.empty())
    throw InputError({orbit.source, 0, "config"}, "gfr.background needs the orbit stage's resolved config to rebuild the truth; the file has none");
  config::Node root = config::Node::from_string(orbit.config_yaml, what);
  if (!root.has("forces") || !root.has("epoch_utc"))
    throw InputError({orbit.source, 0, "config"}, "gfr.background needs the orbit stage's resolved config (with forces and epoch_utc) to "
                                                  "rebuild the truth; this file's config has no such sections (not written by the orbit stage)");
  return root;
}

/// The builders of the background: the truth's, each replaced kind by its own (or dropped).
std::vector<std::pair<std::string, dynamics::CorrectionBuilder>> background_builders(
    const Settings& s, const std::vector<std::pair<std::string, dynamics::CorrectionBuilder>>& truth) {
  std::vector<std::pair<std::string, dynamics::CorrectionBuilder>> out;
  for (const dynamics::ForceKind* kind : correction_kinds()) {
    auto own = std::find_if(s.replaced.begin(), s.replaced.end(), [&](const auto& r) { return r.first == kind->name; });
    auto theirs = std::find_if(truth.begin(), truth.end(), [&](const auto& t) { return t.first == kind->name; });
    if (own != s.replaced.end()) {
      if (own->second) out.push_back(*own);
    } else if (theirs != truth.end()) {
      out.push_back(*theirs);
    }
  }
  return out;
}

/// The highest degree any of the coefficient changes can have.
int change_degree(const dynamics::Gravitation& g, const std::vector<std::unique_ptr<const dynamics::FieldCorrection>>& truth,
                  const std::vector<std::unique_ptr<const dynamics::FieldCorrection>>& background, int time_variable_degree) {
  const dynamics::PairInstant x = g.instant(0.0);
  int degree = std::max(time_variable_degree, 0);
  for (const auto* set : {&truth, &background})
    for (const auto& c : *set) degree = std::max(degree, c->at(x).degree);
  return degree;
}

}  // namespace

std::string Settings::summary() const {
  if (is_truth()) return "the truth (the orbit's own models)";
  std::string s = "time-variable field " + std::string(time_variable == "mean" ? "held at its mean over the span" : "as the truth");
  for (const auto& [name, build] : replaced) s += ", " + name + (build ? " its own" : " left out");
  return s;
}

std::string Settings::label() const {
  if (is_truth()) return "none";
  std::string s;
  for (const auto& [name, build] : replaced) s += (s.empty() ? "" : "_") + name;
  if (time_variable == "mean") s += s.empty() ? "his" : "_his";
  return s;
}

Settings Settings::read(const config::Node& n) {
  Settings s;
  s.time_variable = n.get<std::string>(
      "time_variable", "modelled", "",
      "the central field's time-variable terms (trend, annual, semi-annual) in the background: modelled (the truth's own; "
      "nothing aliases) or mean (their mean over the span, which is the reference: the variation within the span aliases)",
      config::one_of({"modelled", "mean"}));
  for (const dynamics::ForceKind* kind : correction_kinds()) {
    const std::string name(kind->name);
    const std::string description = "the background's " + name + ": a section of its own with the keys and defaults of forces." + name +
                                    " (e.g. enabled: false, or another file); absent: the truth's, the orbit's forces." + name;
    if (n.documenting() || !n.has(name)) {
      n.child_or_empty(name, description);
      continue;
    }
    const config::Node section = n.child(name, description);
    dynamics::ForceDescription d = kind->read(section);
    section.finish();
    s.replaced.emplace_back(name, std::move(d.correction));
  }
  return s;
}

std::vector<double> mismatch(const Settings& s, const gfr::PairOrbit& orbit, const parallel::Comm& comm) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = orbit.size();
  GRACELOOP_REQUIRE(n > 0, "the orbit has no epochs");
  const config::Node root = truth_config(orbit);
  const dynamics::GravitationConfig truth = dynamics::GravitationConfig::read(root);
  const InputLocation where{orbit.source, 0, "config: epoch_utc"};
  const time::TimeUTC epoch = time::parse_utc(root.yaml()["epoch_utc"].as<std::string>(), orbit.source + ": config epoch_utc");
  const dynamics::Gravitation g(truth.gravity, truth.rotation, epoch, orbit.t_tt_s.back(), where);
  const auto truth_corrections = g.build(truth.corrections);
  const auto background_corrections = g.build(background_builders(s, truth.corrections));

  // The time-variable field held at its mean over the span (the reference's mean), when asked.
  const bool mean_field = s.time_variable == "mean" && g.field().time_variable == "interpolated" && g.field().coefficients;
  gravity::Coefficients mean;
  int tv_degree = -1;
  if (mean_field) {
    const gravity::IcgemModel model = gravity::IcgemModel::read(data_file(truth.gravity.file), truth.gravity.degree);
    const double mjd = g.epoch().tt.mjd();
    mean = model.mean_over_mjd_tt(mjd + orbit.t_tt_s.front() / 86400.0, mjd + orbit.t_tt_s.back() / 86400.0);
    tv_degree = model.time_variable_degree();
  }
  const int degree = change_degree(g, truth_corrections, background_corrections, tv_degree);
  const gfr::GradientBasis basis = gfr::gravity_basis(g.field().gm_m3_s2, g.field().radius_m, degree);
  gfr::LineOfSightBasis d(degree);
  std::vector<double> b(n, 0.0);
  const auto [lo, hi] = gfr::my_epochs(n, comm);
  for (std::size_t i = lo; i < hi; ++i) {
    const dynamics::PairInstant x = g.instant(orbit.t_tt_s[i]);
    gravity::Coefficients delta = minus(dynamics::sum_at(truth_corrections, x, g.field()), dynamics::sum_at(background_corrections, x, g.field()));
    if (mean_field) delta = gravity::plus(std::move(delta), minus(g.field().coefficients(x.t_s), mean));
    d.compute(basis, orbit.r_a_itrf_m[i], orbit.r_b_itrf_m[i]);
    b[i] = d.contract(delta.c, delta.s, 0, std::min(degree, delta.degree));
  }
  comm.sum_in_place(b);
  if (comm.rank() == 0)
    spdlog::info("gfr: background ({}) against the truth of {}: degree {}, {} epochs in {:.1f} s", s.summary(), orbit.source, degree, n,
                 seconds_since(t0));
  return b;
}

}  // namespace graceloop::background
