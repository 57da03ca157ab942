#include "slurm_args.h"

#include <cstdio>
#include <memory>

#include "commands.h"
#include "lgt/maps/error.h"

namespace lgt::cli {

namespace {
const char* const kSlurmOnly[] = {"--partition",  "--time",    "--mem", "--cpus-per-task",
                                  "--sbatch-arg", "--dry-run", "--poll"};
}

void add_slurm_options(CLI::App& cmd, SlurmArgs& a) {
  auto& o = a.slurm;
  cmd.add_option("--backend", a.backend,
                 "where the runs go: local (processes on this machine) or slurm (one sbatch "
                 "array job, followed with squeue; folders on shared storage)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  const auto group = "Slurm (--backend slurm)";
  cmd.add_option("--partition", o.partition, "sbatch --partition (default: the cluster's)")
      ->group(group);
  cmd.add_option("--time", o.time_limit, "sbatch --time per task")
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--mem", o.memory, "sbatch --mem per task")->capture_default_str()->group(group);
  cmd.add_option("--cpus-per-task", o.cpus_per_task,
                 "sbatch --cpus-per-task; also each task's LibTorch threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str()
      ->group(group);
  cmd.add_option("--sbatch-arg", o.extra_args,
                 "one more sbatch option for the job script, e.g. --sbatch-arg=--qos=long "
                 "(repeatable)")
      ->allow_extra_args(false)
      ->group(group);
  cmd.add_flag("--dry-run", o.dry_run,
               "write the job script and print the sbatch command, submit nothing")
      ->group(group);
  cmd.add_option("--poll", o.poll_s, "seconds between two squeue calls")
      ->check(finite_in(0.05, 600.0))
      ->capture_default_str()
      ->group(group);
}

std::optional<scenarios::SlurmOptions> slurm_options(const CLI::App& cmd, const SlurmArgs& a) {
  if (a.backend == "slurm") return a.slurm;
  for (const char* name : kSlurmOnly) {
    if (cmd.count(name) > 0) {
      throw InputError(std::string(name) + " is an option of --backend slurm (the backend is " +
                       a.backend + ")");
    }
  }
  return std::nullopt;
}

void print_queue_changes(scenarios::SlurmOptions& o, const std::string& command) {
  auto last = std::make_shared<std::pair<std::size_t, std::size_t>>(SIZE_MAX, SIZE_MAX);
  o.on_poll = [last, command](std::size_t pending, std::size_t running) {
    if (*last == std::make_pair(pending, running)) return;
    *last = {pending, running};
    std::fprintf(stderr, "%s: slurm: %zu pending, %zu running\n", command.c_str(), pending,
                 running);
  };
}

}  // namespace lgt::cli
