// The runs of a lifetime and their part files (see runs.hpp).
#include "lifetime/runs.hpp"

#include <spdlog/spdlog.h>

#include <fstream>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "io/signal_cleanup.hpp"

namespace graceloop::lifetime {

std::filesystem::path parts_dir(const std::filesystem::path& out) { return out.string() + ".parts"; }

namespace {

std::filesystem::path part_path(const std::filesystem::path& out, const std::string& sat, double factor) {
  return parts_dir(out) / fmt::format("{}_c_d_x{:.4f}.txt", sat, factor);
}

constexpr const char* kPartMagic = "graceloop lifetime part 2";

/// A run as a part file: magic and identity, the result, the revolutions (full precision).
void write_part(const std::filesystem::path& path, const std::string& identity, const Run& r) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  const io::RemovedOnSignal removal(tmp);
  {
    std::ofstream o(tmp, std::ios::trunc);
    o << kPartMagic << ' ' << identity << '\n';
    o << fmt::format("{} {:.17g} {} {:.17g} {:.17g} {} {:.17g} {:.17g} {}\n", r.satellite, r.c_d_factor, reason_name(r.reason),
                     r.end_t_s, r.propellant_used_kg, r.steps, r.mean_thrust_N, r.wall_s, r.revolution_t_s.size());
    for (std::size_t i = 0; i < r.revolution_t_s.size(); ++i) o << fmt::format("{:.17g} {:.17g}\n", r.revolution_t_s[i], r.mean_height_m[i]);
    o.flush();
    if (!o.good()) throw Error("writing " + tmp.string() + " failed (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

/// The run a part file holds when it is complete and of this identity.
std::optional<Run> read_part(const std::filesystem::path& path, const std::string& identity) {
  std::ifstream in(path);
  std::string magic_line;
  if (!in || !std::getline(in, magic_line) || magic_line != std::string(kPartMagic) + ' ' + identity) return std::nullopt;
  Run r;
  std::string reason;
  std::size_t n = 0;
  if (!(in >> r.satellite >> r.c_d_factor >> reason >> r.end_t_s >> r.propellant_used_kg >> r.steps >> r.mean_thrust_N >> r.wall_s >> n))
    return std::nullopt;
  r.reason = reason == "floor" ? Reason::floor : reason == "propellant" ? Reason::propellant : Reason::max_years;
  r.revolution_t_s.resize(n);
  r.mean_height_m.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    if (!(in >> r.revolution_t_s[i] >> r.mean_height_m[i])) return std::nullopt;
  return r;
}

struct Unit {
  int satellite;
  double factor;
};

}  // namespace

std::optional<std::vector<std::string>> run_all(const parallel::Comm& world, const dynamics::Scenario& sc, const Settings& settings,
                                                double span_s, const std::filesystem::path& output, int stop_after) {
  const std::string identity = sha256_hex(configuration(sc, settings, span_s));
  parallel::collective(world, [&] { std::filesystem::create_directories(parts_dir(output)); });
  std::vector<Unit> units;
  for (const std::string& name : settings.satellites) {
    const int k = name == sc.satellites[0].name ? 0 : 1;
    units.push_back({k, 1.0});
    for (double f : settings.c_d_factors) units.push_back({k, f});
  }
  int finished = 0;
  bool stopped = false;
  parallel::collective(world, [&] {
    std::unique_ptr<const Span> shared;  // built once per rank, when a run needs it
    for (std::size_t i = 0; i < units.size(); ++i) {
      if (static_cast<int>(i % world.size()) != world.rank()) continue;
      const Unit& u = units[i];
      const auto part = part_path(output, sc.satellites[u.satellite].name, u.factor);
      if (read_part(part, identity)) {
        spdlog::info("lifetime {} {}: c_D x{:.2f} taken from {}", sc.name, sc.satellites[u.satellite].name, u.factor, part.string());
        continue;
      }
      if (stop_after >= 0 && finished >= stop_after) {
        stopped = true;
        break;
      }
      if (!shared) shared = std::make_unique<const Span>(sc, settings, span_s);
      const Run r = propagate(sc, settings, *shared, u.satellite, u.factor, true);
      spdlog::info("lifetime {} {}: c_D x{:.2f}: {:.2f} years ({}), {} steps in {:.1f} s ({:.1f} s per simulated year)", sc.name,
                   r.satellite, u.factor, r.years(), reason_name(r.reason), r.steps, r.wall_s, r.years() > 0 ? r.wall_s / r.years() : 0.0);
      write_part(part, identity, r);
      ++finished;
    }
  });
  if (world.max(stopped ? 1.0 : 0.0) > 0) {
    spdlog::warn("lifetime {}: stopped as asked; the finished runs are in {}", sc.name, parts_dir(output).string());
    return std::nullopt;
  }
  world.barrier();
  std::vector<std::string> lines;
  parallel::collective(world, [&] {
    if (world.rank() != 0) return;
    std::vector<Run> nominal;                   // per satellite run, in the settings' order
    std::vector<std::vector<Run>> sensitivity;  // its sensitivity runs
    for (const Unit& u : units) {  // each satellite's nominal unit comes first
      const auto part = part_path(output, sc.satellites[u.satellite].name, u.factor);
      std::optional<Run> r = read_part(part, identity);
      if (!r) throw Error("lifetime: the run " + part.string() + " is missing after all ranks finished");
      if (u.factor == 1.0) {
        nominal.push_back(*r);
        sensitivity.emplace_back();
      } else {
        sensitivity.back().push_back(*r);
      }
    }
    write_lifetime_file(output, sc, settings, span_s, nominal, sensitivity);
    for (std::size_t k = 0; k < nominal.size(); ++k) lines.push_back(summary_line(sc, nominal[k], sensitivity[k]));
    std::filesystem::remove_all(parts_dir(output));
  });
  return lines;
}

}  // namespace graceloop::lifetime
