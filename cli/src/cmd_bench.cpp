// lgt bench: the closed-loop overhead benchmark — what history, forecasting and scoring add
// to bare SUMO stepping, as a ratio measured in one process (target: at most 1.25 with the
// constant-velocity baseline at ~200 simultaneous vehicles, forecasting everyone at 1 Hz).
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "lgt/core/resources.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/predictor/factory.h"
#include "lgt/sim/closed_loop.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  std::string scenario;
  std::string predictor = "cv";
  std::string model;
  double scale = 2.0;
  double end_s = 300.0;
  int reps = 3;
  int threads = 2;
  bool serial = false;
  double drive_share = 0.0;
  std::string drive_mode = "follow";
  std::string out;
};

int bench(const BenchArgs& a) {
  const std::string cfg =
      a.scenario.empty() ? core::resource_path("scenarios/grid_signalized/grid_signalized.sumocfg")
                         : a.scenario;
  const auto graph = maps::build_lane_graph(sim::net_file_of_sumocfg(cfg));
  auto predictor = predictor::make_predictor(a.predictor, a.model, a.threads);
  sim::SessionOptions so;
  so.sumocfg = cfg;
  so.demand_scale = a.scale;
  so.end_s = a.end_s;
  sim::LoopOptions lo;
  lo.scenario = core::scenario_name(cfg);
  lo.pipelined = !a.serial;
  // With --drive-share: the same closed loop undriven is the first arm (the cost of driving).
  // Both arms then check forecasts against the lane graph, as lgt run does.
  const bool driving = a.drive_share > 0.0;
  if (driving) lo.lane_graph = &graph;
  const sim::LoopOptions undriven = lo;
  if (driving) {
    lo.drive.share = a.drive_share;
    lo.drive.seed = static_cast<std::uint64_t>(so.seed);
    sim::drive_mode_from_string(a.drive_mode, &lo.drive.mode);  // CLI11 checked the name
  }
  const auto fn = [&](const sim::SceneSnapshot& s, const sim::History& h,
                      const std::vector<std::string>& targets) {
    return predictor->predict({&s, &h, &graph, targets});
  };
  std::cerr << "lgt bench: " << lo.scenario << " at scale " << a.scale << ", " << a.end_s
            << " s, predictor " << predictor->name() << ", " << a.reps
            << (driving ? " alternating undriven/driven closed-loop repetitions, "
                        : " alternating bare/closed-loop repetitions, ")
            << (a.serial ? "serial" : "pipelined") << " loop\n";
  const auto r = sim::measure_overhead(
      so, fn, lo, a.reps,
      [driving](int rep, const sim::OverheadReport& o) {
        std::fprintf(stderr, "  rep %d: best %s %.2f s, best %s %.2f s\n", rep,
                     driving ? "undriven" : "bare", o.bare_s, driving ? "driven" : "closed loop",
                     o.full_s);
      },
      driving ? &undriven : nullptr);
  const auto& f = r.full;
  const double per_vehicle_ms = f.forecasts > 0 ? 1e3 * f.predict_s / f.forecasts : 0.0;
  std::printf("scenario %s, scale %.2f, %.0f s simulated, predictor %s, forecast every 1 s\n",
              lo.scenario.c_str(), a.scale, a.end_s, predictor->name().c_str());
  std::printf("max simultaneous vehicles %zu, forecasts %zu, graded %zu\n", f.max_vehicles,
              f.forecasts, f.metrics.overall.count());
  if (driving) {
    std::printf("driving %.0f %% of the vehicles (%s), %zu driven\n", 100.0 * a.drive_share,
                a.drive_mode.c_str(), f.driven.size());
  }
  std::printf("%-21s %.3f s (best of %d)\n",
              driving ? "closed loop, undriven" : "bare SUMO stepping", r.bare_s, r.reps);
  std::printf("%-21s %.3f s (best of %d, %s)\n", driving ? "closed loop, driven" : "closed loop",
              r.full_s, r.reps,
              f.pipelined ? "pipelined" : "serial: driving needs each tick's plans first");
  std::printf(
      "  SUMO step %.3f s (reading states %.3f), history %.3f, predict %.3f "
      "(%.3f ms per vehicle), score %.3f\n",
      f.step_s, f.read_s, f.history_s, f.predict_s, per_vehicle_ms, f.score_s);
  if (f.pipelined) {
    std::printf(
        "  (history, predict and score ran on the worker thread; the stepping thread spent "
        "%.3f s handing snapshots over and %.3f s waiting for it)\n",
        f.handoff_s, f.stall_s);
  }
  std::printf("%s %.3f  (wall time%s)\n", driving ? "drive cost ratio   " : "overhead ratio     ",
              r.ratio, driving ? ": driven / undriven" : ", the target's measure");
  std::printf("CPU time            %s %.3f s, %s %.3f s, ratio %.3f (all threads)\n",
              driving ? "undriven" : "bare", r.bare_cpu_s, driving ? "driven" : "closed loop",
              r.full_cpu_s, r.cpu_ratio);
  if (!a.out.empty()) {
    nlohmann::json j = base_manifest("bench");
    j.update({{"scenario", lo.scenario},
              {"scale", a.scale},
              {"end_s", a.end_s},
              {"predictor", predictor->name()},
              {"reps", r.reps},
              {"bare_s", r.bare_s},
              {"closed_loop_s", r.full_s},
              {"ratio", r.ratio},
              {"drive_share", a.drive_share},
              {"drive_mode", driving ? nlohmann::json(a.drive_mode) : nlohmann::json()},
              {"driven", f.driven.size()},
              {"pipelined", f.pipelined},
              {"bare_cpu_s", r.bare_cpu_s},
              {"closed_loop_cpu_s", r.full_cpu_s},
              {"cpu_ratio", r.cpu_ratio},
              {"max_vehicles", f.max_vehicles},
              {"forecasts", f.forecasts},
              {"predict_ms_per_vehicle", per_vehicle_ms},
              {"breakdown_s",
               {{"sumo_step", f.step_s},
                {"read_states", f.read_s},
                {"history", f.history_s},
                {"predict", f.predict_s},
                {"score", f.score_s},
                {"handoff", f.handoff_s},
                {"stall", f.stall_s}}}});
    write_file_atomic(a.out, j.dump(2) + "\n");
  }
  return 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand(
      "bench",
      "Measure what history, forecasting and scoring add to bare SUMO stepping: bare and\n"
      "closed-loop runs of one scenario alternate in this process; prints the ratio.");
  cmd->add_option("scenario", opts->scenario,
                  "SUMO .sumocfg (default: scenarios/grid_signalized, ~200 vehicles at scale 2)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-p,--predictor", opts->predictor, "lgt, lane or cv")->capture_default_str();
  cmd->add_option("-m,--model", opts->model, "LGT checkpoint (default: the shipped one)");
  cmd->add_option("--scale", opts->scale, "demand scale")
      ->capture_default_str()
      ->check(finite_in(0.0, 100.0, true));
  cmd->add_option("--end", opts->end_s, "simulated seconds per run")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("--reps", opts->reps, "repetitions of each (best is kept)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->add_option("-j,--threads", opts->threads, "CPU threads for the network")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--serial", opts->serial,
                "measure the serial loop (everything on the stepping thread) instead of the "
                "default pipelined one");
  cmd->add_option("--drive-share", opts->drive_share,
                  "measure the cost of driving this share of the vehicles instead: the same "
                  "closed loop undriven and driven alternate (lgt run --drive-share)")
      ->check(finite_in(0.0, 1.0));
  cmd->add_option("--drive-mode", opts->drive_mode, "with --drive-share: replay or follow")
      ->capture_default_str()
      ->check(CLI::IsMember({"replay", "follow"}));
  cmd->add_option("-o,--out", opts->out, "also write the numbers as JSON to this file");
  cmd->callback([opts] { exit_code() = bench(*opts); });
}

LGT_REGISTER_COMMAND(90, add);

}  // namespace
}  // namespace lgt::cli
