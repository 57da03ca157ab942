// Forecast pictures written during a run: snapshots/<vehicle>_<t0>.png plus a static index
// (index.html, index.md), a selection helper for the run loop, and animations via ffmpeg.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lgt/render/scene_renderer.h"

namespace lgt::render {

struct SnapshotOptions {
  int size_px = 1024;
  ViewKind view = ViewKind::kTarget;
  double extent_m = 160.0;  // target view
  RendererOptions renderer;
};

struct SnapshotRecord {
  std::string vehicle_id;
  double time_s = 0.0;
  std::optional<core::ForecastScore> metrics;
  std::string file;  // name inside the snapshots folder
};

// A vehicle id as a file name: [A-Za-z0-9._-] kept, every other byte written as +XX (hex),
// so two ids never give one name ("v#1" -> "v+231", "v_1" stays); "" -> "+".
std::string snapshot_file_stem(const std::string& id);

// Owns a renderer (so: one writer per thread). Files: <run_dir>/snapshots/<stem>_<t0>.png,
// the stem of snapshot_file_stem() and t0 printed with one decimal.
class SnapshotWriter {
 public:
  // Creates <run_dir>/snapshots. Throws lgt::InputError when it cannot, or on a bad size.
  explicit SnapshotWriter(const std::filesystem::path& run_dir, SnapshotOptions options = {});
  ~SnapshotWriter();

  // Draws and writes one picture; returns its path. scene.target_id must be among
  // scene.vehicles for the target view (else lgt::InputError).
  std::filesystem::path write(const maps::LaneGraph& graph, const ForecastScene& scene);

  // Writes index.html, index.md and index.json (atomically) listing every picture written
  // so far, in time order: picture, vehicle, t0, minADE6, minFDE6, MR. Call at the end of the run
  // (or whenever; it is rewritten each time).
  void write_index(const std::string& title = "lgt forecast snapshots") const;

  // One vehicle's pictures in time order as an animation (see encode_animation); returns
  // false (writing nothing) when fewer than two pictures of it were written.
  bool write_animation(const std::string& vehicle_id, const std::filesystem::path& out,
                       double frames_per_s = 2.0) const;

  const std::vector<SnapshotRecord>& records() const { return records_; }
  const std::filesystem::path& folder() const { return folder_; }
  SceneRenderer& renderer() { return *renderer_; }

 private:
  std::filesystem::path folder_;
  SnapshotOptions options_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::vector<SnapshotRecord> records_;
};

// A SnapshotWriter on a thread of its own: write() queues a scene and returns, the thread
// draws and writes the pictures in order. The caller's thread never holds an OSMesa context
// (a context is bound to the thread that makes it, and the run loop's threads come and go),
// and pictures are drawn while the run goes on. At most queue_limit scenes wait; write()
// blocks beyond that, so a run that asks for more pictures than can be drawn slows down
// instead of filling memory.
class BackgroundSnapshotWriter {
 public:
  // Checks the size and creates <run_dir>/snapshots here (lgt::InputError); the renderer is
  // made on the drawing thread (its errors come from write() or finish()). `graph` must
  // outlive the writer.
  BackgroundSnapshotWriter(const std::filesystem::path& run_dir, SnapshotOptions options,
                           const maps::LaneGraph& graph, std::size_t queue_limit = 64);
  // Without finish(): drops the queued scenes and stops the thread.
  ~BackgroundSnapshotWriter();
  BackgroundSnapshotWriter(const BackgroundSnapshotWriter&) = delete;
  BackgroundSnapshotWriter& operator=(const BackgroundSnapshotWriter&) = delete;

  // Queues one picture. Rethrows the drawing thread's first error (then nothing more is
  // drawn).
  void write(ForecastScene scene);

  struct Finished {
    std::vector<SnapshotRecord> records;
    bool animation_written = false;
    double drawing_s = 0.0;  // the thread's busy time: renderer set-up, pictures, index
  };
  // Draws what is queued, writes the index (SnapshotWriter::write_index) and, when
  // animate_vehicle is not empty, that vehicle's animation to animation_out; stops the
  // thread. Rethrows the drawing thread's first error. Once only.
  Finished finish(const std::string& title, const std::string& animate_vehicle = {},
                  const std::filesystem::path& animation_out = {});

