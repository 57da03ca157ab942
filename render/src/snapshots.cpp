#include "lgt/render/snapshots.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "lgt/core/html.h"
#include "lgt/core/metric_keys.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"
#include "lgt/render/context.h"
#include "lgt/render/png.h"

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

using core::html_escape;

std::string md_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|' || c == '*' || c == '_' || c == '[' || c == ']' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

double fde_of(const ForecastScene& s) { return s.metrics ? s.metrics->min_fde6 : -1.0; }

fs::path make_snapshot_folder(const fs::path& run_dir, int size_px) {
  check_image_size(size_px, size_px);
  fs::path folder = run_dir / "snapshots";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder.string() + ": cannot create snapshot folder: " + ec.message());
  return folder;
}

}  // namespace

std::string snapshot_file_stem(const std::string& id) {
  // Injective, so ids that differ only in punctuation (v#1, v_1, v:1) never share a file:
  // '+' only ever starts an escape.
  static const char* hex = "0123456789ABCDEF";
  std::string s;
  for (const char c : id) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '.' || c == '_' || c == '-') {
      s.push_back(c);
    } else {
      s += {'+', hex[u >> 4], hex[u & 15]};
    }
  }
  if (s.empty() || s == "." || s == "..") s = "+" + s;  // never a path of its own
  return s;
}

// ---------------------------------------------------------------------------- writer

SnapshotWriter::SnapshotWriter(const fs::path& run_dir, SnapshotOptions options)
    : folder_(make_snapshot_folder(run_dir, options.size_px)), options_(std::move(options)) {
  renderer_ =
      std::make_unique<SceneRenderer>(options_.size_px, options_.size_px, options_.renderer);
}

SnapshotWriter::~SnapshotWriter() = default;

fs::path SnapshotWriter::write(const maps::LaneGraph& graph, const ForecastScene& scene) {
  View view = renderer_->view_of(options_.view, graph, scene, options_.extent_m);
  if (options_.view == ViewKind::kTarget) view = SceneRenderer::showing_future(view, scene);
  const std::string file =
      snapshot_file_stem(scene.target_id) + "_" + fmt("%.1f", scene.time_s) + ".png";
  fs::path path = folder_ / file;
  write_png(renderer_->render(graph, scene, view), path);
  // A rewrite of the same picture replaces its record.
  auto it = std::find_if(records_.begin(), records_.end(),
                         [&](const SnapshotRecord& r) { return r.file == file; });
  SnapshotRecord rec{scene.target_id, scene.time_s, scene.metrics, file};
  if (it != records_.end()) {
    *it = rec;
  } else {
    records_.push_back(rec);
  }
  return path;
}

void SnapshotWriter::write_index(const std::string& title) const {
  std::vector<SnapshotRecord> rows = records_;
  std::stable_sort(rows.begin(), rows.end(), [](const SnapshotRecord& a, const SnapshotRecord& b) {
    return a.time_s != b.time_s ? a.time_s < b.time_s : a.vehicle_id < b.vehicle_id;
  });
  auto metric = [](const SnapshotRecord& r, int which) -> std::string {
    if (!r.metrics) return "-";
    switch (which) {
      case 0:
        return fmt("%.2f", r.metrics->min_ade6);
      case 1:
        return fmt("%.2f", r.metrics->min_fde6);
      default:
        return r.metrics->miss6 ? "miss" : "hit";
    }
  };
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(title)
    << "</title>\n"
    << "<style>body{font-family:DejaVu Sans,sans-serif;margin:2em;color:#1e2328}"
       "table{border-collapse:collapse}td,th{padding:4px 10px;border-bottom:1px solid "
       "#ddd;text-align:right}"
       "td:first-child,th:first-child{text-align:left}img{width:256px;display:block}"
       "tr.miss td.mr{color:#b3261e;font-weight:bold}</style></head><body>\n"
    << "<h1>" << html_escape(title) << "</h1>\n<p>" << rows.size()
    << " pictures. Blue: history, green: ground truth, red dashed: predictions (opacity by "
       "probability)."
       " MR: miss when minFDE6 &gt; 2 m.</p>\n"
    << "<table>\n<tr><th>picture</th><th>vehicle</th><th>t0 (s)</th><th>minADE6 "
       "(m)</th><th>minFDE6 (m)</th>"
       "<th>MR</th></tr>\n";
  for (const auto& r : rows) {
    const std::string f = html_escape(r.file);
    h << "<tr" << (r.metrics && r.metrics->miss6 ? " class=\"miss\"" : "") << "><td><a href=\"" << f
      << "\"><img src=\"" << f << "\" alt=\"" << f << "\" loading=\"lazy\"></a></td><td>"
      << html_escape(r.vehicle_id) << "</td><td>" << fmt("%.1f", r.time_s) << "</td><td>"
      << metric(r, 0) << "</td><td>" << metric(r, 1) << "</td><td class=\"mr\">" << metric(r, 2)
      << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  write_file_atomic((folder_ / "index.html").string(), h.str());

  std::ostringstream m;
  m << "# " << title << "\n\n"
    << rows.size() << " pictures (minFDE6 > 2 m is a miss).\n\n"
    << "| picture | vehicle | t0 (s) | minADE6 (m) | minFDE6 (m) | MR "
       "|\n|---|---|---:|---:|---:|---|\n";
  for (const auto& r : rows) {
    m << "| [" << md_escape(r.file) << "](" << r.file << ") | " << md_escape(r.vehicle_id) << " | "
      << fmt("%.1f", r.time_s) << " | " << metric(r, 0) << " | " << metric(r, 1) << " | "
      << metric(r, 2) << " |\n";
  }
  write_file_atomic((folder_ / "index.md").string(), m.str());

  // The same list for programs (the run's report.html reads it).
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json e = {{"file", r.file}, {"vehicle_id", r.vehicle_id}, {"t0_s", r.time_s}};
    if (r.metrics) {
      e[core::metric::kMinAde6.key] = r.metrics->min_ade6;
      e[core::metric::kMinFde6.key] = r.metrics->min_fde6;
      e["miss6"] = r.metrics->miss6;
    }
    j.push_back(std::move(e));
  }
  write_file_atomic((folder_ / "index.json").string(),
                    nlohmann::json{{"title", title}, {"pictures", j}}.dump(1) + "\n");
}

