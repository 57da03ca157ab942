// lgt train's options: the training run the command line asks for. cmd_train.cpp runs it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "lgt/predictor/train.h"

namespace lgt::cli {

struct TrainArgs {
  std::string data;  // folder with train/ and val/
  predictor::TrainData shards;
  bool no_rpe_bias = false, no_spd = false, no_local = false;
  std::string path_sampling;      // "" = the default (new model) or the checkpoint's (--init)
  std::string traffic_ahead;      // "on" / "off"; "" = off (new model) or the checkpoint's (--init)
  std::string junction_priority;  // the same
  std::string rule_leader_trend;  // the same (no input: the rule's leader, for either)
  int path_profiles = 0;          // 0 = the default (new model) or the checkpoint's (--init)
  int rule_profiles = -1;         // < 0 = the default (new model) or the checkpoint's (--init)
  int launch_ranks = 0;           // --ranks: start this many local ranks (train_launcher.h)
  predictor::TrainOptions options;
};

// Declares every option of `lgt train` on `cmd`, bound to `a` (which must outlive it).
void add_train_options(CLI::App* cmd, TrainArgs& a);

}  // namespace lgt::cli
