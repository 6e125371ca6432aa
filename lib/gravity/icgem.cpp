// ICGEM .gfc reader (see icgem.hpp).
#include "gravity/icgem.hpp"

#include <erfa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/tokens.hpp"
#include "gravity/basis.hpp"

namespace graceloop::gravity {

Coefficients plus(Coefficients a, const Coefficients& b) {
  if (b.degree > a.degree) a.c.resize(b.c.size(), 0.0), a.s.resize(b.s.size(), 0.0), a.degree = b.degree;
  for (std::size_t k = 0; k < b.c.size(); ++k) a.c[k] += b.c[k], a.s[k] += b.s[k];
  a.sigma_c.clear(), a.sigma_s.clear();
  return a;
}

double Coefficients::cnm(int n, int m) const { return c[tri_index(n, m)]; }
double Coefficients::snm(int n, int m) const { return s[tri_index(n, m)]; }

namespace {

constexpr double kDaysPerYear = 365.25;  // ICGEM dt in (Julian) years

/// Reads the file line by line and names the place of any error.
class Parser {
 public:
  explicit Parser(std::filesystem::path file) : file_(std::move(file)) {}
  [[noreturn]] void fail(int line, const std::string& key, const std::string& problem) const {
    throw InputError({file_.string(), line, key}, problem);
  }
  double number(const std::string& tok, int line, const std::string& what) const {
    return parse_number(tok, {file_.string(), line}, what);
  }
  int integer(const std::string& tok, int line, const std::string& what) const {
    return parse_integer(tok, {file_.string(), line}, what);
  }
  /// yyyymmdd or yyyymmdd.hhmm -> MJD
  double date_mjd(const std::string& tok, int line) const {
    const std::string what = "a date yyyymmdd or yyyymmdd.hhmm";
    const std::string day = tok.substr(0, tok.find('.'));
    if (day.size() != 8) fail(line, "", "'" + tok + "' is not " + what);
    const int ymd = integer(day, line, what);
    int hh = 0, mm = 0;
    if (tok.size() > 8) {
      const std::string hm = tok.substr(9);
      if (tok[8] != '.' || hm.size() != 4) fail(line, "", "'" + tok + "' is not " + what);
      const int v = integer(hm, line, what);
      hh = v / 100, mm = v % 100;
    }
    double djm0 = 0, djm = 0;
    if (eraCal2jd(ymd / 10000, (ymd / 100) % 100, ymd % 100, &djm0, &djm) != 0 || hh > 23 || mm > 59)
      fail(line, "", "'" + tok + "' is not a valid date (expected " + what + ")");
    return djm + (hh + mm / 60.0) / 24.0;
  }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

/// One unit of the last digit a number's text gives (1e-11 for "1.00000000000e+00").
double last_digit_unit(const std::string& tok) {
  const auto e = tok.find_first_of("eEdD");
  const std::string mantissa = tok.substr(0, e);
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::atoi(tok.c_str() + e + 1);
  return std::pow(10.0, exponent - decimals);
}

/// log of Pi_nm = sqrt((2-d_m0)(2n+1)(n-m)!/(n+m)!) (normalisation factor) via lgamma.
double log_pi(int n, int m) {
  return 0.5 * (std::log((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1)) + std::lgamma(n - m + 1.0) - std::lgamma(n + m + 1.0));
}

/// The header of an open .gfc file (`in` at its start), read up to and including end_of_head
/// (`ln`: the lines read), checked as IcgemModel::read documents.
IcgemHeader read_header(const Parser& p, std::ifstream& in, int& ln, const std::filesystem::path& file) {
  IcgemHeader h;
  std::map<std::string, std::pair<std::string, int>> keys;  // header key -> (value, line)
  const std::set<std::string> known = {"product_type", "modelname", "earth_gravity_constant", "radius", "max_degree",
                                       "errors", "norm", "tide_system", "format", "generating_institute"};
  std::string line;
  bool saw_begin = false, saw_end = false;
  std::vector<std::pair<std::string, int>> pending;  // candidate header lines before begin_of_head
  auto take_key = [&](const std::vector<std::string>& tok, int at) {
    if (tok.empty() || !known.count(tok[0])) return;
    if (tok.size() < 2) p.fail(at, tok[0], "header key '" + tok[0] + "' has no value");
    if (keys.count(tok[0]))
      p.fail(at, tok[0], "duplicate header key '" + tok[0] + "' (first at line " + std::to_string(keys[tok[0]].second) + ")");
    keys[tok[0]] = {tok[1], at};
  };
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto tok = split_tokens(line);
    if (!tok.empty() && tok[0] == "begin_of_head") { saw_begin = true; keys.clear(); continue; }
    if (!tok.empty() && tok[0] == "end_of_head") { saw_end = true; break; }
    if (saw_begin) take_key(tok, ln);
    else pending.emplace_back(line, ln);
  }
  if (!saw_end) p.fail(ln, "end_of_head", "no 'end_of_head' line: not an ICGEM .gfc file or a truncated header");
  if (!saw_begin)  // ICGEM 1.0 files may lack begin_of_head: the whole head holds the keys
    for (const auto& [text, at] : pending) take_key(split_tokens(text), at);
  const int head_end = ln;
  auto require = [&](const std::string& key, const std::string& what) -> std::pair<std::string, int> {
    auto it = keys.find(key);
    if (it == keys.end()) p.fail(head_end, key, "header key '" + key + "' is missing; expected " + what);
    return it->second;
  };
  auto [gm_text, gm_line] = require("earth_gravity_constant", "GM in m^3/s^2");
  h.gm_m3_s2 = p.number(gm_text, gm_line, "earth_gravity_constant in m^3/s^2");
  auto [r_text, r_line] = require("radius", "the reference radius in m");
  h.radius_m = p.number(r_text, r_line, "radius in m");
  auto [n_text, n_line] = require("max_degree", "the maximum degree");
  h.max_degree = p.integer(n_text, n_line, "max_degree as an integer");
  auto [e_text, e_line] = require("errors", "no, formal, calibrated or calibrated_and_formal");
  h.errors = e_text;
  if (!(h.gm_m3_s2 >= plausible_gm_m3_s2[0] && h.gm_m3_s2 <= plausible_gm_m3_s2[1]))
    p.fail(gm_line, "earth_gravity_constant",
           "GM " + gm_text + " m^3/s^2 is not the Earth's: expected 3.98e14..3.99e14 (3.986004418e14; km^3/s^2 is the wrong unit)");
  if (!(h.radius_m >= plausible_radius_m[0] && h.radius_m <= plausible_radius_m[1]))
    p.fail(r_line, "radius", "radius " + r_text + " m is not the Earth's: expected 6.3e6..6.4e6 m (6378136.3; km is the wrong unit)");
  if (h.max_degree < 0) p.fail(n_line, "max_degree", "max_degree must be >= 0");
  // A header's degree sizes the reader's tables (a line number per coefficient): a degree the
  // file could not hold (each coefficient line has at least 10 bytes) is refused before they are
  // made, instead of trying to allocate for a corrupt or hostile header.
  const double declared = 0.5 * (h.max_degree + 1.0) * (h.max_degree + 2.0);
  const std::uintmax_t bytes = std::filesystem::file_size(file);
  if (declared * 10.0 > static_cast<double>(bytes))
    p.fail(n_line, "max_degree",
           "max_degree " + n_text + " declares " + std::to_string(static_cast<long long>(declared)) + " coefficients, more than the file's " +
               std::to_string(bytes) + " bytes can hold (a coefficient line has at least 10)");
  if (h.errors != "no" && h.errors != "formal" && h.errors != "calibrated" && h.errors != "calibrated_and_formal")
    p.fail(e_line, "errors", "'" + h.errors + "': expected no, formal, calibrated or calibrated_and_formal");
  h.norm = keys.count("norm") ? keys["norm"].first : "fully_normalized";
  if (h.norm != "fully_normalized" && h.norm != "unnormalized")
    p.fail(keys["norm"].second, "norm", "'" + h.norm + "': expected fully_normalized or unnormalized");
  h.tide_system = keys.count("tide_system") ? keys["tide_system"].first : "unknown";
  h.model_name = keys.count("modelname") ? keys["modelname"].first : "";
  h.format = keys.count("format") ? keys["format"].first : "";
  if (keys.count("product_type") && keys["product_type"].first != "gravity_field")
    p.fail(keys["product_type"].second, "product_type", "'" + keys["product_type"].first + "': expected gravity_field");