  const std::filesystem::path& folder() const { return folder_; }

 private:
  struct Shared;
  std::filesystem::path folder_;
  std::unique_ptr<Shared> shared_;
};

// The scene of one forecast from what the run loop holds: the vehicles at t0, the target's
// history (oldest first), its truth (empty if not gradable), the forecast's modes and
// probabilities, and its grade (absent if not graded).
template <class HistoryPoints>
ForecastScene make_forecast_scene(const std::string& target_id, double t0_s,
                                  std::vector<core::VehicleState> vehicles,
                                  const HistoryPoints& history,  // any range of core::HistoryPoint
                                  std::vector<Eigen::Vector2d> truth,
                                  std::vector<std::vector<Eigen::Vector2d>> modes,
                                  std::vector<double> probabilities,
                                  std::optional<core::ForecastScore> metrics) {
  ForecastScene s;
  s.target_id = target_id;
  s.time_s = t0_s;
  s.vehicles = std::move(vehicles);
  for (const auto& h : history) s.history.push_back(h.center_m);
  s.truth = std::move(truth);
  s.modes = std::move(modes);
  s.probabilities = std::move(probabilities);
  s.metrics = metrics;
  return s;
}

// Which graded forecasts get a picture. All set criteria must hold:
//  - vehicle_id: only this vehicle (empty: any);
//  - misses_only: only forecasts with minFDE6 > 2 m;
//  - every_s > 0: only forecasts made at the first prediction tick at or after each multiple
//    of every_s (all vehicles of that tick qualify; combine with vehicle_id or worst_k);
//  - worst_k > 0: of the qualifying forecasts, only the k with the largest minFDE6 over the
//    whole run, handed out by finish().
struct SnapshotPolicy {
  bool enabled = true;  // false: selects nothing (e.g. pictures only at scripted events)
  double every_s = 0.0;
  std::size_t worst_k = 0;
  bool misses_only = false;
  std::string vehicle_id;
};

// Streaming selection. Feed forecasts in t0 order (the scorer grades them in that order).
class SnapshotSelector {
 public:
  explicit SnapshotSelector(SnapshotPolicy policy);

  // Cheap pre-check at forecast time (before grading): false means the forecast can never
  // be selected, so the run loop need not keep its scene. Advances the every_s clock:
  // call once per forecast, in t0 order.
  bool wants(const std::string& vehicle_id, double t0_s);
  // A graded forecast (scene.metrics set; ungraded ones are never selected). Returns the
  // scenes to draw now: this one when it qualifies and worst_k == 0; nothing while worst_k
  // > 0 (the candidate is kept, at most worst_k scenes are held).
  std::vector<ForecastScene> offer(ForecastScene scene);
  // Cheap check at grade time, before a scene is built: false when a grade with this
  // minFDE6 can never be selected (misses_only and not a miss; worst_k scenes held and
  // this one no worse than the mildest of them).
  bool may_select(double min_fde6) const;
  // The worst_k scenes, worst first (empty when worst_k == 0). Clears the selector.
  std::vector<ForecastScene> finish();

 private:
  bool tick_selected(double t0_s);
  bool qualifies(const std::string& vehicle_id, double t0_s);
  SnapshotPolicy policy_;
  double next_due_s_ = 0.0, clock_s_ = -1e300;
  std::set<long long> seen_ticks_, selected_ticks_;  // t0 in tenths of a second
  std::vector<ForecastScene> worst_;                 // min-heap on minFDE6
};

struct AnimationOptions {
  double frames_per_s = 2.0;
  std::string ffmpeg = "ffmpeg";  // executable name (found on PATH) or path
};

// Encodes PNG frames (same size, in order) into an animated GIF (palette-optimised) or an
// MP4 (H.264, yuv420p), chosen by out's extension (.gif / .mp4). Runs Debian's ffmpeg via
// posix_spawn. Throws lgt::Error when ffmpeg is not installed (package ffmpeg) or fails,
// lgt::InputError on no frames, a missing frame or an unknown extension.
void encode_animation(const std::vector<std::filesystem::path>& frames,
                      const std::filesystem::path& out, const AnimationOptions& options = {});

}  // namespace lgt::render
