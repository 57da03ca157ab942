// lgt train: train the LGT model on dataset shards written by `lgt collect`. The options
// are in train_options.cpp; the training itself is predictor::train_on_shards (train.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/lgt_options.h"
#include "lgt/predictor/train.h"
#include "run_common.h"
#include "train_launcher.h"
#include "train_options.h"

namespace lgt::cli {
namespace {
namespace fs = std::filesystem;

int run(TrainArgs& a) {
  auto& o = a.options;
  auto& d = a.shards;
  if (!a.data.empty()) {
    if (d.train.empty()) d.train.push_back((fs::path(a.data) / "train").string());
    if (d.val.empty() && fs::exists(fs::path(a.data) / "val")) {
      d.val.push_back((fs::path(a.data) / "val").string());
    }
  }
  if (d.train.empty()) throw InputError("train: give --data or --train");
  if (o.checkpoint.empty()) throw InputError("train: give -o/--out (the checkpoint)");
  if (a.no_rpe_bias) o.model.use_rpe_bias = false;
  if (a.no_spd) o.model.use_spd = false;
  if (a.no_local) o.model.use_local_attention = false;
  if (!a.path_sampling.empty()) o.model.path_sampling = o.init_path_sampling = a.path_sampling;
  if (a.path_profiles > 0) o.model.path_profiles = o.init_path_profiles = a.path_profiles;
  if (a.rule_profiles >= 0) o.model.rule_profiles = o.init_rule_profiles = a.rule_profiles;
  if (!a.traffic_ahead.empty()) {
    o.model.traffic_ahead = a.traffic_ahead == "on";
    o.init_traffic_ahead = a.traffic_ahead;
  }
  if (!a.junction_priority.empty()) {
    o.model.junction_priority = a.junction_priority == "on";
    o.init_junction_priority = a.junction_priority;
  }
  if (!a.rule_leader_trend.empty()) {
    o.model.rule_leader_trend = a.rule_leader_trend == "on";
    o.init_rule_leader_trend = a.rule_leader_trend;
  }
  // Before the ranks start: their logs go beside the checkpoint, in a folder that may be new.
  prepare_output_file("-o", o.checkpoint);
  if (a.launch_ranks > 0) return launch_local_ranks(a.launch_ranks, o.checkpoint);
  InterruptGuard guard("lgt train");
  o.stop = &guard.flag();
  const predictor::ShardTrainResult run = predictor::train_on_shards(o, d);
  if (run.interrupted_loading) {
    std::fprintf(stderr, "lgt train: %s while loading: nothing trained, %s untouched\n",
                 signal_name(guard.signal()), o.checkpoint.c_str());
    return guard.exit_code();
  }
  const predictor::TrainResult& r = run.result;
  std::printf("lgt train: %d epochs, %.1f min training, %zu samples seen, %.0f samples/s%s -> %s\n",
              r.epochs_done, r.elapsed_s / 60.0, r.samples_seen, r.samples_per_s,
              r.stopped_by_time ? " (stopped by --max-minutes)"
              : r.interrupted   ? " (interrupted; --resume continues)"
                                : "",
              o.checkpoint.c_str());
  if (!r.history.empty() && r.history.back().val_count > 0) {
    const auto& e = r.history.back();
    std::printf(
        "  last epoch: val minADE6 %.3f minFDE6 %.3f MR6 %.3f minADE1 %.3f minFDE1 %.3f MR1 %.3f "
        "(n=%zu)\n",
        e.val_min_ade6, e.val_min_fde6, e.val_mr6, e.val_min_ade1, e.val_min_fde1, e.val_mr1,
        e.val_count);
  }
  std::fprintf(stderr, "train: rank %d: parameter hash %016llx\n", o.distributed.rank,
               static_cast<unsigned long long>(r.parameter_hash));
  if (o.distributed.world_size > 1) {
    if (o.distributed.rank == 0) {
      std::printf(
          "  data-parallel: %d ranks; all-reduce %zu calls, %.1f MB each, %.1f s in all (%.0f%% "
          "of training)\n",
          o.distributed.world_size, r.allreduce_calls,
          r.allreduce_calls ? r.allreduce_bytes / 1e6 / r.allreduce_calls : 0.0, r.allreduce_s,
          100.0 * r.allreduce_s / std::max(r.elapsed_s, 1e-9));
    }
  }
  return r.interrupted ? guard.exit_code() : 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand(
      "train",
      "Train the LGT model on dataset shards (lgt collect): Adam, batch 64, lr 5e-4 stepping\n"
      "down to 1e-4 once --lr-decay-at of the run (epochs or --max-minutes) is done; loss =\n"
      "smooth-L1 on the best mode + confidence loss (--cls-loss) + goal. Validation metrics and "
      "an\n"
      "atomic checkpoint after every epoch (plus <out>.best.pt on a new best val minFDE6);\n"
      "--resume continues a run from its checkpoint; --max-minutes, SIGINT and SIGTERM save and\n"
      "stop cleanly (a signal: the epoch so far, without validation; exit 130 / 143).");
  add_train_options(cmd, *a);
  cmd->callback([a] { exit_code() = run(*a); });
}

}  // namespace

LGT_REGISTER_COMMAND(61, add);

}  // namespace lgt::cli
