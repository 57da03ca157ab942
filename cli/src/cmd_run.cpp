// lgt run: a scenario end to end — SUMO steps, the predictor forecasts every vehicle on
// each tick, the scorer grades online, the results land in a run folder.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <queue>
#include <unordered_map>

#include "commands.h"
#include "interrupt.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/factory.h"
#include "lgt/render/snapshots.h"
#include "lgt/sim/closed_loop.h"
#include "lgt/sim/results.h"
#include "progress.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;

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
  int threads = 1;  // one LibTorch thread: see predictor/README.md, "Threads"
  // Snapshots (pictures of chosen forecasts).
  bool snapshots = false;
  render::SnapshotPolicy snapshot_policy;
  int snapshot_size = 1024;
  std::string snapshot_view = "target";
  std::string animate;  // vehicle id: its forecasts over time as an animation
  std::string animate_format = "gif";
};

// Adds the time until its end to `total`.
struct Timer {
  explicit Timer(double& total) : total_(total) {}
  ~Timer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double& total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Keeps what the pictures of forecasts the selector may want need and the grade does not
// bring back (the vehicles of their tick, shared; the target's history) until they are
// graded, then hands the chosen ones to the background writer. For worst-k it skips grades
// that cannot make the cut, so the cost stays with the pictures, not with every forecast.
class SnapshotTaker {
 public:
  SnapshotTaker(const RunArgs& a, const std::filesystem::path& dir, const maps::LaneGraph& graph)
      : policy_(policy_of(a)), selector_(policy_), writer_(dir, options_of(a), graph) {}

  void on_forecasts(const std::vector<sim::Forecast>& forecasts, const sim::SceneSnapshot& s,
                    const sim::History& h) {
    const Timer t(seconds_);
    drop_ungraded(s.time_s);
    std::shared_ptr<const std::vector<sim::VehicleState>> vehicles;
    for (const auto& f : forecasts) {
      if (!selector_.wants(f.vehicle_id, f.time_s)) continue;
      if (!vehicles) vehicles = std::make_shared<const std::vector<sim::VehicleState>>(s.vehicles);
      // The modes come back with the grade; only what is gone by then is kept.
      Kept k{vehicles, {}, f.time_s, s.signal_lanes, s.signal_states};
      const auto past = h.of(f.vehicle_id);
      k.history.assign(past.begin(), past.end());
      kept_[key(f.vehicle_id, f.time_s)] = std::move(k);
    }
  }
  void on_graded(const sim::GradedForecast& g) {
    const Timer t(seconds_);
    const auto it = kept_.find(key(g.forecast.vehicle_id, g.forecast.time_s));
    if (it == kept_.end()) return;
    Kept k = std::move(it->second);
    kept_.erase(it);
    if (!could_be_worst(g.score.min_fde6)) return;
    auto scene = render::make_forecast_scene(g.forecast.vehicle_id, g.forecast.time_s, *k.vehicles,
                                             k.history, g.truth, g.forecast.modes,
                                             g.forecast.probabilities, render::to_metrics(g.score));
    scene.title = g.scenario_id;
    scene.signal_lanes = std::move(k.signal_lanes);
    scene.signal_states = std::move(k.signal_states);
    for (auto& chosen : selector_.offer(std::move(scene))) writer_.write(std::move(chosen));
  }
  // Draws the worst-k pictures, writes the index and the animation; returns the count.
  std::size_t finish(const std::string& title, const RunArgs& a) {
    const Timer t(seconds_);
    for (auto& chosen : selector_.finish()) writer_.write(std::move(chosen));
    const std::filesystem::path out =
        a.animate.empty() ? "" : writer_.folder() / (a.animate + "." + a.animate_format);
    const auto done = writer_.finish(title, a.animate, out);
    if (!a.animate.empty() && !done.animation_written) {
      std::cerr << "lgt run: note: fewer than two graded forecasts of " << a.animate
                << ", no animation written\n";
    }
    drawing_s_ = done.drawing_s;
    return done.records.size();
  }
  const std::filesystem::path& folder() const { return writer_.folder(); }
  // Time the run loop spent on snapshots: keeping scenes, handing them over, and at the
  // end waiting for the last pictures, the index and the animation.
  double loop_seconds() const { return seconds_; }
  // The drawing thread's busy time (renderer set-up, pictures, index, animation).
  double drawing_seconds() const { return drawing_s_; }

