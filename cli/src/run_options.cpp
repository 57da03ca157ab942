#include "run_options.h"

#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.h"
#include "lgt/core/error.h"
#include "lgt/sim/drive.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;

// Any snapshot option asks for snapshots.
bool wants_snapshots(const RunArgs& a) {
  const auto& p = a.snapshot_policy;
  return a.snapshots || !a.animate.empty() || p.every_s > 0.0 || p.worst_k > 0 || p.misses_only ||
         !p.vehicle_id.empty() || a.snapshot_events > 0;
}

}  // namespace

scenarios::RunRequest request_of(const RunArgs& a, const std::atomic<int>& stop) {
  scenarios::RunRequest rq;
  rq.sumocfg = a.scenario.empty() ? default_scenario() : a.scenario;
  if (!fs::exists(rq.sumocfg)) throw InputError(rq.sumocfg + ": scenario file not found");
  rq.predictor = a.predictor;
  rq.model = a.model;
  // Two workers by default where there are two CPU threads: the default run took 0.65-0.68x
  // the wall time of one (results/bench_predictor.md).
  rq.threads = a.threads > 0 ? a.threads : (std::thread::hardware_concurrency() >= 2 ? 2 : 1);
  rq.seed = a.seed;
  rq.scale = a.scale;
  rq.end_s = a.end_s;
  rq.predict_every_s = a.predict_every_s;
  rq.min_history_s = a.min_history_s;
  rq.save_forecasts = a.save_forecasts;
  rq.serial = a.serial;
  rq.drive = {a.drive,      sim::DriveMode::kReplay, a.drive_share, a.drive_classes,
              a.drive_from, !a.no_counterfactual};
  sim::drive_mode_from_string(a.drive_mode, &rq.drive.mode);  // CLI11 checked the name
  if (wants_snapshots(a)) {
    scenarios::SnapshotRequest s;
    s.policy = a.snapshot_policy;
    s.picture.size_px = a.snapshot_size;
    s.picture.view =
        a.snapshot_view == "scene" ? render::ViewKind::kScene : render::ViewKind::kTarget;
    s.animate = a.animate;
    s.animate_format = a.animate_format;
    s.at_events = a.snapshot_events;
    rq.snapshots = s;
  }
  rq.events_file = a.events;
  if (a.snapshot_events > 0 && a.events.empty()) {
    throw InputError("--snapshot-events: pictures at scripted events need --events FILE");
  }
  rq.manifest_base = base_manifest("run");
  rq.stop = &stop;
  rq.progress = !a.quiet;
  rq.log = &std::cerr;
  return rq;
}

