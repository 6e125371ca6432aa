#include "campaign/slurm.hpp"

#include <cctype>
#include <cstdio>

#include "core/error.hpp"
#include "io/layout.hpp"
#include "io/text.hpp"

namespace graceloop::campaign {

namespace {


/// The script's first lines: every #SBATCH directive must come before the first command
/// (sbatch stops reading directives there). The log file is given by submit.sh (--output).
std::string header(const Campaign& c, const std::string& job, const Resources& r,
                   const std::string& extra_directives = "") {
  std::string h = "#!/bin/bash\n# Written by `graceloop slurm` for campaign '" + c.name + "'.\n";
  h += "#SBATCH --job-name=" + c.name + "-" + job + "\n";
  h += "#SBATCH --ntasks=" + std::to_string(r.ntasks) + "\n";
  h += "#SBATCH --cpus-per-task=" + std::to_string(r.cpus) + "\n";
  if (!r.time.empty()) h += "#SBATCH --time=" + r.time + "\n";
  if (!r.mem.empty()) h += "#SBATCH --mem=" + r.mem + "\n";
  if (!c.slurm.partition.empty()) h += "#SBATCH --partition=" + c.slurm.partition + "\n";
  if (!c.slurm.account.empty()) h += "#SBATCH --account=" + c.slurm.account + "\n";
  h += extra_directives;
  h += "set -euo pipefail\nexport OPENBLAS_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}\n";
  return h;
}

/// `text` for a message: at most 200 characters, control characters as \xNN.
std::string printable(const std::string& text) {
  std::string out;
  for (const char ch : text.substr(0, 200)) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u != 0x7f) {
      out += ch;
      continue;
    }
    char code[8];
    std::snprintf(code, sizeof code, "\\x%02x", u);
    out += code;
  }
  return out;
}

}  // namespace

std::string shell_quote(const std::string& text, const std::string& what) {
  std::string q = "'";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (u < 0x20 || u == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", u);
      throw InputError({printable(text), 0, what}, std::string("contains the control character ") + code +
                                                       ", which cannot be written into a job script");
    }
    if (ch == '\'') q += "'\\''";
    else q += ch;
  }
  return q + "'";
}

std::string sbatch_folder(const std::filesystem::path& folder, const std::string& what) {
  std::string out;
  for (const char ch : folder.string()) {
    if (ch == '\\')
      throw InputError({printable(folder.string()), 0, what},
                       "contains a backslash, which turns off sbatch's log-name patterns (%A, %a, %j); "
                       "choose a run directory (--run-dir) without it");
    out += ch == '%' ? std::string("%%") : std::string(1, ch);
  }
  return out;
}

namespace {

/// Whether a scenario's recovery joins other scenarios' pairs (gfr.pairs): its gfr task then
/// waits for every prepare task, not only its own.
bool joins_pairs(const Campaign& c) {
  for (const Scenario& sc : c.scenarios) {
    const YAML::Node root = YAML::Load(sc.text);
    if (root["gfr"] && root["gfr"]["pairs"] && root["gfr"]["pairs"].size() > 0) return true;
  }
  return false;
}

}  // namespace

std::vector<SlurmScript> slurm_scripts(const Campaign& c, const SlurmScriptOptions& o) {
  const std::filesystem::path logs = o.run_directory / layout::run::slurm_logs.path;
  const std::string run = shell_quote(o.executable.string(), "--executable") + " run " +
                          shell_quote(o.campaign_file.string(), "the campaign file") + " -o " +
                          shell_quote(o.run_directory.string(), "--run-dir");
  const std::string log_folder = shell_quote(sbatch_folder(logs, "--run-dir"), "--run-dir");
  const std::string array = "#SBATCH --array=0-" + std::to_string(c.scenarios.size() - 1) + "\n";
  const std::string mpi = o.launcher == "mpirun" ? "mpirun -np \"$SLURM_NTASKS\" " : "srun ";
  // Only the stages the campaign names: a task of a stage it leaves out would run it anyway.
  std::string preparing;
  for (const std::string& stage : preparing_stages)
    if (c.runs(stage)) preparing += (preparing.empty() ? "" : ",") + stage;
  const std::string none = ": # the campaign names none of these stages: nothing to do (the job keeps the chain)\n";
  return {
      {"prepare.sbatch", header(c, "prepare", c.slurm.prepare, array) +
                             "# " + (preparing.empty() ? std::string("lut, orbit, noise, lifetime") : preparing) + " of scenario $SLURM_ARRAY_TASK_ID\n" +
                             (preparing.empty() ? none : run + " --scenario-index \"$SLURM_ARRAY_TASK_ID\" --stages " + preparing + "\n")},
      {"gfr.sbatch", header(c, "gfr", c.slurm.gfr, array) +
                         "# gravity recovery of scenario $SLURM_ARRAY_TASK_ID on all ranks of the job\n" +
                         (c.runs("gfr") ? mpi + run + " --scenario-index \"$SLURM_ARRAY_TASK_ID\" --stages gfr\n" : none)},
      {"report.sbatch", header(c, "report", c.slurm.report) + run + " --stages report\n"},
      {"submit.sh",
       "#!/bin/bash\n# Submits campaign '" + c.name + "': prepare array -> gfr array (" +
           std::string(joins_pairs(c) ? "after every prepare task: a recovery joins other scenarios' pairs" : "task by task") + ") -> report.\n"
       "set -euo pipefail\ncd \"$(dirname \"$0\")\"\n"
       "logs=" + log_folder + "\n"
       "prepare=$(sbatch --parsable --output=\"$logs/prepare_%A_%a.log\" prepare.sbatch)\n"
       "gfr=$(sbatch --parsable --output=\"$logs/gfr_%A_%a.log\" --dependency=" + std::string(joins_pairs(c) ? "afterok" : "aftercorr") +
           ":$prepare gfr.sbatch)\n"
       "report=$(sbatch --parsable --output=\"$logs/report_%j.log\" --dependency=afterok:$gfr report.sbatch)\n"
       "echo \"prepare=$prepare gfr=$gfr report=$report\"\n"}};
}

std::filesystem::path write_slurm_scripts(const Campaign& c, const SlurmScriptOptions& o,
                                          const std::filesystem::path& dir) {
  const std::vector<SlurmScript> scripts = slurm_scripts(c, o);  // checks everything first
  std::filesystem::create_directories(dir);
  std::filesystem::create_directories(o.run_directory / layout::run::slurm_logs.path);
  for (const SlurmScript& s : scripts) io::write_text_file(dir / s.name, s.text, true);
  return dir / "submit.sh";
}

}  // namespace graceloop::campaign