bool SnapshotWriter::write_animation(const std::string& vehicle_id, const fs::path& out,
                                     double frames_per_s) const {
  std::vector<SnapshotRecord> mine;
  for (const auto& r : records_) {
    if (r.vehicle_id == vehicle_id) mine.push_back(r);
  }
  if (mine.size() < 2) return false;
  std::stable_sort(mine.begin(), mine.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  std::vector<fs::path> frames;
  for (const auto& r : mine) frames.push_back(folder_ / r.file);
  AnimationOptions o;
  o.frames_per_s = frames_per_s;
  encode_animation(frames, out, o);
  return true;
}

// ---------------------------------------------------------------------------- background

struct BackgroundSnapshotWriter::Shared {
  fs::path run_dir;
  SnapshotOptions options;
  const maps::LaneGraph* graph = nullptr;
  std::size_t limit = 64;

  std::mutex mutex;
  std::condition_variable work, room;  // work: for the thread; room: for write()
  std::deque<ForecastScene> queue;
  bool finishing = false, stopping = false, done = false;
  std::exception_ptr error;
  std::string title, animate_vehicle;
  fs::path animation_out;
  Finished result;
  std::thread thread;

  void run() {
    const auto start = std::chrono::steady_clock::now();
    double idle_s = 0.0;
    try {
      SnapshotWriter writer(run_dir, options);  // the OSMesa context lives on this thread
      writer.renderer().warm_up();              // while the run starts, not at its end
      bool drained = false;                     // finish() asked and every queued picture is drawn
      while (true) {
        ForecastScene scene;
        {
          std::unique_lock lock(mutex);
          const auto wait_start = std::chrono::steady_clock::now();
          work.wait(lock, [&] { return stopping || finishing || !queue.empty(); });
          idle_s +=
              std::chrono::duration<double>(std::chrono::steady_clock::now() - wait_start).count();
          if (stopping) break;
          if (queue.empty()) {
            drained = true;
            break;
          }
          scene = std::move(queue.front());
          queue.pop_front();
        }
        room.notify_one();
        writer.write(*graph, scene);
      }
      if (drained) {  // title and animation were set by finish() before `finishing`
        writer.write_index(title);
        if (!animate_vehicle.empty()) {
          result.animation_written = writer.write_animation(animate_vehicle, animation_out);
        }
        result.records = writer.records();
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      error = std::current_exception();
    }
    std::lock_guard lock(mutex);
    result.drawing_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - idle_s;
    done = true;
    room.notify_all();
  }
};

BackgroundSnapshotWriter::BackgroundSnapshotWriter(const fs::path& run_dir, SnapshotOptions options,
                                                   const maps::LaneGraph& graph,
                                                   std::size_t queue_limit)
    : folder_(make_snapshot_folder(run_dir, options.size_px)), shared_(std::make_unique<Shared>()) {
  Shared& s = *shared_;
  s.run_dir = run_dir;
  s.options = std::move(options);
  s.graph = &graph;
  s.limit = std::max<std::size_t>(queue_limit, 1);
  s.thread = std::thread([&s] { s.run(); });
}

BackgroundSnapshotWriter::~BackgroundSnapshotWriter() {
  if (!shared_->thread.joinable()) return;
  {
    std::lock_guard lock(shared_->mutex);
    shared_->stopping = true;
    shared_->queue.clear();
  }
  shared_->work.notify_one();
  shared_->thread.join();
}

void BackgroundSnapshotWriter::write(ForecastScene scene) {
  Shared& s = *shared_;
  {
    std::unique_lock lock(s.mutex);
    if (s.finishing) throw Error("snapshots: write() after finish()");
    s.room.wait(lock, [&] { return s.done || s.queue.size() < s.limit; });
    if (s.error) std::rethrow_exception(s.error);
    if (s.done) throw Error("snapshots: the drawing thread has stopped");
    s.queue.push_back(std::move(scene));
  }
  s.work.notify_one();
}

BackgroundSnapshotWriter::Finished BackgroundSnapshotWriter::finish(
    const std::string& title, const std::string& animate_vehicle, const fs::path& animation_out) {
  Shared& s = *shared_;
  if (!s.thread.joinable()) throw Error("snapshots: finish() called twice");
  {
    std::lock_guard lock(s.mutex);
    s.finishing = true;
    s.title = title;
    s.animate_vehicle = animate_vehicle;
    s.animation_out = animation_out;
  }
  s.work.notify_one();
  s.thread.join();
  if (s.error) std::rethrow_exception(s.error);
  return std::move(s.result);
}

// ---------------------------------------------------------------------------- selector

SnapshotSelector::SnapshotSelector(SnapshotPolicy policy) : policy_(std::move(policy)) {
  if (policy_.every_s < 0.0 || !std::isfinite(policy_.every_s)) {
    throw InputError("snapshot interval must be >= 0 s, got " + std::to_string(policy_.every_s));
  }
}

bool SnapshotSelector::tick_selected(double t0_s) {
  if (policy_.every_s <= 0.0) return true;
  const long long key = std::llround(t0_s * 10.0);
  if (seen_ticks_.count(key)) return selected_ticks_.count(key) != 0;
  if (t0_s < clock_s_) return false;  // out of order and never seen: not a selected tick
  clock_s_ = t0_s;
  seen_ticks_.insert(key);
  if (t0_s + 1e-6 < next_due_s_) return false;
  selected_ticks_.insert(key);
  next_due_s_ = (std::floor(t0_s / policy_.every_s + 1e-9) + 1.0) * policy_.every_s;
  return true;
}

bool SnapshotSelector::qualifies(const std::string& vehicle_id, double t0_s) {
  if (!policy_.enabled) return false;
  if (!policy_.vehicle_id.empty() && vehicle_id != policy_.vehicle_id) return false;
  return tick_selected(t0_s);
}

bool SnapshotSelector::wants(const std::string& vehicle_id, double t0_s) {
  return qualifies(vehicle_id, t0_s);
}

std::vector<ForecastScene> SnapshotSelector::offer(ForecastScene scene) {
  std::vector<ForecastScene> now;
  if (!scene.metrics || !qualifies(scene.target_id, scene.time_s)) return now;
  if (policy_.misses_only && !scene.metrics->miss6) return now;
  if (policy_.worst_k == 0) {
    now.push_back(std::move(scene));
    return now;
  }
  // Min-heap on minFDE6: the front is the mildest of the worst k.
  auto milder = [](const ForecastScene& a, const ForecastScene& b) {
    return fde_of(a) > fde_of(b);
  };
  if (worst_.size() < policy_.worst_k) {
    worst_.push_back(std::move(scene));
    std::push_heap(worst_.begin(), worst_.end(), milder);
  } else if (fde_of(scene) > fde_of(worst_.front())) {
    std::pop_heap(worst_.begin(), worst_.end(), milder);
    worst_.back() = std::move(scene);
    std::push_heap(worst_.begin(), worst_.end(), milder);
  }
  return now;
}

bool SnapshotSelector::may_select(double min_fde6) const {
  if (policy_.misses_only && !(min_fde6 > core::kMissThresholdM)) return false;
  if (policy_.worst_k == 0 || worst_.size() < policy_.worst_k) return true;
  return min_fde6 > fde_of(worst_.front());
}

std::vector<ForecastScene> SnapshotSelector::finish() {
  std::vector<ForecastScene> out = std::move(worst_);
  worst_.clear();
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return fde_of(a) > fde_of(b); });
  return out;
}

}  // namespace lgt::render
