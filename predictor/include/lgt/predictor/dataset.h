// Training samples: collected from SUMO runs (one per vehicle per second when its full 6 s
// future is known), stored in versioned binary shards (format in predictor/README.md).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "lgt/maps/lane_graph.h"
#include "lgt/predictor/features.h"
#include "lgt/sim/snapshot.h"

namespace lgt::predictor {

struct SampleMeta {
  std::string scenario;  // scenario name, e.g. "roundabout"
  std::string net_file;  // the .net.xml the run used (path as resolved at collect time)
  int seed = 0;
  double scale = 1.0;   // SUMO --scale of the run
  double time_s = 0.0;  // t0
  std::string vehicle_id;
  sim::AgentClass cls = sim::AgentClass::kCar;
  // The target's state at t0 (what the baselines need besides the features).
  std::string lane_id, road_id;
  double lane_pos_m = 0.0;
  int lane_index = 0;
  double speed_mps = 0.0, length_m = 5.0, width_m = 1.8;
};

struct Sample {
  SampleMeta meta;
  SceneFeatures features;
  std::vector<float> future;  // [horizon][2], target frame, t0 + 0.1 s ... t0 + 6.0 s
  int horizon_steps() const { return static_cast<int>(future.size() / 2); }
};

// ---- shards --------------------------------------------------------------------------

// 2 added the candidate paths, 3 the traffic lights (lane and path features) and the
// leader on each path, 4 the target's turn signals (path info), 5 the room beside each
// path (path info) and paths that merge where their lane ends, 6 the traffic ahead on each
// path (path info); version 5 is read with empty traffic bins, version 4 also with no
// bound on the room, version 3 also with the turn signals off, older shards are refused
// (their features do not fit the model).
inline constexpr std::uint32_t kShardVersion = 8;
inline constexpr std::uint32_t kOldestShardVersion = 3;
inline constexpr const char* kShardExtension = ".lgtds";

struct ShardInfo {
  std::uint32_t version = kShardVersion;
  std::string split;  // "train", "val" or "test"
  FeatureOptions features;
  int horizon_steps = 60;
  std::size_t count = 0;
  std::string header_json;  // the whole header as written
};

// Writes atomically (tmp + rename). Throws lgt::Error on I/O failure.
void write_shard(const std::string& path, const std::vector<Sample>& samples,
                 const FeatureOptions& features, const std::string& split);
// Throws lgt::InputError naming the file for a bad magic, an unknown version, a truncated
// or corrupted record.
std::vector<Sample> read_shard(const std::string& path, ShardInfo* info = nullptr);
ShardInfo read_shard_info(const std::string& path);
// A shard file, or every *.lgtds file below a directory (sorted). Throws InputError if
// nothing is found.
std::vector<std::string> find_shards(const std::string& file_or_dir);

// Reading shards for training: a shard keeps `fraction` of its samples (chosen by a hash
// of each sample's scenario, seed, scale, t0 and vehicle: the same samples on every run and
// resume), or fewer so that about `per_shard` remain (0 = no cap; one busy network or dense
// run does not outweigh the others), at most `max_samples` in all (0 = no cap).
struct ShardLoadOptions {
  std::size_t max_samples = 0;
  double fraction = 1.0;  // (0, 1]
  std::size_t per_shard = 0;
  const char* what = "train";              // in the progress lines on stderr
  const std::atomic<int>* stop = nullptr;  // non-zero: return what was read so far
};
// The shards below each path, read with `options`; `features` receives the first shard's
// feature options and every further shard must match them. Throws lgt::InputError on a
// bad fraction, an unreadable shard or mismatched feature options.
std::vector<Sample> load_shards(const std::vector<std::string>& paths,
                                const ShardLoadOptions& options, FeatureOptions* features);
// Whether the deterministic per-sample draw keeps `s` at `fraction`.
bool keep_sample(const Sample& s, double fraction);

// ---- collection ----------------------------------------------------------------------

struct CollectorOptions {
  FeatureOptions features;
  double sample_period_s = 1.0;  // each vehicle sampled once per period
  int min_history_steps = 10;    // shorter histories are skipped (longer ones padded)
  int horizon_steps = 60;        // future kept, 10 Hz
  std::size_t history_capacity = 50;
};

// Feed every simulation step; completed samples (full future known) come out of
// take_completed(). Samples of vehicles that leave or teleport before their future is
// complete are dropped and counted.
class SampleCollector {
 public:
  SampleCollector(const maps::LaneGraph& graph, SampleMeta base, CollectorOptions options);
  void push(const sim::SceneSnapshot& snapshot);
  std::vector<Sample> take_completed();
  std::size_t pending() const { return pending_.size(); }
  std::size_t dropped() const { return dropped_; }
  std::size_t emitted() const { return emitted_; }

 private:
  const maps::LaneGraph& graph_;
  SampleMeta base_;
  CollectorOptions options_;
  sim::History history_;
  std::vector<Sample> pending_, done_;
  long last_tick_ = -1;
  std::size_t dropped_ = 0, emitted_ = 0;
};

// One SUMO run of a scenario, sampled by a SampleCollector (what `lgt collect` does per
// shard): the run's samples, in completion order, and the count dropped.
struct CollectRunOptions {
  std::string sumocfg;
  std::string scenario;  // SampleMeta::scenario
  int seed = 1;
  double scale = 1.0;
  double end_s = -1.0;  // < 0: the scenario's end
  CollectorOptions collector;
  std::string label;     // in the progress line, e.g. "train"
  bool progress = true;  // a progress line on stderr
};
struct CollectRunResult {
  std::vector<Sample> samples;
  std::size_t dropped = 0;
};
// Throws lgt::InputError for a scenario SUMO or the lane graph builder refuses.
CollectRunResult collect_run(const CollectRunOptions& options);

// ---- baselines on shards ---------------------------------------------------------------

// The world-frame scene a sample came from, as far as the sample records it: the target
// (id, lane, speed...) and its neighbours (ids "n1", "n2", ...) at t0, their histories,
// and the target's true future. For running snapshot-based predictors on shards.
struct ReconstructedScene {
  sim::SceneSnapshot snapshot;
  sim::History history;
  std::vector<Eigen::Vector2d> truth_world;
};
ReconstructedScene reconstruct_scene(const Sample& sample);
std::vector<Eigen::Vector2d> truth_world(const Sample& sample);

}  // namespace lgt::predictor
