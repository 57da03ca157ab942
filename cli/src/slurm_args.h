// The Slurm options `lgt suite` and `lgt collect` share (--backend slurm; docs/cluster.md).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lgt/scenarios/slurm.h"

namespace lgt::cli {

struct SlurmArgs {
  std::string backend = "local";
  scenarios::SlurmOptions slurm;
};

// --backend, --partition, --time, --mem, --cpus-per-task, --sbatch-arg, --dry-run, --poll.
void add_slurm_options(CLI::App& cmd, SlurmArgs& args);

// The Slurm options when --backend slurm, else none. Throws lgt::InputError for Slurm-only
// options given with the local backend (they would be ignored without a word).
std::optional<scenarios::SlurmOptions> slurm_options(const CLI::App& cmd, const SlurmArgs& args);

// A Slurm backend's progress on stderr: "slurm: N pending, M running", when it changes.
void print_queue_changes(scenarios::SlurmOptions& options, const std::string& command);

}  // namespace lgt::cli
