// Training the LGT model on dataset shards (Adam, smooth-L1 + confidence + goal loss).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lgt/predictor/dataset.h"
#include "lgt/predictor/lgt_options.h"

namespace lgt::predictor {

// Data-parallel training over LibTorch's c10d with the Gloo process group: every rank runs
// train_lgt on its own share of the samples; the gradients are averaged over the ranks
// after every step (one all-reduce), rank 0 validates and writes the checkpoints. All
// ranks agree on the steps of an epoch (the smallest share's), on the learning rate
// (rank 0's clock) and on stopping (any rank's signal, rank 0's time budget). World size 1
// is today's single-process training, unchanged. Docs: docs/cluster.md.
struct DistributedOptions {
  int world_size = 1;
  int rank = 0;
  std::string master = "127.0.0.1:29500";  // rank 0's host:port (the rendezvous store)
  double timeout_s = 1800.0;               // rendezvous and collective time-out
};

struct TrainOptions {
  std::string checkpoint;  // written (atomically) after every epoch; read by resume
  bool resume = false;     // continue from `checkpoint` (weights, optimizer, epoch, clock)
  // Not resuming: start from this checkpoint's weights and model options (fine-tuning),
  // with a fresh optimizer, epoch count and clock. "" = random initialisation.
  std::string init;
  // With `init`: the lane decoder's path_sampling for the fine-tune instead of the
  // checkpoint's ("" = keep it); a new model takes model.path_sampling.
  std::string init_path_sampling;
  // With `init`: "on" gives a lane-decoder checkpoint without the traffic-ahead input that
  // input (its path encoder widened by zero weights); "off" refuses one that has it (an
  // input cannot be taken away); "" keeps the checkpoint's.
  std::string init_traffic_ahead;
  // The same for the junction priority (LgtModelOptions::junction_priority).
  std::string init_junction_priority;
  // With `init`: more profiles per candidate path than the checkpoint's (new ones start as
  // twins of the old, detail::with_more_profiles); 0 keeps the checkpoint's.
  int init_path_profiles = 0;
  // With `init`: rule profiles per path for a checkpoint without them
  // (detail::with_rule_profiles); -1 keeps the checkpoint's.
  int init_rule_profiles = -1;
  // With `init`: "on" / "off" replaces the checkpoint's rule_leader_trend (no weights
  // change); "" keeps it.
  std::string init_rule_leader_trend;
  int epochs = 30;
  double max_minutes = 0.0;  // > 0: save and stop cleanly once this much training time is used
  int batch_size = 64;
  double lr = 5e-4;          // the paper: 5e-4 ...
  double lr_final = 1e-4;    // ... decaying to 1e-4
  double lr_decay_at = 0.7;  // step decay once this fraction of the run (epochs or time) is done
  int seed = 1;
  int threads = 2;
  std::size_t max_val_samples = 3000;  // validation subset (fixed, first N after a seeded shuffle)
  int log_every = 50;                  // batches between progress lines
  LgtModelOptions model;
  LgtLossOptions loss;
  FeatureOptions features;  // how the shards were built; recorded in the checkpoint
  std::function<void(const std::string&)> log;  // progress lines; default: stderr
  // Polled before every batch; non-zero (a signal number): the epoch so far is saved to
  // `checkpoint` without validation (--resume continues) and train_lgt returns.
  const std::atomic<int>* stop = nullptr;
  DistributedOptions distributed;
};

struct EpochStats {
  int epoch = 0;
  double lr = 0.0;
  double train_loss = 0.0, train_reg = 0.0, train_cls = 0.0, train_goal = 0.0;
  std::size_t val_count = 0;
  double val_b_min_fde6 = 0.0, val_min_ade6 = 0.0, val_min_fde6 = 0.0, val_mr6 = 0.0;
  double val_min_ade1 = 0.0, val_min_fde1 = 0.0, val_mr1 = 0.0;
  double samples_per_s = 0.0;
  double elapsed_s = 0.0;  // cumulative training wall time at the end of the epoch
};

struct TrainResult {
  int epochs_done = 0;
  bool stopped_by_time = false;
  bool interrupted = false;  // TrainOptions::stop was set
  double elapsed_s = 0.0;
  std::size_t samples_seen = 0;
  double samples_per_s = 0.0;
  std::vector<EpochStats> history;
  // FNV-1a of every parameter's bytes at the end (equal on all ranks of a data-parallel
  // run), and for those the all-reduce calls and bytes and the wall time spent in them.
  std::uint64_t parameter_hash = 0;
  std::size_t allreduce_calls = 0, allreduce_bytes = 0;
  double allreduce_s = 0.0;
};

// Throws lgt::InputError for bad options, empty data or a bad checkpoint to resume.
TrainResult train_lgt(const TrainOptions& options, const std::vector<Sample>& train,
                      const std::vector<Sample>& val);

// `lgt train` as a library call: where the samples come from and how many are kept.
struct TrainData {
  std::vector<std::string> train, val;  // shards or folders of shards
  std::size_t max_train_samples = 0;    // 0 = all
  double keep_fraction = 1.0;           // deterministic per sample (keep_sample)
  std::size_t max_per_shard = 0;        // 0 = no cap
};

struct ShardTrainResult {
  TrainResult result;
  std::size_t train_samples = 0, val_samples = 0;
  bool interrupted_loading = false;  // TrainOptions::stop was set before training began
};

// Loads the shards and trains: a data-parallel rank (options.distributed) takes every
// world-size-th training shard and only rank 0 validates; validation keeps about twice
// max_val_samples, spread over the shards; the model's history, lane and path sizes come
// from the shards' feature options. Progress lines go to stderr. Throws lgt::InputError for
// shards with other feature options than each other, the lane decoder on shards without
// candidate paths, a rank outside the world or fewer training shards than ranks.
ShardTrainResult train_on_shards(TrainOptions options, TrainData data);

}  // namespace lgt::predictor
