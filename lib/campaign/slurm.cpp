#include "campaign/slurm.hpp"

#include "core/error.hpp"
#include "io/layout.hpp"
#include "io/text.hpp"

namespace graceloop::campaign {

namespace {

std::string quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// The script's first lines: every #SBATCH directive must come before the first command
/// (sbatch stops reading directives there).
std::string header(const Campaign& c, const std::string& job, const Resources& r, const std::filesystem::path& logs,
                   const std::string& log_pattern, const std::string& extra_directives = "") {
  std::string h = "#!/bin/bash\n# Written by `graceloop slurm` for campaign '" + c.name + "'.\n";
  h += "#SBATCH --job-name=" + c.name + "-" + job + "\n";
  h += "#SBATCH --output=" + (logs / log_pattern).string() + "\n";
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

}  // namespace

std::filesystem::path write_slurm_scripts(const Campaign& c, const SlurmScriptOptions& o,
                                          const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::filesystem::path logs = o.run_directory / layout::run::slurm_logs.path;
  std::filesystem::create_directories(logs);
  std::string run = quote(o.executable) + " run " + quote(o.campaign_file) + " -o " + quote(o.run_directory);
  std::string array = "#SBATCH --array=0-" + std::to_string(c.scenarios.size() - 1) + "\n";
  std::string mpi = o.launcher == "mpirun" ? "mpirun -np \"$SLURM_NTASKS\" " : "srun ";

  io::write_text_file(dir / "prepare.sbatch", header(c, "prepare", c.slurm.prepare, logs, "prepare_%A_%a.log", array) +
                                         "# lut, orbit and noise of scenario $SLURM_ARRAY_TASK_ID\n" + run +
                                         " --scenario-index \"$SLURM_ARRAY_TASK_ID\" --stages lut,orbit,noise\n", true);
  io::write_text_file(dir / "gfr.sbatch", header(c, "gfr", c.slurm.gfr, logs, "gfr_%A_%a.log", array) +
                                     "# gravity recovery of scenario $SLURM_ARRAY_TASK_ID on all ranks of the job\n" +
                                     mpi + run + " --scenario-index \"$SLURM_ARRAY_TASK_ID\" --stages gfr\n", true);
  io::write_text_file(dir / "report.sbatch",
             header(c, "report", c.slurm.report, logs, "report_%j.log") + run + " --stages report\n", true);
  std::string submit =
      "#!/bin/bash\n# Submits campaign '" + c.name + "': prepare array -> gfr array (task by task) -> report.\n"
      "set -euo pipefail\ncd \"$(dirname \"$0\")\"\n"
      "prepare=$(sbatch --parsable prepare.sbatch)\n"
      "gfr=$(sbatch --parsable --dependency=aftercorr:$prepare gfr.sbatch)\n"
      "report=$(sbatch --parsable --dependency=afterok:$gfr report.sbatch)\n"
      "echo \"prepare=$prepare gfr=$gfr report=$report\"\n";
  io::write_text_file(dir / "submit.sh", submit, true);
  return dir / "submit.sh";
}

}  // namespace graceloop::campaign
