// `graceloop slurm JOB.yaml -o DIR`: writes the Slurm scripts of a campaign (an array job per
// scenario for lut+orbit+noise, a dependent MPI array for the gravity recovery, a report job).
#include <cstdio>
#include <unistd.h>

#include "campaign/slurm.hpp"
#include "command.hpp"
#include "io/guard.hpp"

namespace {

using namespace graceloop;

std::filesystem::path own_executable() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path("graceloop") : p;
}

app::Registration reg("slurm", "Write Slurm job scripts for a campaign (array + dependent MPI jobs + report)",
                      [](CLI::App& cmd) -> app::Action {
  struct Options {
    std::string job, scripts, run_dir, executable, launcher = "srun";
  };
  auto o = std::make_shared<Options>();
  cmd.add_option("job", o->job, "Campaign file (jobs/*.yaml)")->required();
  cmd.add_option("-o,--scripts", o->scripts, "Folder for the scripts")->required();
  cmd.add_option("--run-dir", o->run_dir, "Run directory the jobs write into (default: <scripts>/run)");
  cmd.add_option("--executable", o->executable,
                 "graceloop executable the jobs run, as the compute nodes see it (default: this one)");
  cmd.add_option("--launcher", o->launcher, "MPI launcher inside the allocation")->check(CLI::IsMember({"srun", "mpirun"}));
  return [o](const parallel::Comm& world) {
    if (world.rank() != 0) return 0;
    auto c = campaign::read_campaign(o->job);
    auto scripts = std::filesystem::absolute(o->scripts);
    auto run_dir = o->run_dir.empty() ? scripts / "run" : std::filesystem::absolute(o->run_dir);
    const campaign::SlurmScriptOptions options{
        std::filesystem::absolute(o->job), run_dir,
        o->executable.empty() ? own_executable() : std::filesystem::absolute(o->executable), o->launcher};
    campaign::slurm_scripts(c, options);  // every value and path checked before anything is written
    const io::OutputClaim claim({{scripts, true}}, {o->job}, "-o", "graceloop slurm -o " + scripts.string());
    auto submit = campaign::write_slurm_scripts(c, options, scripts);
    std::printf("%s\n", submit.c_str());
    return 0;
  };
});

}  // namespace
