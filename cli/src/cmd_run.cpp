// lgt run: a scenario end to end — SUMO steps, the predictor forecasts every vehicle on
// each tick, the scorer grades online, the results land in a run folder. The options are
// parsed here; the run itself is scenarios::ScenarioRun (run_scenario.h).
#include <atomic>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "interrupt.h"
#include "lgt/core/error.h"
#include "lgt/scenarios/run_scenario.h"
#include "lgt/sim/drive.h"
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
  std::string drive_mode = "replay";
  double drive_share = 0.0;
  std::vector<std::string> drive_classes, drive_from;
  bool no_counterfactual = false;
  int threads = 1;  // one LibTorch thread: see predictor/README.md, "Threads"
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

// Any snapshot option asks for snapshots.
bool wants_snapshots(const RunArgs& a) {
  const auto& p = a.snapshot_policy;
  return a.snapshots || !a.animate.empty() || p.every_s > 0.0 || p.worst_k > 0 || p.misses_only ||
         !p.vehicle_id.empty() || a.snapshot_events > 0;
}

scenarios::RunRequest request_of(const RunArgs& a, const std::atomic<int>& stop) {
  scenarios::RunRequest rq;
  rq.sumocfg = a.scenario.empty() ? default_scenario() : a.scenario;
  if (!fs::exists(rq.sumocfg)) throw InputError(rq.sumocfg + ": scenario file not found");
  rq.predictor = a.predictor;
  rq.model = a.model;
  rq.threads = a.threads;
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

int run(const RunArgs& a) {
  // SIGINT/SIGTERM from here on stop the loop; the run folder is still written in full.
  const InterruptGuard interrupt("lgt run");
  stop_with_suite();
  scenarios::ScenarioRun run(request_of(a, interrupt.flag()));
  OutputDir out_dir(a.out.empty()
                        ? make_run_dir(a.results_dir, run.scenario(), run.predictor(), a.seed)
                        : fs::path(a.out),
                    a.overwrite, a.out.empty() ? "-r" : "-o");
  const scenarios::RunOutcome outcome = run.run(out_dir.path());
  out_dir.commit();
  scenarios::print_run_summary(std::cout, std::cerr, outcome, a.quiet);
  return outcome.stop_signal ? interrupted_exit_code(outcome.stop_signal) : 0;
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
                  "velocity), torchscript:FILE.pt (your own model exported from Python, "
                  "docs/plugins.md); 'default' = lgt when its weights are present")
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
  cmd->add_option("--drive-mode", opts->drive_mode,
                  "how driven vehicles follow their most probable mode: replay (placed on its "
                  "points, ignoring car following: they can drive into others) or follow (its "
                  "speed and lane asked of SUMO, which keeps its safe speed and the route)")
      ->capture_default_str()
      ->check(CLI::IsMember({"replay", "follow"}));
  cmd->add_option("--drive-share", opts->drive_share,
                  "let the predictor drive this share of the vehicles (0..1), drawn per vehicle "
                  "on its first step from a hash of --seed and its id (reproducible; recorded "
                  "in metrics.json as \"driven\")")
      ->check(finite_in(0.0, 1.0));
  cmd->add_option("--drive-class", opts->drive_classes,
                  "only vehicles of these classes count for --drive-share (car, bus, truck, "
                  "motorcycle, bicycle, other; alone: all of them are driven)")
      ->delimiter(',');
  cmd->add_option("--drive-from", opts->drive_from,
                  "only vehicles first seen on these SUMO edges count for --drive-share "
                  "(alone: all of them are driven)")
      ->delimiter(',');
  cmd->add_flag("--no-counterfactual", opts->no_counterfactual,
                "with driving: skip the second run of the same scenario left to SUMO (same seed, "
                "scale and events) that measures the driven vehicles undriven (progress, speed "
                "and acceleration distributions against them; it costs the time of a run "
                "without forecasts)");
  cmd->add_option("--events", opts->events,
                  "scripted events (JSON: hard brakes, lane and edge closures, speed limits, "
                  "traffic-light switches, demand surges; docs/formats.md): forecast error "
                  "around each before, during and after it, its recovery time, a timeline "
                  "picture per event in <run>/events/ (example: scenarios/default/events.json)")
      ->check(CLI::ExistingFile);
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
  cmd->add_option("--snapshot-events", opts->snapshot_events,
                  "pictures of the forecasts of the N vehicles nearest each scripted event\n"
                  "(--events; within its radius) at the tick it starts, titled with the event")
      ->group(snap)
      ->check(CLI::Range(1, 1000));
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
