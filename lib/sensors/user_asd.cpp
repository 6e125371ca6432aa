#include "sensors/user_asd.hpp"

#include <fmt/format.h>
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>

#include "core/hash.hpp"
#include "core/input_file.hpp"
#include "core/tokens.hpp"

namespace graceloop::sensors {

/// One muParser parser with its variable f, evaluated under a lock (a parser holds state).
struct UserAsd::Expression {
  std::string text;
  mutable std::mutex lock;
  mutable double f = 0;
  mu::Parser parser;
  double at(double f_hz) const {
    const std::lock_guard<std::mutex> guard(lock);
    f = f_hz;
    return parser.Eval();
  }
};

namespace {

struct Table {
  std::vector<double> f, asd;
};

/// The table's checks: at least two points, f strictly increasing and > 0, ASD finite and > 0.
void check_table(const Table& t, const std::function<void(std::size_t, const std::string&)>& fail) {
  if (t.f.size() < 2) fail(0, fmt::format("{} point(s): a table needs at least two", t.f.size()));
  for (std::size_t i = 0; i < t.f.size(); ++i) {
    if (!(std::isfinite(t.f[i]) && t.f[i] > 0)) fail(i, fmt::format("frequency {:g} Hz: expected a finite frequency > 0", t.f[i]));
    if (i > 0 && !(t.f[i] > t.f[i - 1]))
      fail(i, fmt::format("frequency {:g} Hz after {:g} Hz: expected strictly increasing frequencies", t.f[i], t.f[i - 1]));
    if (!(std::isfinite(t.asd[i]) && t.asd[i] > 0))
      fail(i, fmt::format("ASD {:g}: expected a finite value > 0 (the table is interpolated in log ASD)", t.asd[i]));
  }
}

/// A table file's text, read once (it is parsed, and hashed for the identity).
std::string table_file_text(const std::filesystem::path& path) {
  require_regular_input(path, "an ASD table (two columns: frequency [Hz], ASD)", input_limit::text_table);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string()}, "cannot open the ASD table");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// A table file: two numbers per line; '#' starts a comment; one header line of words may
/// come before the first number. `path` names it in messages.
Table parse_table_file(const std::string& text, const std::filesystem::path& path) {
  std::istringstream in(text);
  Table t;
  std::vector<int> lines;
  std::string line;
  bool header_allowed = true;
  for (int no = 1; std::getline(in, line); ++no) {
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    const std::vector<std::string> tokens = split_tokens(line);
    if (tokens.empty()) continue;
    const bool words = std::none_of(tokens.front().begin(), tokens.front().end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (header_allowed && words) {  // "frequency_hz, asd"
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    const InputLocation where{path.string(), no};
    if (tokens.size() != 2)
      throw InputError(where, fmt::format("{} columns: expected two, frequency [Hz] and ASD", tokens.size()));
    t.f.push_back(parse_number(tokens[0], where, "a frequency [Hz]"));
    t.asd.push_back(parse_number(tokens[1], where, "an ASD value"));
    lines.push_back(no);
  }
  check_table(t, [&](std::size_t i, const std::string& problem) {
    throw InputError({path.string(), lines.empty() ? 0 : lines[std::min(i, lines.size() - 1)]}, problem);
  });
  return t;
}

}  // namespace

UserAsd UserAsd::read(const config::Node& n, const std::string& unit, const std::string& what) {
  UserAsd u;
  const bool doc = n.documenting();
  const int given = int(n.has("points")) + int(n.has("file")) + int(n.has("expression"));
  if (!doc && given != 1)
    n.fail(n.has("points") ? "points" : n.has("file") ? "file" : "expression",
           given == 0 ? "missing: " + what + " needs one of points, file or expression"
                      : "points, file and expression are alternatives: give one");
  Table t;
  if (doc || n.has("points")) {
    const auto points = n.get<std::vector<std::vector<double>>>("points", {}, "Hz, " + unit,
                                                                "the table inline: [[f_hz, asd], ...] (" + what + ")");
    for (const auto& p : points) {
      if (p.size() != 2) n.fail("points", fmt::format("a point of {} values: expected [f_hz, asd]", p.size()));
      t.f.push_back(p[0]);
      t.asd.push_back(p[1]);
    }
    if (!doc) check_table(t, [&](std::size_t i, const std::string& problem) { n.fail("points", fmt::format("point {}: {}", i + 1, problem)); });
    u.source_ = fmt::format("table of {} points", t.f.size());
  }
  if (doc || n.has("file")) {
    const auto name = n.get<std::string>("file", "", "", "the table in a text file, relative to this file: f [Hz] and ASD per line (" + what + ")");
    if (!doc) {
      const std::filesystem::path path = std::filesystem::path(n.file()).parent_path() / name;
      const std::string text = table_file_text(path);
      t = parse_table_file(text, path);
      u.identity_ = "asd table " + name + " sha256 " + sha256_hex(text);
      u.source_ = fmt::format("table {} of {} points", name, t.f.size());
    }
  }
  if (doc || n.has("expression")) {
    const auto text = n.get<std::string>("expression", "", unit, "the ASD as an expression of f [Hz], muParser syntax (" + what + ")");
    if (!doc) {
      auto e = std::make_shared<Expression>();
      e->text = text;
      try {
        e->parser.DefineVar("f", &e->f);
        e->parser.SetExpr(text);
        e->at(1e-3);
      } catch (const mu::Parser::exception_type& err) {
        n.fail("expression", fmt::format("'{}': {} (at character {})", text, err.GetMsg(), err.GetPos() + 1));
      }
      for (int i = 0; i < 200; ++i) {
        const double f = 1e-7 * std::pow(1e8, i / 199.0);
        const double v = e->at(f);
        if (!(std::isfinite(v) && v >= 0)) n.fail("expression", fmt::format("'{}' is {:g} at f = {:.3g} Hz: expected a finite ASD >= 0 on 1e-7..10 Hz", text, v, f));
      }
      u.expression_ = std::move(e);
      u.source_ = "expression " + text;
    }
  }
  for (std::size_t i = 0; i < t.f.size(); ++i) {
    u.log_f_.push_back(std::log(t.f[i]));
    u.log_asd_.push_back(std::log(t.asd[i]));
  }
  return u;
}

double UserAsd::at(double f_hz) const {
  if (expression_) return expression_->at(f_hz);
  GRACELOOP_REQUIRE(log_f_.size() >= 2, "a user ASD was read before use");
  const double x = std::log(f_hz);
  if (x <= log_f_.front()) return std::exp(log_asd_.front());
  if (x >= log_f_.back()) return std::exp(log_asd_.back());
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(log_f_.begin(), log_f_.end(), x) - log_f_.begin()) - 1;
  const double w = (x - log_f_[i]) / (log_f_[i + 1] - log_f_[i]);
  return std::exp(log_asd_[i] + w * (log_asd_[i + 1] - log_asd_[i]));
}

double UserAsd::f_min_hz() const { return expression_ ? 0.0 : std::exp(log_f_.front()); }
double UserAsd::f_max_hz() const { return expression_ ? std::numeric_limits<double>::infinity() : std::exp(log_f_.back()); }

std::string UserAsd::describe() const { return source_; }

void UserAsd::check_covers(double f_lo_hz, double f_hi_hz, const InputLocation& where, const std::string& name) const {
  // Relative slack for the table's printed frequencies (e.g. 0.1 Hz Nyquist written as 0.1).
  const double slack = 1e-9;
  if (f_min_hz() > f_lo_hz * (1 + slack) || f_max_hz() < f_hi_hz * (1 - slack))
    throw InputError(where, fmt::format("{}: the {} covers {:.4g} to {:.4g} Hz, but the noise series needs {:.4g} to {:.4g} Hz "
                                        "(its floor f_floor_hz to its Nyquist frequency): extend the table",
                                        name, describe(), f_min_hz(), f_max_hz(), f_lo_hz, f_hi_hz));
}

std::string identity_lines(const std::vector<const UserAsd*>& terms) {
  std::string out;
  for (const UserAsd* t : terms)
    if (!t->identity().empty()) out += "\n# " + t->identity();
  return out;
}

UserTerm read_user_term(const config::Node& n, const std::string& unit, const std::string& what) {
  UserTerm t;
  t.name = n.require<std::string>("name", "", "term name");
  t.source = n.require<std::string>("source", "", "literature the values come from, or 'assumption: why'");
  t.assumption = n.get<bool>("assumption", false, "", "true where no source gives the value");
  t.asd = UserAsd::read(n, unit, what);
  return t;
}

}  // namespace graceloop::sensors