void add_run_options(CLI::App* cmd, RunArgs& a) {
  cmd->add_option("scenario", a.scenario,
                  "SUMO .sumocfg to run (default: the bundled scenarios/default)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-p,--predictor", a.predictor,
                  "lgt (the shipped LGT network), lane (lane-graph following), cv (constant "
                  "velocity), torchscript:FILE.pt (your own model exported from Python, "
                  "docs/plugins.md); 'default' = lgt when its weights are present")
      ->capture_default_str();
  cmd->add_option("-m,--model", a.model, "LGT checkpoint to use instead of the shipped one");
  cmd->add_option("-s,--seed", a.seed, "SUMO random seed")->capture_default_str();
  cmd->add_option("--scale", a.scale,
                  "demand scale (SUMO --scale): 2 = twice the vehicles; at most 100")
      ->capture_default_str()
      ->check(finite_in(0.0, 100.0, true));
  cmd->add_option("--end", a.end_s,
                  "stop after this many simulated seconds, > 0 (default: the "
                  "scenario's end)")
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("--predict-every", a.predict_every_s,
                  "seconds between prediction ticks (0.1 to 3600)")
      ->capture_default_str()
      ->check(finite_in(0.1, 3600.0));
  cmd->add_option("--min-history", a.min_history_s,
                  "forecast a vehicle once it has been seen this long (s, 0..3600); shorter "
                  "histories than 5 s are padded")
      ->capture_default_str()
      ->check(finite_in(0.0, 3600.0));
  cmd->add_option("-r,--results-dir", a.results_dir,
                  "folder under which each run writes its own folder")
      ->capture_default_str();
  cmd->add_option("-o,--out", a.out,
                  "write this run's results exactly here instead (a new or empty folder)");
  cmd->add_flag("--overwrite", a.overwrite,
                "let -o name a folder that holds an earlier run: its run files are removed first");
  cmd->add_flag("--save-forecasts", a.save_forecasts,
                "also write forecasts.csv, truth.csv and tracks.csv (docs/formats.md)");
  cmd->add_option("-j,--threads", a.threads,
                  "CPU threads for the network (lgt: N workers, each forecasting its part of "
                  "a tick's vehicles on one thread; torchscript: LibTorch's threads; default: 2 "
                  "on a machine with two CPU threads or more, else 1)")
      ->check(CLI::Range(1, 64));
  cmd->add_flag("-q,--quiet", a.quiet, "no progress, only the final table");
  cmd->add_option("--drive", a.drive,
                  "let the predictor drive these vehicles (ids, comma-separated or repeated): "
                  "each is moved along its most probable mode until the next tick, so the "
                  "forecasts change the traffic; their own forecasts are not graded")
      ->delimiter(',');
  cmd->add_option("--drive-mode", a.drive_mode,
                  "how driven vehicles follow their most probable mode: replay (placed on its "
                  "points, ignoring car following: they can drive into others) or follow (its "
                  "speed and lane asked of SUMO, which keeps its safe speed and the route)")
      ->capture_default_str()
      ->check(CLI::IsMember({"replay", "follow"}));
  cmd->add_option("--drive-share", a.drive_share,
                  "let the predictor drive this share of the vehicles (0..1), drawn per vehicle "
                  "on its first step from a hash of --seed and its id (reproducible; recorded "
                  "in metrics.json as \"driven\")")
      ->check(finite_in(0.0, 1.0));
  cmd->add_option("--drive-class", a.drive_classes,
                  "only vehicles of these classes count for --drive-share (car, bus, truck, "
                  "motorcycle, bicycle, other; alone: all of them are driven)")
      ->delimiter(',');
  cmd->add_option("--drive-from", a.drive_from,
                  "only vehicles first seen on these SUMO edges count for --drive-share "
                  "(alone: all of them are driven)")
      ->delimiter(',');
  cmd->add_flag("--no-counterfactual", a.no_counterfactual,
                "with driving: skip the second run of the same scenario left to SUMO (same seed, "
                "scale and events) that measures the driven vehicles undriven (progress, speed "
                "and acceleration distributions against them; it costs the time of a run "
                "without forecasts)");
  cmd->add_option("--events", a.events,
                  "scripted events (JSON: hard brakes, lane and edge closures, speed limits, "
                  "traffic-light switches, demand surges; docs/formats.md): forecast error "
                  "around each before, during and after it, its recovery time, a timeline "
                  "picture per event in <run>/events/ (example: scenarios/default/events.json)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--serial", a.serial,
                "grade and forecast on the stepping thread instead of a worker thread that "
                "runs a few steps behind SUMO (same results, slower; runs with --drive are "
                "always serial; snapshots are drawn on a thread of their own either way)");
  auto* snap = "Snapshots";
  cmd->add_flag("--snapshots", a.snapshots,
                "write pictures of chosen forecasts to <run>/snapshots/ with index.html and\n"
                "index.md; alone it picks the 12 worst forecasts by minFDE6 (any --snapshot-*\n"
                "option below also turns snapshots on)")
      ->group(snap);
  cmd->add_option("--snapshot-every", a.snapshot_policy.every_s,
                  "pictures of the forecasts of the first tick after every N simulated seconds")
      ->group(snap)
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("--snapshot-worst", a.snapshot_policy.worst_k,
                  "pictures of the K worst forecasts by minFDE6 (1..100000)")
      ->group(snap)
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--snapshot-misses", a.snapshot_policy.misses_only,
                "only forecasts that missed (minFDE6 > 2 m)")
      ->group(snap);
  cmd->add_option("--snapshot-vehicle", a.snapshot_policy.vehicle_id,
                  "only this vehicle's forecasts")
      ->group(snap);
  cmd->add_option("--snapshot-events", a.snapshot_events,
                  "pictures of the forecasts of the N vehicles nearest each scripted event\n"
                  "(--events; within its radius) at the tick it starts, titled with the event")
      ->group(snap)
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--snapshot-size", a.snapshot_size, "picture size in pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192))
      ->group(snap);
  cmd->add_option(
         "--snapshot-view", a.snapshot_view,
         "target: the vehicle, its heading up, with its truth and modes in the frame; scene: "
         "the whole network")
      ->capture_default_str()
      ->check(CLI::IsMember({"target", "scene"}))
      ->group(snap);
  cmd->add_option("--animate", a.animate,
                  "one vehicle's forecasts over time as an animation in snapshots/ (ffmpeg)")
      ->group(snap);
  cmd->add_option("--animate-format", a.animate_format, "gif or mp4")
      ->capture_default_str()
      ->check(CLI::IsMember({"gif", "mp4"}))
      ->group(snap);
}

}  // namespace lgt::cli