  return h;
}

}  // namespace

IcgemModel IcgemModel::read(const std::filesystem::path& file, int max_degree) {
  require_regular_input(file, "an ICGEM .gfc gravity field", input_limit::gravity_field);
  Parser p(file);
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot open the gravity field file");
  IcgemModel model;
  int ln = 0;
  model.header_ = read_header(p, in, ln, file);
  const IcgemHeader& h = model.header_;
  const int head_end = ln;
  std::string line;
  const int nmax = max_degree < 0 ? h.max_degree : max_degree;
  if (nmax > h.max_degree)
    throw InputError({file.string(), 0, "max_degree"}, "requested degree " + std::to_string(nmax) +
                                                           " exceeds the model's max_degree " + std::to_string(h.max_degree));
  model.degree_ = nmax;
  Coefficients& base = model.base_;
  base.gm_m3_s2 = h.gm_m3_s2, base.radius_m = h.radius_m, base.degree = nmax;
  const std::size_t size = tri_index(nmax, nmax) + 1;
  base.c.assign(size, 0.0), base.s.assign(size, 0.0), base.sigma_c.assign(size, 0.0), base.sigma_s.assign(size, 0.0);

  const int nsig = h.errors == "no" ? 0 : h.errors == "calibrated_and_formal" ? 4 : 2;
  const std::size_t full = tri_index(h.max_degree, h.max_degree) + 1;
  std::vector<int> static_line(full, 0);  // line of the gfc/gfct of each (n,m), 0 if none yet
  std::vector<int> gfc_line(full, 0);     // line of its gfc (2.0: a coefficient has gfc or gfct lines)
  const bool two = h.format == "icgem2.0";
  struct Interval {
    std::size_t k;
    int line;
    double t0, t1, c, s, sc, ss;
  };
  std::vector<Interval> gfct_intervals;  // 2.0
  std::vector<double> t0(full, 0.0);
  std::map<std::tuple<std::size_t, int, double, double>, int> seen_terms;  // (index, kind, period, 2.0's t0) -> line
  std::vector<std::tuple<std::size_t, int, Term>> raw_terms;       // resolved after reading (t0)
  int last_line = head_end;
  while (std::getline(in, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto tok = split_tokens(line);
    if (tok.empty()) continue;
    last_line = ln;
    const std::string& key = tok[0];
    const bool is_gfc = key == "gfc", is_gfct = key == "gfct", is_trnd = key == "trnd" || key == "dot";
    const bool is_acos = key == "acos", is_asin = key == "asin";
    if (!(is_gfc || is_gfct || is_trnd || is_acos || is_asin))
      p.fail(ln, "", "unknown line key '" + key + "'; expected gfc, gfct, trnd, acos or asin");
    // 1.0: gfct ... t0, acos/asin ... period; 2.0: gfct/trnd ... t0 t1, acos/asin ... t0 t1 period
    const std::size_t extra = two ? (is_gfc ? 0 : is_trnd || is_gfct ? 2 : 3) : (is_gfct || is_acos || is_asin) ? 1 : 0;
    const std::size_t want = 5 + static_cast<std::size_t>(nsig) + extra;
    if (tok.size() != want)
      p.fail(ln, "", "'" + key + "' line has " + std::to_string(tok.size()) + " fields; expected " + std::to_string(want) +
                         " (key L M C S" + (nsig == 0 ? "" : nsig == 2 ? " sigmaC sigmaS" : " 4 sigmas") +
                         (two ? (extra == 2 ? " t0 t1" : extra == 3 ? " t0 t1 period" : "")
                              : extra ? (is_gfct ? " t0" : " period") : "") +
                         ", errors=" + h.errors + (two ? ", format icgem2.0" : "") + ")");
    // 2.0 validity interval [t0, t1)
    double v0 = 0, v1 = std::numeric_limits<double>::infinity();
    if (two && !is_gfc) {
      const std::size_t at = 5 + static_cast<std::size_t>(nsig);
      v0 = p.date_mjd(tok[at], ln), v1 = p.date_mjd(tok[at + 1], ln);
      if (!(v0 < v1)) p.fail(ln, "", "validity interval " + tok[at] + " .. " + tok[at + 1] + ": expected t0 < t1");
    }
    const int n = p.integer(tok[1], ln, "degree L");
    const int m = p.integer(tok[2], ln, "order M");
    if (n < 0 || m < 0 || m > n) p.fail(ln, "", "degree/order " + tok[1] + " " + tok[2] + ": expected 0 <= M <= L");
    if (n > h.max_degree)
      p.fail(ln, "", "degree " + std::to_string(n) + " exceeds the header's max_degree " + std::to_string(h.max_degree));
    double c = p.number(tok[3], ln, "coefficient C");
    double s = p.number(tok[4], ln, "coefficient S");
    const std::string nm = "(" + std::to_string(n) + "," + std::to_string(m) + ")";
    if (n == 0 && (is_gfc || is_gfct)) {
      const double tolerance = std::min(last_digit_unit(tok[3]), 1e-6);
      char within[32];
      std::snprintf(within, sizeof within, "%.0e", tolerance);
      if (!(std::abs(c - 1.0) <= tolerance))
        p.fail(ln, "", "C00 = " + tok[3] + ": expected 1 within the file's precision (" + within +
                           "; the field's GM is the header's; C and S columns swapped?)");
    }
    const double to_normalised = h.norm == "unnormalized" ? std::exp(-log_pi(n, m)) : 1.0;
    if (n >= 1 && !(std::abs(c * to_normalised) <= max_coefficient && std::abs(s * to_normalised) <= max_coefficient))
      p.fail(ln, "", "coefficient " + nm + " C = " + tok[3] + ", S = " + tok[4] +
                         ": fully normalised coefficients beyond degree 0 are at most 1e-2 in size (the largest of "
                         "the Earth, C20, is -4.8e-4)");
    double sc = 0, ss = 0;
    if (nsig >= 2) {
      // calibrated_and_formal: calibrated first, then formal; keep the formal ones.
      const std::size_t at = nsig == 4 ? 7 : 5;
      sc = p.number(tok[at], ln, "sigma C"), ss = p.number(tok[at + 1], ln, "sigma S");
      if (nsig == 4) {  // checked, not kept
        static_cast<void>(p.number(tok[5], ln, "calibrated sigma C"));
        static_cast<void>(p.number(tok[6], ln, "calibrated sigma S"));
      }
    }
    const std::size_t k = tri_index(n, m);
    if (two && is_gfct) {  // an interval's value: the earliest is the static part, the others offsets from it
      if (static_line[k] != 0 && gfc_line[k] != 0)
        p.fail(ln, "", "coefficient " + nm + " has a gfc line (line " + std::to_string(gfc_line[k]) + ") and gfct lines");
      const auto id = std::make_tuple(k, 3, 0.0, v0);
      if (seen_terms.count(id))
        p.fail(ln, "", "duplicate 'gfct' of " + nm + " for the interval from " + tok[5 + static_cast<std::size_t>(nsig)] + ", first at line " +
                           std::to_string(seen_terms[id]));
      seen_terms[id] = ln;
      if (static_line[k] == 0) static_line[k] = ln;
      if (n <= nmax) gfct_intervals.push_back({k, ln, v0, v1, c, s, sc, ss});
      continue;
    }
    if (is_gfc || is_gfct) {
      if (static_line[k] != 0)
        p.fail(ln, "", "duplicate coefficient (" + std::to_string(n) + "," + std::to_string(m) + "), first at line " +
                           std::to_string(static_line[k]));
      static_line[k] = ln;
      if (is_gfc) gfc_line[k] = ln;
      if (is_gfct) t0[k] = p.date_mjd(tok.back(), ln);
      if (n <= nmax) base.c[k] = c, base.s[k] = s, base.sigma_c[k] = sc, base.sigma_s[k] = ss;
      continue;
    }
    const Term::Kind kind = is_trnd ? Term::Kind::trend : is_acos ? Term::Kind::cosine : Term::Kind::sine;
    const double period = is_trnd ? 0.0 : p.number(tok.back(), ln, "period in years");
    if (!is_trnd && period <= 0) p.fail(ln, "", "period " + tok.back() + ": expected a positive period in years");
    const auto id = std::make_tuple(k, static_cast<int>(kind), period, v0);  // 2.0: one term per interval
    if (seen_terms.count(id))
      p.fail(ln, "", "duplicate '" + key + "' term of (" + std::to_string(n) + "," + std::to_string(m) + ")" +
                         (is_trnd ? "" : " with period " + tok.back()) + (two ? " for the same interval" : "") + ", first at line " +
                         std::to_string(seen_terms[id]));
    seen_terms[id] = ln;
    if (n <= nmax) raw_terms.emplace_back(k, ln, Term{kind, k, v0, period, c, s, v1});
  }
  if (static_line[0] == 0)
    p.fail(last_line, "", "coefficient (0,0) missing; expected a line 'gfc 0 0 1.0 0.0 ...' (C00 = 1: the GM is the header's)");
  // Completeness: a truncated file lacks the last coefficients.
  for (int n = 2; n <= h.max_degree; ++n)
    for (int m = 0; m <= n; ++m)
      if (static_line[tri_index(n, m)] == 0)
        p.fail(last_line, "", "coefficient (" + std::to_string(n) + "," + std::to_string(m) +
                                  ") missing (file truncated?); expected gfc or gfct lines for all 2 <= L <= max_degree " +
                                  std::to_string(h.max_degree));
  // 2.0: the earliest interval's gfct is the static part (also outside every interval); the
  // later ones are offsets from it within their intervals
  std::stable_sort(gfct_intervals.begin(), gfct_intervals.end(), [](const auto& a, const auto& b) { return a.t0 < b.t0; });
  std::vector<char> taken(base.c.size(), 0);
  for (const auto& g : gfct_intervals) {
    if (!taken[g.k]) {
      taken[g.k] = 1;
      base.c[g.k] = g.c, base.s[g.k] = g.s, base.sigma_c[g.k] = g.sc, base.sigma_s[g.k] = g.ss;
      continue;
    }
    model.terms_.push_back(Term{Term::Kind::offset, g.k, g.t0, 0.0, g.c - base.c[g.k], g.s - base.s[g.k], g.t1});
  }
  for (auto& [k, at, term] : raw_terms) {
    if (!two && (static_line[k] == 0 || t0[k] == 0.0))
      p.fail(at, "", "time-variable term without a gfct line (with t0) for the same degree and order");
    if (!two) term.t0_mjd = t0[k];
    model.terms_.push_back(term);
  }
  if (h.norm == "unnormalized")  // Cbar = C / Pi_nm
    for (int n = 0; n <= nmax; ++n)
      for (int m = 0; m <= n; ++m) {
        const double f = std::exp(-log_pi(n, m));
        const std::size_t k = tri_index(n, m);
        base.c[k] *= f, base.s[k] *= f, base.sigma_c[k] *= f, base.sigma_s[k] *= f;
      }
  if (h.norm == "unnormalized")
    for (auto& t : model.terms_) {
      int n = 0;
      while (tri_index(n + 1, 0) <= t.index) ++n;
      const double f = std::exp(-log_pi(n, static_cast<int>(t.index - tri_index(n, 0))));
      t.c *= f, t.s *= f;
    }
  return model;
}

Coefficients IcgemModel::at_epoch_mjd_tt(double epoch_mjd_tt) const {
  GRACELOOP_REQUIRE(std::isfinite(epoch_mjd_tt), "epoch must be finite");
  Coefficients out = base_;
  for (const Term& t : terms_) {
    if (epoch_mjd_tt < t.t0_mjd && std::isfinite(t.t1_mjd)) continue;  // 2.0: outside [t0, t1)
    if (epoch_mjd_tt >= t.t1_mjd) continue;
    const double dt_y = (epoch_mjd_tt - t.t0_mjd) / kDaysPerYear;
    double f = t.kind == Term::Kind::offset ? 1.0 : dt_y;
    if (t.kind == Term::Kind::cosine) f = std::cos(2 * std::numbers::pi * dt_y / t.period_y);
    if (t.kind == Term::Kind::sine) f = std::sin(2 * std::numbers::pi * dt_y / t.period_y);
    out.c[t.index] += t.c * f;
    out.s[t.index] += t.s * f;
  }
  return out;
}

Coefficients IcgemModel::mean_over_mjd_tt(double begin_mjd_tt, double end_mjd_tt) const {
  GRACELOOP_REQUIRE(std::isfinite(begin_mjd_tt) && std::isfinite(end_mjd_tt) && begin_mjd_tt <= end_mjd_tt,
                    "mean of the coefficients needs a finite interval begin <= end");
  if (begin_mjd_tt == end_mjd_tt) return at_epoch_mjd_tt(begin_mjd_tt);
  Coefficients out = base_;
  for (const Term& t : terms_) {
    // 2.0: the term counts over its overlap with [begin, end] only: its mean there times the overlap's share
    const bool bounded = std::isfinite(t.t1_mjd);
    const double lo = bounded ? std::max(begin_mjd_tt, t.t0_mjd) : begin_mjd_tt, hi = bounded ? std::min(end_mjd_tt, t.t1_mjd) : end_mjd_tt;
    if (!(hi > lo)) continue;
    const double share = (hi - lo) / (end_mjd_tt - begin_mjd_tt);
    const double b = (lo - t.t0_mjd) / kDaysPerYear, e = (hi - t.t0_mjd) / kDaysPerYear;
    double f = t.kind == Term::Kind::offset ? 1.0 : 0.5 * (b + e);  // mean of dt over [b, e]
    if (t.kind == Term::Kind::cosine || t.kind == Term::Kind::sine) {
      const double w = 2 * std::numbers::pi / t.period_y;
      f = t.kind == Term::Kind::cosine ? (std::sin(w * e) - std::sin(w * b)) / (w * (e - b))
                                       : (std::cos(w * b) - std::cos(w * e)) / (w * (e - b));
    }
    out.c[t.index] += t.c * f * share;
    out.s[t.index] += t.s * f * share;
  }
  return out;
}

int IcgemModel::time_variable_degree() const {
  int degree = -1;
  for (const Term& t : terms_) {
    int n = 0;
    while (tri_index(n + 1, 0) <= t.index) ++n;
    degree = std::max(degree, n);
  }
  return degree;
}

std::string format_icgem(const IcgemHeader& h, const Coefficients& cf, const std::vector<std::string>& comments) {
  GRACELOOP_REQUIRE(cf.c.size() == tri_index(cf.degree, cf.degree) + 1 && cf.s.size() == cf.c.size(),
                    "format_icgem: coefficients of degree 0..N in triangular order expected");
  const bool sigmas = h.errors != "no";
  GRACELOOP_REQUIRE(!sigmas || (cf.sigma_c.size() == cf.c.size() && cf.sigma_s.size() == cf.c.size()),
                    "format_icgem: errors '" + h.errors + "' needs sigma_c and sigma_s for every coefficient");
  std::string out;
  char line[256];
  for (const std::string& c : comments) out += c + "\n";
  out += "\nbegin_of_head ==================================================================================\n";
  auto key = [&](const char* k, const std::string& v) {
    std::snprintf(line, sizeof line, "%-24s %s\n", k, v.c_str());
    out += line;
  };
  auto number = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.16e", v);
    return std::string(b);
  };
  key("product_type", "gravity_field");
  key("modelname", h.model_name.empty() ? "unnamed" : h.model_name);
  key("earth_gravity_constant", number(h.gm_m3_s2));
  key("radius", number(h.radius_m));
  key("max_degree", std::to_string(cf.degree));
  key("errors", h.errors);
  key("norm", "fully_normalized");
  key("tide_system", h.tide_system.empty() ? "unknown" : h.tide_system);
  key("format", "icgem2.0");
  out += sigmas ? "key     L    M            C                        S                     sigma C                  sigma S\n"
                : "key     L    M            C                        S\n";
  out += "end_of_head ====================================================================================\n";
  for (int n = 0; n <= cf.degree; ++n)
    for (int m = 0; m <= n; ++m) {
      const std::size_t k = tri_index(n, m);
      if (sigmas)
        std::snprintf(line, sizeof line, "gfc %5d %4d %24.16e %24.16e %24.16e %24.16e\n", n, m, cf.c[k], cf.s[k], cf.sigma_c[k],
                      cf.sigma_s[k]);
      else
        std::snprintf(line, sizeof line, "gfc %5d %4d %24.16e %24.16e\n", n, m, cf.c[k], cf.s[k]);
      out += line;
    }
  return out;
}

IcgemHeader read_icgem_header(const std::filesystem::path& file) {
  require_regular_input(file, "an ICGEM .gfc gravity field", input_limit::gravity_field);
  Parser p(file);
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot open the gravity field file");
  int ln = 0;
  return read_header(p, in, ln, file);
}

}  // namespace graceloop::gravity