 private:
  struct Kept {
    std::shared_ptr<const std::vector<sim::VehicleState>> vehicles;  // at t0, shared per tick
    std::vector<sim::HistoryPoint> history;                          // up to t0
    double t0_s = 0.0;
    std::shared_ptr<const std::vector<std::string>> signal_lanes;  // traffic lights at t0
    std::string signal_states;
  };
  // Forecasts of vehicles that left the network are never graded: forget them once their
  // horizon is well past (every 10 simulated seconds, a pass over what is kept).
  void drop_ungraded(double now_s) {
    if (now_s < next_sweep_s_) return;
    next_sweep_s_ = now_s + 10.0;
    const double horizon_s = sim::kHorizonSteps * sim::kForecastStepS;
    for (auto it = kept_.begin(); it != kept_.end();) {
      it = it->second.t0_s < now_s - horizon_s - 2.0 ? kept_.erase(it) : std::next(it);
    }
  }
  // Worst-k keeps the k largest minFDE6 seen so far (a min-heap of their values): a grade
  // below the smallest of a full heap can never be selected. Misses-only grades qualify
  // only when they miss, so they are filtered the same way by the selector itself.
  bool could_be_worst(double min_fde6) {
    if (policy_.worst_k == 0) return true;
    if (policy_.misses_only && min_fde6 <= 2.0) return false;
    if (worst_.size() < policy_.worst_k) {
      worst_.push(min_fde6);
      return true;
    }
    if (min_fde6 <= worst_.top()) return false;
    worst_.pop();
    worst_.push(min_fde6);
    return true;
  }
  static std::string key(const std::string& id, double t) {
    return id + "@" + std::to_string(std::llround(t * 10.0));
  }
  static render::SnapshotPolicy policy_of(const RunArgs& a) {
    render::SnapshotPolicy p = a.snapshot_policy;
    if (!a.animate.empty()) p.vehicle_id = a.animate;
    // --snapshots alone: the 12 worst forecasts of the run.
    if (p.every_s <= 0.0 && p.worst_k == 0 && !p.misses_only && p.vehicle_id.empty()) {
      p.worst_k = 12;
    }
    return p;
  }
  static render::SnapshotOptions options_of(const RunArgs& a) {
    render::SnapshotOptions o;
    o.size_px = a.snapshot_size;
    o.view = a.snapshot_view == "scene" ? render::ViewKind::kScene : render::ViewKind::kTarget;
    return o;
  }
  double seconds_ = 0.0, drawing_s_ = 0.0, next_sweep_s_ = 0.0;
  render::SnapshotPolicy policy_;
  render::SnapshotSelector selector_;
  render::BackgroundSnapshotWriter writer_;
  std::unordered_map<std::string, Kept> kept_;
  std::priority_queue<double, std::vector<double>, std::greater<double>> worst_;
};

// Any snapshot option asks for snapshots.
bool wants_snapshots(const RunArgs& a) {
  const auto& p = a.snapshot_policy;
  return a.snapshots || !a.animate.empty() || p.every_s > 0.0 || p.worst_k > 0 || p.misses_only ||
         !p.vehicle_id.empty();
}

int run(const RunArgs& a) {
  // SIGINT/SIGTERM from here on stop the loop; the run folder is still written in full.
  const InterruptGuard interrupt("lgt run");
  stop_with_suite();
  const std::string sumocfg = a.scenario.empty() ? default_scenario() : a.scenario;
  if (!fs::exists(sumocfg)) throw InputError(sumocfg + ": scenario file not found");
  const std::string scenario = scenario_name(sumocfg);
  const auto wall_start = std::chrono::steady_clock::now();

  sim::SessionOptions so;
  so.sumocfg = sumocfg;
  so.seed = a.seed;
  so.demand_scale = a.scale;
  so.end_s = a.end_s;
  const std::string net = sim::net_file_of_sumocfg(sumocfg);
  const maps::LaneGraph graph = maps::build_lane_graph(net);
  auto predictor = predictor::make_predictor(a.predictor, a.model, a.threads);
  if (a.predictor == "default" && predictor->name() != "lgt") {
    std::cerr << "lgt run: note: no shipped LGT weights at " << predictor::default_model_path()
              << "; forecasting with the lane-following baseline\n";
  }

  OutputDir out_dir(a.out.empty() ? make_run_dir(a.results_dir, scenario, predictor->name(), a.seed)
                                  : fs::path(a.out),
                    a.overwrite, a.out.empty() ? "-r" : "-o");
  const fs::path& dir = out_dir.path();
  if (!a.quiet) {
    std::cerr << "lgt run: " << scenario << " (" << sumocfg << "), predictor " << predictor->name()
              << ", seed " << a.seed << ", scale " << a.scale << ", " << graph.size()
              << " lane segments\n";
  }

  AtomicFile graded_csv((dir / "graded.csv").string());
  sim::write_graded_header(graded_csv.stream());
  std::optional<AtomicFile> forecasts_csv, truth_csv, tracks_csv;
  if (a.save_forecasts) {
    forecasts_csv.emplace((dir / "forecasts.csv").string());
    truth_csv.emplace((dir / "truth.csv").string());
    tracks_csv.emplace((dir / "tracks.csv").string());
    sim::write_forecast_header(forecasts_csv->stream());
    sim::write_truth_header(truth_csv->stream());
    sim::write_tracks_header(tracks_csv->stream());
  }

  std::optional<SnapshotTaker> snapshots;
  if (wants_snapshots(a)) snapshots.emplace(a, dir, graph);

  sim::Session session(so);
  Progress progress(!a.quiet);
  sim::LoopOptions lo;
  lo.scenario = scenario;
  lo.predict_every_s = a.predict_every_s;
  lo.min_history_s = a.min_history_s;
  // Pictures are drawn on the snapshot writer's own thread, so snapshots do not keep the
  // loop serial (an OSMesa context belongs to the thread that made it).
  lo.pipelined = !a.serial;
  lo.drive = a.drive;
  lo.lane_graph = &graph;  // the off-road check of graded forecasts
  lo.stop = &interrupt.flag();
  lo.on_progress = [&](const sim::LoopProgress& p) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "t=%.0fs  vehicles %zu  graded %zu  pending %zu  minFDE6 %.2f m", p.time_s,
                  p.vehicles, p.graded, p.pending, p.running_min_fde6);
    progress.update(p.end_s > 0 ? std::min(1.0, p.time_s / p.end_s) : -1.0, text);
  };
  lo.on_graded = [&](const sim::GradedForecast& g) {
    sim::write_graded_row(graded_csv.stream(), g);
    if (truth_csv) sim::write_truth_row(truth_csv->stream(), g);
    if (snapshots) snapshots->on_graded(g);
  };
  if (a.save_forecasts) {
    lo.on_step = [&](const sim::SceneSnapshot& s) {
      sim::write_tracks_rows(tracks_csv->stream(), s);
    };
  }
  if (a.save_forecasts || snapshots) {
    lo.on_forecasts = [&](const std::vector<sim::Forecast>& fs, const sim::SceneSnapshot& s,
                          const sim::History& h) {
      if (forecasts_csv) {
        const std::string id = sim::make_scenario_id(scenario, s.time_s);
        for (const auto& f : fs) sim::write_forecast_rows(forecasts_csv->stream(), id, f);
      }
      if (snapshots) snapshots->on_forecasts(fs, s, h);
    };
  }
  const auto forecast = [&](const sim::SceneSnapshot& s, const sim::History& h,
                            const std::vector<std::string>& targets) {
    return predictor->predict({&s, &h, &graph, targets});
  };
  const sim::LoopResult r = sim::run_closed_loop(session, forecast, lo);
  progress.done();

  std::size_t pictures = 0;
  if (snapshots) {
    pictures = snapshots->finish(
        scenario + " — " + predictor->name() + ", seed " + std::to_string(a.seed), a);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json manifest = base_manifest("run");
  manifest.update({{"scenario", scenario},
                   {"sumocfg", fs::absolute(sumocfg).lexically_normal().string()},
                   {"net_file", fs::absolute(net).lexically_normal().string()},
                   {"seed", a.seed},
                   {"scale", a.scale},
                   {"predictor", predictor->name()},
                   {"model", a.model},
                   {"predict_every_s", a.predict_every_s},
                   {"min_history_s", a.min_history_s},
                   {"end_s", a.end_s > 0.0 ? nlohmann::json(a.end_s) : nlohmann::json(nullptr)},
                   {"interrupted", r.stopped},
                   {"interrupted_by",
                    r.stopped ? nlohmann::json(signal_name(interrupt.signal())) : nlohmann::json()},
                   {"steps", r.steps},
                   {"simulated_s", r.sim_time_s},
                   {"forecasts", r.forecasts},
                   {"max_vehicles", r.max_vehicles},
                   {"snapshots", pictures},
                   {"wall_s", wall_s},
                   {"timing_s",
                    {{"sumo_step", r.step_s},
                     {"read_states", r.read_s},
                     {"history", r.history_s},
                     {"predict", r.predict_s},
                     {"score", r.score_s},
                     {"handoff", r.handoff_s},
                     {"stall", r.stall_s},
                     {"cpu", r.cpu_s},
                     {"snapshots_loop", snapshots ? snapshots->loop_seconds() : 0.0},
                     {"snapshots_drawing", snapshots ? snapshots->drawing_seconds() : 0.0}}},
                   {"pipelined", r.pipelined},
                   {"drive", a.drive},
                   {"driven_steps", r.driven_steps},
                   {"drive_refused", r.drive_refused},
                   {"drive_handed_back", r.drive_handed_back},
                   {"collided_vehicles", r.collided_vehicles}});
  nlohmann::json out = sim::to_json(r.metrics);
  out["manifest"] = manifest;
  graded_csv.commit();
  if (a.save_forecasts) {
    forecasts_csv->commit();
    truth_csv->commit();
    tracks_csv->commit();
  }
  write_file_atomic((dir / "metrics.json").string(), out.dump(2) + "\n");
  out_dir.commit();

  if (!a.quiet) {
    std::cout << "\n"
              << scenario << " — " << predictor->name() << ", seed " << a.seed << ", "
              << r.sim_time_s << " s simulated in " << std::fixed << std::setprecision(1) << wall_s
              << " s wall, " << r.forecasts << " forecasts, up to " << r.max_vehicles
              << " vehicles\n";
    std::cout.unsetf(std::ios::fixed);
  }
  sim::print_metric_table(std::cout, r.metrics);
  if (!a.drive.empty()) {
    std::cout << "driven by the predictor: " << a.drive.size() << " vehicle(s), " << r.driven_steps
              << " placed steps, " << r.drive_refused << " placements refused by SUMO, "
              << r.drive_handed_back << " hand-backs to SUMO on a route's last edge; "
              << r.collided_vehicles << " vehicles in collisions (SUMO removes them)\n";
    for (const auto& id : r.never_driven) {
      std::cerr << "lgt run: note: vehicle " << id
                << " was never forecast, so it was never driven (no such id, or it did not "
                   "stay long enough)\n";
    }
  }
  if (snapshots) {
    std::cout << "snapshots: " << pictures << " pictures, index "
              << (snapshots->folder() / "index.html").string() << "\n";
  }
  std::cout << "results: " << dir.string() << "\n";
  if (r.stopped) {
    std::cerr << "lgt run: interrupted by " << signal_name(interrupt.signal())
              << " at t=" << r.sim_time_s << " s: the run folder holds the "
              << r.metrics.overall.count()
              << " forecasts graded until then (\"interrupted\": true in metrics.json)\n";
    return interrupt.exit_code();
  }
  return 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run a SUMO scenario in closed loop: forecast every vehicle each prediction tick, grade\n"
      "each forecast when its 6 s horizon has elapsed (AV2 metrics), write a run folder.\n"
      "SIGINT/SIGTERM stop the run: the folder is still written with what was graded so far,\n"
      "marked \"interrupted\": true, and lgt exits 130/143 (a second signal exits at once).");
  cmd->add_option("scenario", opts->scenario,
                  "SUMO .sumocfg to run (default: the bundled scenarios/default)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-p,--predictor", opts->predictor,
                  "lgt (the shipped LGT network), lane (lane-graph following), cv (constant "
                  "velocity); 'default' = lgt when its weights are present")
      ->capture_default_str();
  cmd->add_option("-m,--model", opts->model, "LGT checkpoint to use instead of the shipped one");
  cmd->add_option("-s,--seed", opts->seed, "SUMO random seed")->capture_default_str();
  cmd->add_option("--scale", opts->scale,
                  "demand scale (SUMO --scale): 2 = twice the vehicles; at most 100")
      ->capture_default_str()
      ->check(finite_in(0.0, 100.0, true));
  cmd->add_option("--end", opts->end_s,
                  "stop after this many simulated seconds, > 0 (default: the "
                  "scenario's end)")
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("--predict-every", opts->predict_every_s,
                  "seconds between prediction ticks (0.1 to 3600)")
      ->capture_default_str()
      ->check(finite_in(0.1, 3600.0));
  cmd->add_option("--min-history", opts->min_history_s,
                  "forecast a vehicle once it has been seen this long (s, 0..3600); shorter "
                  "histories than 5 s are padded")
      ->capture_default_str()
      ->check(finite_in(0.0, 3600.0));
  cmd->add_option("-r,--results-dir", opts->results_dir,
                  "folder under which each run writes its own folder")
      ->capture_default_str();
  cmd->add_option("-o,--out", opts->out,
                  "write this run's results exactly here instead (a new or empty folder)");
  cmd->add_flag("--overwrite", opts->overwrite,
                "let -o name a folder that holds an earlier run: its run files are removed first");
  cmd->add_flag("--save-forecasts", opts->save_forecasts,
                "also write forecasts.csv, truth.csv and tracks.csv (docs/formats.md)");
  cmd->add_option("-j,--threads", opts->threads, "CPU threads for the network")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("-q,--quiet", opts->quiet, "no progress, only the final table");
  cmd->add_option("--drive", opts->drive,
                  "let the predictor drive these vehicles (ids, comma-separated or repeated): "
                  "each is moved along its most probable mode until the next tick, so the "
                  "forecasts change the traffic; their own forecasts are not graded")
      ->delimiter(',');
  cmd->add_flag("--serial", opts->serial,
                "grade and forecast on the stepping thread instead of a worker thread that "
                "runs a few steps behind SUMO (same results, slower; runs with --drive are "
                "always serial; snapshots are drawn on a thread of their own either way)");
  auto* snap = "Snapshots";
  cmd->add_flag("--snapshots", opts->snapshots,
                "write pictures of chosen forecasts to <run>/snapshots/ with index.html and\n"
                "index.md; alone it picks the 12 worst forecasts by minFDE6 (any --snapshot-*\n"
                "option below also turns snapshots on)")
      ->group(snap);
  cmd->add_option("--snapshot-every", opts->snapshot_policy.every_s,
                  "pictures of the forecasts of the first tick after every N simulated seconds")
      ->group(snap)
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("--snapshot-worst", opts->snapshot_policy.worst_k,
                  "pictures of the K worst forecasts by minFDE6 (1..100000)")
      ->group(snap)
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--snapshot-misses", opts->snapshot_policy.misses_only,
                "only forecasts that missed (minFDE6 > 2 m)")
      ->group(snap);
  cmd->add_option("--snapshot-vehicle", opts->snapshot_policy.vehicle_id,
                  "only this vehicle's forecasts")
      ->group(snap);
  cmd->add_option("--snapshot-size", opts->snapshot_size, "picture size in pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192))
      ->group(snap);
  cmd->add_option("--snapshot-view", opts->snapshot_view,
                  "target: centred on the vehicle, its heading up; scene: the whole network")
      ->capture_default_str()
      ->check(CLI::IsMember({"target", "scene"}))
      ->group(snap);
  cmd->add_option("--animate", opts->animate,
                  "one vehicle's forecasts over time as an animation in snapshots/ (ffmpeg)")
      ->group(snap);
  cmd->add_option("--animate-format", opts->animate_format, "gif or mp4")
      ->capture_default_str()
      ->check(CLI::IsMember({"gif", "mp4"}))
      ->group(snap);
  cmd->callback([opts] { exit_code() = run(*opts); });
}

LGT_REGISTER_COMMAND(10, add);

}  // namespace
}  // namespace lgt::cli
