// lgt run: a scenario end to end — SUMO steps, the predictor forecasts every vehicle on
// each tick, the scorer grades online, the results land in a run folder.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "commands.h"
#include "interrupt.h"
#include "lgt/core/progress.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/factory.h"
#include "lgt/render/snapshot_taker.h"
#include "lgt/scenarios/report.h"
#include "lgt/sim/closed_loop.h"
#include "lgt/sim/observers.h"
#include "lgt/sim/results.h"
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
  int threads = 1;  // one LibTorch thread: see predictor/README.md, "Threads"
  // Snapshots (pictures of chosen forecasts).
  bool snapshots = false;
  render::SnapshotPolicy snapshot_policy;
  int snapshot_size = 1024;
  std::string snapshot_view = "target";
  std::string animate;  // vehicle id: its forecasts over time as an animation
  std::string animate_format = "gif";
};

render::SnapshotPolicy policy_of(const RunArgs& a) {
  render::SnapshotPolicy p = a.snapshot_policy;
  if (!a.animate.empty()) p.vehicle_id = a.animate;
  // --snapshots alone: the 12 worst forecasts of the run.
  if (p.every_s <= 0.0 && p.worst_k == 0 && !p.misses_only && p.vehicle_id.empty()) {
    p.worst_k = 12;
  }
  return p;
}

render::SnapshotOptions picture_options_of(const RunArgs& a) {
  render::SnapshotOptions o;
  o.size_px = a.snapshot_size;
  o.view = a.snapshot_view == "scene" ? render::ViewKind::kScene : render::ViewKind::kTarget;
  return o;
}

