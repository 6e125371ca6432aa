// The ocean tide (see ocean.hpp).
#include "tides/ocean.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/random.hpp"
#include "core/tokens.hpp"
#include "gravity/basis.hpp"

namespace graceloop::tides {

namespace {

constexpr double kUnit = 1e-11;  // the file's coefficients

/// Doodson multipliers of "255.555" or "55.565" (a leading 0 dropped); empty on a bad number.
std::optional<std::array<int, 6>> multipliers(std::string number) {
  if (number.size() == 6) number = "0" + number;
  if (number.size() != 7 || number[3] != '.') return std::nullopt;
  number.erase(3, 1);
  std::array<int, 6> n{};
  for (std::size_t i = 0; i < 6; ++i) {
    if (number[i] < '0' || number[i] > '9') return std::nullopt;
    n[i] = number[i] - '0' - (i == 0 ? 0 : 5);
  }
  return n;
}

/// A data line: a Doodson number first.
bool is_data(const std::vector<std::string>& tok) { return tok.size() >= 8 && multipliers(tok[0]).has_value(); }

}  // namespace

OceanTideModel OceanTideModel::read(const std::filesystem::path& file, int max_degree) {
  require_regular_input(file, "the ocean-tide model (IERS format)", input_limit::ocean_tides);
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot open the ocean-tide model");
  struct Line {
    int no, n, m;
    std::vector<std::string> tok;
  };
  std::vector<Line> lines;
  int file_degree = -1, no = 0;
  bool data = false;
  for (std::string text; std::getline(in, text);) {
    ++no;
    auto tok = split_tokens(text);
    if (tok.empty()) continue;
    if (!data && !is_data(tok)) continue;  // the header
    data = true;
    const InputLocation at{file.string(), no};
    if (tok.size() != 8)
      throw InputError(at, std::to_string(tok.size()) + " fields; expected 8: Doodson Darwin n m DelC+ DelS+ DelC- DelS-");
    if (!multipliers(tok[0])) throw InputError(at, "'" + tok[0] + "' is not a Doodson number; expected e.g. 255.555 or 55.565");
    const int n = parse_integer(tok[2], at, "the degree n"), m = parse_integer(tok[3], at, "the order m");
    if (n < 0 || m < 0 || m > n || n > 2190) throw InputError(at, "degree " + tok[2] + ", order " + tok[3] + "; expected 0 <= m <= n <= 2190");
    file_degree = std::max(file_degree, n);
    lines.push_back({no, n, m, std::move(tok)});
  }
  if (lines.empty()) throw InputError({file.string()}, "no data lines (Doodson Darwin n m DelC+ DelS+ DelC- DelS-)");
  if (max_degree > file_degree)
    throw InputError({file.string(), 0, "degree"}, "degree " + std::to_string(max_degree) + " asked for, but the model's lines reach degree " +
                                                       std::to_string(file_degree));
  OceanTideModel model;
  model.degree_ = max_degree < 0 ? file_degree : max_degree;
  const std::size_t size = gravity::tri_index(model.degree_, model.degree_) + 1;
  std::map<std::string, std::size_t> index;  // Doodson number -> wave
  for (const Line& l : lines) {
    const InputLocation at{file.string(), l.no};
    const int n = l.n, m = l.m;
    const double v[4] = {parse_number(l.tok[4], at, "DelC+ (units of 1e-11)"), parse_number(l.tok[5], at, "DelS+ (units of 1e-11)"),
                         parse_number(l.tok[6], at, "DelC- (units of 1e-11)"), parse_number(l.tok[7], at, "DelS- (units of 1e-11)")};
    auto [it, fresh] = index.try_emplace(l.tok[0], model.waves_.size());
    if (fresh) {
      OceanWave w;
      w.doodson = l.tok[0].size() == 6 ? "0" + l.tok[0] : l.tok[0];
      w.darwin = l.tok[1];
      w.multipliers = *multipliers(l.tok[0]);
      w.c_plus.assign(size, 0.0), w.s_plus.assign(size, 0.0), w.c_minus.assign(size, 0.0), w.s_minus.assign(size, 0.0);
      model.waves_.push_back(std::move(w));
    }
    if (n < 2 || n > model.degree_) continue;
    OceanWave& w = model.waves_[it->second];
    const std::size_t k = gravity::tri_index(n, m);
    w.c_plus[k] = v[0] * kUnit, w.s_plus[k] = v[1] * kUnit, w.c_minus[k] = v[2] * kUnit, w.s_minus[k] = v[3] * kUnit;
    if (v[0] != 0 || v[1] != 0 || v[2] != 0 || v[3] != 0) w.degree = std::max(w.degree, n);
  }
  model.index();
  return model;
}

OceanTideModel OceanTideModel::truncated(int degree) const {
  if (degree >= degree_) return *this;
  OceanTideModel t = *this;
  t.degree_ = degree;
  const std::size_t size = gravity::tri_index(degree, degree) + 1;
  for (OceanWave& w : t.waves_) {
    for (auto* v : {&w.c_plus, &w.s_plus, &w.c_minus, &w.s_minus}) v->resize(size);
    w.degree = std::min(w.degree, degree);
  }
  t.index();
  return t;
}

OceanTideModel OceanTideModel::with_error(double relative, std::uint64_t seed) const {
  GRACELOOP_REQUIRE(relative >= 0 && std::isfinite(relative), "the relative error of an ocean-tide model must be finite and >= 0");
  if (relative == 0) return *this;
  OceanTideModel e = *this;
  for (OceanWave& w : e.waves_) {
    if (w.degree < 2) continue;
    const std::vector<double> z = GaussianStream({seed, "ocean_tide_error", w.doodson, "", ""})
                                      .samples(0, 4 * static_cast<long>(gravity::tri_index(w.degree, w.degree) + 1));
    std::array<std::vector<double>*, 4> values{&w.c_plus, &w.s_plus, &w.c_minus, &w.s_minus};
    for (int n = 2; n <= w.degree; ++n) {
      double sum = 0;
      int count = 0;
      for (int m = 0; m <= n; ++m)
        for (int j = 0; j < 4; ++j)
          if (m > 0 || j % 2 == 0) sum += std::pow((*values[j])[gravity::tri_index(n, m)], 2), ++count;
      const double sigma = std::sqrt(sum / count);
      for (int m = 0; m <= n; ++m)
        for (int j = 0; j < 4; ++j)
          if (m > 0 || j % 2 == 0) (*values[j])[gravity::tri_index(n, m)] += relative * sigma * z[4 * gravity::tri_index(n, m) + j];
    }
  }
  e.index();
  return e;
}

void OceanTideModel::index() {
  sums_.clear();
  for (const OceanWave& w : waves_) {
    const std::size_t size = w.degree >= 2 ? gravity::tri_index(w.degree, w.degree) + 1 : 0;
    Sums f;
    for (std::size_t k = gravity::tri_index(2, 0); k < size; ++k) {
      f.c_sum.push_back(w.c_plus[k] + w.c_minus[k]), f.s_sum.push_back(w.s_plus[k] + w.s_minus[k]);
      f.s_diff.push_back(w.s_plus[k] - w.s_minus[k]), f.c_diff.push_back(w.c_plus[k] - w.c_minus[k]);
    }
    sums_.push_back(std::move(f));
  }
}

gravity::Coefficients OceanTideModel::at(const TideArguments& arguments, double gm_m3_s2, double radius_m) const {
  gravity::Coefficients d;
  d.gm_m3_s2 = gm_m3_s2, d.radius_m = radius_m, d.degree = degree_;
  d.c.assign(gravity::tri_index(degree_, degree_) + 1, 0.0), d.s.assign(d.c.size(), 0.0);
  const std::array<double, 6> beta = arguments.doodson_variables();
  double* __restrict dc = d.c.data() + gravity::tri_index(2, 0);
  double* __restrict ds = d.s.data() + gravity::tri_index(2, 0);
  for (std::size_t j = 0; j < waves_.size(); ++j) {
    double theta = 0;
    for (std::size_t i = 0; i < 6; ++i) theta += waves_[j].multipliers[i] * beta[i];
    const double c = std::cos(theta), s = std::sin(theta);
    const Sums& f = sums_[j];
    const double *__restrict a = f.c_sum.data(), *__restrict b = f.s_sum.data(), *__restrict e = f.s_diff.data(), *__restrict g = f.c_diff.data();
    for (std::size_t k = 0; k < f.c_sum.size(); ++k) dc[k] += a[k] * c + b[k] * s, ds[k] += e[k] * c - g[k] * s;  // eq. 6.15
  }
  return d;
}

}  // namespace graceloop::tides
