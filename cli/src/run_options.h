// lgt run's options: what the command line can ask of a run, and the run request it
// makes (scenarios::RunRequest). cmd_run.cpp runs it.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <string>
#include <vector>

#include "lgt/render/snapshots.h"
#include "lgt/scenarios/run_scenario.h"

namespace lgt::cli {

struct RunArgs {
  std::string scenario;
  std::string predictor = "default";
  std::string model;
  int seed = 42;
  double scale = 1.0;
  double end_s = -1.0;
  double predict_every_s = 1.0;
  double min_history_s = 1.0;
  std::string results_dir = "lgt-results";
  std::string out;
  bool overwrite = false;
  bool save_forecasts = false;
  bool quiet = false;
  bool serial = false;
  std::vector<std::string> drive;
  std::string drive_mode = "replay";
  double drive_share = 0.0;
  std::vector<std::string> drive_classes, drive_from;
  bool no_counterfactual = false;
  int threads = 0;  // 0: two workers on a machine with 2+ CPU threads, else one
                    // (predictor/README.md, "Threads")
  // Snapshots (pictures of chosen forecasts).
  bool snapshots = false;
  render::SnapshotPolicy snapshot_policy;
  int snapshot_size = 1024;
  std::string snapshot_view = "target";
  std::string animate;  // vehicle id: its forecasts over time as an animation
  std::string animate_format = "gif";
  std::string events;               // scripted events file
  std::size_t snapshot_events = 0;  // pictures per scripted event
};

// Declares every option of `lgt run` on `cmd`, bound to `a` (which must outlive it).
void add_run_options(CLI::App* cmd, RunArgs& a);

// The run the options ask for. Throws lgt::InputError for a missing scenario file or an
// option that needs another (--snapshot-events without --events).
scenarios::RunRequest request_of(const RunArgs& a, const std::atomic<int>& stop);

}  // namespace lgt::cli
