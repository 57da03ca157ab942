#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "lgt/core/error.h"
#include "lgt/predictor/train.h"

namespace lgt::predictor {
namespace {

namespace fs = std::filesystem;

// A data-parallel rank's share of the training shards: shard i (in the order of `train`,
// each folder sorted) goes to rank i % world size. Only rank 0 validates.
void take_share(const DistributedOptions& d, TrainData& data) {
  if (d.rank < 0 || d.rank >= d.world_size) {
    throw InputError("train: rank " + std::to_string(d.rank) + " is not in world size " +
                     std::to_string(d.world_size));
  }
  if (d.world_size <= 1) return;
  std::vector<std::string> files, mine;
  for (const auto& p : data.train) {
    for (auto& f : find_shards(p)) files.push_back(std::move(f));
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(d.world_size)) == d.rank) {
      mine.push_back(files[i]);
    }
  }
  if (mine.empty()) {
    throw InputError("train: " + std::to_string(files.size()) + " training shards for " +
                     std::to_string(d.world_size) + " ranks: every rank needs one at least");
  }
  std::fprintf(stderr, "train: rank %d of %d: %zu of %zu training shards\n", d.rank, d.world_size,
               mine.size(), files.size());
  data.train = std::move(mine);
  if (d.rank != 0) data.val.clear();
}

}  // namespace

ShardTrainResult train_on_shards(TrainOptions o, TrainData data) {
  take_share(o.distributed, data);
  // --init with 0 epochs trains on nothing: one shard gives the feature options to check.
  if (o.epochs == 0 && !o.init.empty() && !data.train.empty()) {
    const auto shards = find_shards(data.train.front());
    if (!shards.empty()) data.train = {shards.front()};
    data.val.clear();
    data.max_train_samples = 1;
  }
  ShardTrainResult out;
  const auto t0 = std::chrono::steady_clock::now();
  FeatureOptions features;
  ShardLoadOptions lo;
  lo.max_samples = data.max_train_samples;
  lo.fraction = data.keep_fraction;
  lo.per_shard = data.max_per_shard;
  lo.stop = o.stop;
  const auto train = load_shards(data.train, lo, &features);
  FeatureOptions val_features = features;
  // Validation uses a max_val_samples subset: keep about twice that, spread evenly over the
  // shards, instead of holding every validation sample in memory.
  std::size_t val_shards = 0;
  for (const auto& p : data.val) val_shards += find_shards(p).size();
  const std::size_t val_cap =
      val_shards == 0 ? 0 : std::max<std::size_t>(1, 2 * o.max_val_samples / val_shards);
  ShardLoadOptions vo;
  vo.per_shard = val_cap;
  vo.what = "val";
  vo.stop = o.stop;
  const auto val =
      data.val.empty() ? std::vector<Sample>{} : load_shards(data.val, vo, &val_features);
  out.train_samples = train.size();
  out.val_samples = val.size();
  if (o.stop != nullptr && o.stop->load() != 0) {
    out.interrupted_loading = true;
    return out;
  }
  if (to_json_string(val_features) != to_json_string(features)) {
    throw InputError("train: validation shards were built with other feature options");
  }
  o.features = features;
  o.model.history_steps = features.history_steps;
  o.model.lane_points = features.lane_points;
  if (o.model.decoder == "lane") {
    if (features.max_paths <= 0) {
      throw InputError(
          "train: --decoder lane needs candidate paths, the shards have none (written before "
          "dataset format 2): collect them again");
    }
    o.model.max_paths = features.max_paths;
    o.model.path_points = features.path_points;
    o.model.path_spacing_m = features.path_spacing_m;
  }
  std::fprintf(stderr, "train: %zu train / %zu val samples loaded in %.1f s\n", train.size(),
               val.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const fs::path parent = fs::path(o.checkpoint).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  out.result = train_lgt(o, train, val);
  return out;
}

}  // namespace lgt::predictor