// --drive, --drive-share, --drive-class, --drive-from as a selection; the classes and
// edges are checked against the class names and the network (lgt::InputError).
sim::DriveSelection drive_selection_of(const RunArgs& a, const maps::LaneGraph& graph,
                                       const std::string& net) {
  sim::DriveSelection d;
  sim::drive_mode_from_string(a.drive_mode, &d.mode);  // CLI11 checked the name
  d.ids = a.drive;
  d.seed = static_cast<std::uint64_t>(a.seed);
  d.share = a.drive_share;
  for (const auto& name : a.drive_classes) {
    sim::AgentClass c;
    if (!sim::agent_class_from_string(name, &c)) {
      throw InputError("--drive-class: unknown class '" + name +
                       "' (car, bus, truck, motorcycle, bicycle, other)");
    }
    d.classes.push_back(c);
  }
  if (!a.drive_from.empty()) {
    std::set<std::string> edges;
    for (const auto& s : graph.segments()) {
      const auto underscore = s.sumo_lane.rfind('_');
      edges.insert(s.sumo_lane.substr(0, underscore));
    }
    for (const auto& e : a.drive_from) {
      if (edges.count(e) == 0) {
        throw InputError("--drive-from: " + net + " has no edge '" + e + "' with a drivable lane");
      }
    }
    d.from_edges = a.drive_from;
  }
  // A class or edge filter alone selects every vehicle it lets through.
  if (d.share <= 0.0 && (!d.classes.empty() || !d.from_edges.empty())) d.share = 1.0;
  return d;
}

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

  sim::RunRecorder recorder(dir, scenario, a.save_forecasts);
  // Pictures are drawn on the snapshot writer's own thread, so snapshots do not keep the
  // loop serial (an OSMesa context belongs to the thread that made it).
  std::optional<render::SnapshotTaker> snapshots;
  if (wants_snapshots(a)) snapshots.emplace(dir, graph, policy_of(a), picture_options_of(a));

  sim::Session session(so);
  core::Progress progress(!a.quiet);
  sim::ProgressPrinter progress_printer(progress);
  sim::LoopOptions lo;
  lo.scenario = scenario;
  lo.predict_every_s = a.predict_every_s;
  lo.min_history_s = a.min_history_s;
  lo.pipelined = !a.serial;
  lo.drive = drive_selection_of(a, graph, net);
  lo.lane_graph = &graph;  // the off-road check of graded forecasts
  lo.stop = &interrupt.flag();
  lo.observers = {&recorder, &progress_printer};
  if (snapshots) lo.observers.push_back(&*snapshots);
  const auto forecast = [&](const sim::SceneSnapshot& s, const sim::History& h,
                            const std::vector<std::string>& targets) {
    return predictor->predict({&s, &h, &graph, targets});
  };
  const sim::LoopResult r = sim::run_closed_loop(session, forecast, lo);
  progress.done();

  std::size_t pictures = 0;
  if (snapshots) {
    const fs::path animation =
        a.animate.empty() ? "" : snapshots->folder() / (a.animate + "." + a.animate_format);
    const auto done =
        snapshots->finish(scenario + " — " + predictor->name() + ", seed " + std::to_string(a.seed),
                          a.animate, animation);
    if (!a.animate.empty() && !done.animation_written) {
      std::cerr << "lgt run: note: fewer than two graded forecasts of " << a.animate
                << ", no animation written\n";
    }
    pictures = done.pictures;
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
                   {"model", a.predictor.rfind("torchscript:", 0) == 0
                                 ? fs::absolute(a.predictor.substr(12)).lexically_normal().string()
                                 : a.model},
                   {"predict_every_s", a.predict_every_s},
                   {"min_history_s", a.min_history_s},
                   {"end_s", a.end_s > 0.0 ? nlohmann::json(a.end_s) : nlohmann::json(nullptr)},
                   {"interrupted", r.stopped},
                   {"interrupted_by",
                    r.stopped ? nlohmann::json(signal_name(interrupt.signal())) : nlohmann::json()},
                   {"snapshots", pictures},
                   {"wall_s", wall_s},
                   {"drive", a.drive},
                   {"drive_share", lo.drive.share},
                   {"drive_classes", a.drive_classes},
                   {"drive_from", a.drive_from},
                   {"driven", r.driven}});
  manifest.update(sim::to_json(r));
  manifest["timing_s"]["snapshots_loop"] = snapshots ? snapshots->loop_seconds() : 0.0;
  manifest["timing_s"]["snapshots_drawing"] = snapshots ? snapshots->drawing_seconds() : 0.0;
  nlohmann::json out = sim::to_json(r.metrics);
  out["manifest"] = manifest;
  recorder.commit();
  write_file_atomic((dir / "metrics.json").string(), out.dump(2) + "\n");
  out_dir.commit();
  // The page is a view of the files above: if it fails, the run's results still stand.
  bool report = false;
  try {
    scenarios::write_run_report(dir);
    report = true;
  } catch (const std::exception& e) {
    std::cerr << "lgt run: note: no report.html: " << e.what() << "\n";
  }

  if (!a.quiet) {
    std::cout << "\n"
              << scenario << " — " << predictor->name() << ", seed " << a.seed << ", "
              << r.sim_time_s << " s simulated in " << std::fixed << std::setprecision(1) << wall_s
              << " s wall, " << r.forecasts << " forecasts, up to " << r.max_vehicles
              << " vehicles\n";
    std::cout.unsetf(std::ios::fixed);
  }
  sim::print_metric_table(std::cout, r.metrics);
  if (!lo.drive.empty()) {
    const bool follow = lo.drive.mode == sim::DriveMode::kFollow;
    std::cout << "driven by the predictor (" << sim::to_string(lo.drive.mode)
              << "): " << r.driven.size() << " vehicle(s), " << r.driven_steps
              << (follow ? " steps at the planned speed, " : " placed steps, ") << r.drive_refused
              << (follow ? " refused by SUMO, " : " placements refused by SUMO, ");
    if (follow) {
      std::cout << r.drive_lane_changes << " lane changes asked, " << r.drive_off_route
                << " modes off the route (route kept); ";
    } else {
      std::cout << r.drive_handed_back << " hand-backs to SUMO on a route's last edge; ";
    }
    std::cout << r.drive_overlaps << " box overlaps with other vehicles ("
              << r.drive_overlapping_vehicles << " driven vehicles); " << r.collided_vehicles
              << " vehicles in collisions (SUMO removes them)\n";
    const auto motion = [](const char* who, const sim::MotionSummary& m) {
      const auto pct = [&](std::size_t n) {
        return m.steps ? 100.0 * static_cast<double>(n) / static_cast<double>(m.steps) : 0.0;
      };
      char buf[256];
      std::snprintf(buf, sizeof(buf),
                    "%s %.1f km, %zu collisions (%.2f per km), |accel| > 10 m/s2 in %.2f %% of "
                    "steps, braking > 4.5 m/s2 in %.2f %%, standing %.1f %%, off-road %.2f %%",
                    who, m.km, m.collisions, m.collisions_per_km(), pct(m.accel_over),
                    pct(m.decel_over), pct(m.standstill), pct(m.off_road));
      return std::string(buf);
    };
    std::cout << "driving: " << motion("driven", r.drive_realism.driven) << "; "
              << motion("SUMO's", r.drive_realism.sumo) << "\n";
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
  if (report) std::cout << "report: " << (dir / "report.html").string() << "\n";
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
