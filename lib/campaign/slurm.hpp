// Slurm job scripts for a campaign (`graceloop slurm JOB.yaml -o DIR`):
//   prepare.sbatch  a job array, one task per scenario (SLURM_ARRAY_TASK_ID selects it):
//                   lut + orbit + noise; logs DIR/logs/prepare_%A_%a.log
//   gfr.sbatch      a job array of MPI jobs (ntasks ranks each), task i after prepare task i
//                   succeeded (--dependency=aftercorr)
//   report.sbatch   the report, after every gfr task succeeded (afterok)
//   submit.sh       submits the three with their dependencies and log files (--output, on
//                   sbatch's command line, so that every path is shell-quoted) and prints the
//                   job ids
// A failed task cancels what depends on it when the cluster has
// DependencyParameters=kill_invalid_depend (else it stays pending with DependencyNeverSatisfied).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"

namespace graceloop::campaign {

struct SlurmScriptOptions {
  std::filesystem::path campaign_file;  ///< absolute path of the job file
  std::filesystem::path run_directory;  ///< absolute path of the run directory
  std::filesystem::path executable;     ///< absolute path of graceloop
  std::string launcher = "srun";        ///< "srun" or "mpirun" for the MPI steps
};

/// `text` as one word of a bash command line: in single quotes, each ' written as '\''. A
/// control character (newline, carriage return, tab, ...) is an InputError naming `what`:
/// quoted or not, it would end a line of a script that sbatch or a reader splits by lines.
std::string shell_quote(const std::string& text, const std::string& what);

/// The Slurm log folder as sbatch's --output takes it: % written %% (sbatch's file-name
/// patterns); an InputError naming `what` for a backslash, which would turn the patterns off.
std::string sbatch_folder(const std::filesystem::path& folder, const std::string& what);

/// The scripts of a campaign, composed (and every value and path checked) before anything is
/// written: file name and text of each. Every value of the campaign that reaches a script was
/// checked when the campaign was read (names, Slurm keys: campaign.cpp); every path is written
/// by shell_quote; #SBATCH lines hold only those checked values and numbers.
struct SlurmScript {
  std::string name;  ///< e.g. "prepare.sbatch"
  std::string text;
};
std::vector<SlurmScript> slurm_scripts(const Campaign& campaign, const SlurmScriptOptions& options);

/// Writes the scripts into `directory` (created, each atomically) and creates the run
/// directory's log folder; returns the path of submit.sh.
std::filesystem::path write_slurm_scripts(const Campaign& campaign, const SlurmScriptOptions& options,
                                          const std::filesystem::path& directory);

}  // namespace graceloop::campaign
