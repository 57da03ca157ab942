// Collecting a dataset: `lgt collect` as a library call. Every (scenario, seed, scale) of
// the request is one SUMO run and one dataset shard in <out>/<split>/, collected here one
// after the other or as one Slurm array job (a task per shard).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lgt/predictor/features.h"
#include "lgt/scenarios/slurm.h"

namespace lgt::scenarios {

struct CollectRequest {
  std::vector<std::string> scenarios;  // bundled names or .sumocfg paths
  std::vector<int> seeds{1};
  std::vector<double> scales{1.0};
  std::filesystem::path out = "data/lgt";
  // Splits are by scenario and seed, never by sample: these scenarios go to test/ whole,
  // runs of these seeds to val/, the rest to train/.
  std::vector<std::string> test_scenarios{"roundabout", "lefthand", "random_net"};
  std::vector<int> val_seeds;
  double end_s = -1.0;         // < 0: each scenario's own end
  double period_s = 1.0;       // between two samples of one vehicle
  double min_history_s = 1.0;  // vehicles observed for less are not sampled
  bool skip_existing = false;  // keep shards that exist (resume a collection)
  bool progress = true;        // SUMO progress line of each run (local runs)
  predictor::FeatureOptions features;
  std::optional<SlurmOptions> slurm;       // one array task per shard instead of local runs
  int slurm_jobs = 0;                      // the array's concurrency limit (0 = none)
  const std::atomic<int>* stop = nullptr;  // Slurm: once non-zero, the job is cancelled
  std::FILE* log = stderr;                 // a line per shard (nullptr: none)
};

// One shard to collect.
struct ShardPlan {
  std::string cfg, name, split;  // the .sumocfg, the scenario name, train|val|test
  int seed = 0;
  double scale = 1.0;
  std::filesystem::path path;  // <out>/<split>/<name>-s<seed>-x<scale>.lgtds
};

// The shards of a request, in order. Throws lgt::InputError for an unknown scenario name.
std::vector<ShardPlan> plan_shards(const CollectRequest& request);

// The `lgt collect` arguments with which one Slurm task collects exactly `shard`.
std::vector<std::string> shard_arguments(const CollectRequest& request, const ShardPlan& shard);

struct CollectReport {
  std::size_t shards = 0;   // planned and not skipped
  std::size_t skipped = 0;  // existed (skip_existing)
  std::size_t samples = 0, dropped = 0;
  std::size_t failed = 0;  // Slurm tasks that failed
  bool interrupted = false;
  bool dry_run = false;      // Slurm: only the job script was written
  std::string slurm_script;  // its path
};

// Collects every shard of the request. Throws lgt::InputError for bad options, a scenario
// SUMO refuses or an output folder that cannot be made.
CollectReport collect_dataset(const CollectRequest& request);

}  // namespace lgt::scenarios
