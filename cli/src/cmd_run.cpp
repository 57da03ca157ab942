// lgt run: a scenario end to end — SUMO steps, the predictor forecasts every vehicle on
// each tick, the scorer grades online, the results land in a run folder.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/factory.h"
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
  bool save_forecasts = false;
  bool quiet = false;
  int threads = 2;
};

int run(const RunArgs& a) {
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

  const fs::path dir = a.out.empty() ? make_run_dir(a.results_dir, scenario, predictor->name(),
                                                    a.seed)
                                     : fs::path(a.out);
  fs::create_directories(dir);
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

  sim::Session session(so);
  Progress progress(!a.quiet);
  sim::LoopOptions lo;
  lo.scenario = scenario;
  lo.predict_every_s = a.predict_every_s;
  lo.min_history_s = a.min_history_s;
  lo.on_progress = [&](const sim::LoopProgress& p) {
    char text[160];
    std::snprintf(text, sizeof(text), "t=%.0fs  vehicles %zu  graded %zu  pending %zu  minFDE6 %.2f m",
                  p.time_s, p.vehicles, p.graded, p.pending, p.running_min_fde6);
    progress.update(p.end_s > 0 ? std::min(1.0, p.time_s / p.end_s) : -1.0, text);
  };
  lo.on_graded = [&](const sim::GradedForecast& g) {
    sim::write_graded_row(graded_csv.stream(), g);
    if (truth_csv) sim::write_truth_row(truth_csv->stream(), g);
  };
  if (a.save_forecasts) {
    lo.on_step = [&](const sim::SceneSnapshot& s) { sim::write_tracks_rows(tracks_csv->stream(), s); };
    lo.on_forecasts = [&](const std::vector<sim::Forecast>& fs, const sim::SceneSnapshot& s,
                          const sim::History&) {
      const std::string id = sim::make_scenario_id(scenario, s.time_s);
      for (const auto& f : fs) sim::write_forecast_rows(forecasts_csv->stream(), id, f);
    };
  }
  const auto forecast = [&](const sim::SceneSnapshot& s, const sim::History& h,
                            const std::vector<std::string>& targets) {
    return predictor->predict({&s, &h, &graph, targets});
  };
  const sim::LoopResult r = sim::run_closed_loop(session, forecast, lo);
  progress.done();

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
                   {"steps", r.steps},
                   {"simulated_s", r.sim_time_s},
                   {"forecasts", r.forecasts},
                   {"max_vehicles", r.max_vehicles},
                   {"wall_s", wall_s},
                   {"timing_s",
                    {{"sumo_step", r.step_s},
                     {"history", r.history_s},
                     {"predict", r.predict_s},
                     {"score", r.score_s}}}});
  nlohmann::json out = sim::to_json(r.metrics);
  out["manifest"] = manifest;
  graded_csv.commit();
  if (a.save_forecasts) {
    forecasts_csv->commit();
    truth_csv->commit();
    tracks_csv->commit();
  }
  write_file_atomic((dir / "metrics.json").string(), out.dump(2) + "\n");

  if (!a.quiet) {
    std::cout << "\n" << scenario << " — " << predictor->name() << ", seed " << a.seed << ", "
              << r.sim_time_s << " s simulated in " << std::fixed << std::setprecision(1) << wall_s
              << " s wall, " << r.forecasts << " forecasts, up to " << r.max_vehicles
              << " vehicles\n";
    std::cout.unsetf(std::ios::fixed);
  }
  sim::print_metric_table(std::cout, r.metrics);
  std::cout << "results: " << dir.string() << "\n";
  return 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run a SUMO scenario in closed loop: forecast every vehicle each prediction tick, grade\n"
      "each forecast when its 6 s horizon has elapsed (AV2 metrics), write a run folder.");
  cmd->add_option("scenario", opts->scenario,
                  "SUMO .sumocfg to run (default: the bundled scenarios/default)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-p,--predictor", opts->predictor,
                  "lgt (the shipped LGT network), lane (lane-graph following), cv (constant "
                  "velocity); 'default' = lgt when its weights are present")
      ->capture_default_str();
  cmd->add_option("-m,--model", opts->model, "LGT checkpoint to use instead of the shipped one");
  cmd->add_option("-s,--seed", opts->seed, "SUMO random seed")->capture_default_str();
  cmd->add_option("--scale", opts->scale, "demand scale (SUMO --scale): 2 = twice the vehicles")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--end", opts->end_s, "stop after this many simulated seconds (default: the "
                                        "scenario's end)");
  cmd->add_option("--predict-every", opts->predict_every_s, "seconds between prediction ticks")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--min-history", opts->min_history_s,
                  "forecast a vehicle once it has been seen this long (s); shorter histories "
                  "than 5 s are padded")
      ->capture_default_str();
  cmd->add_option("-r,--results-dir", opts->results_dir,
                  "folder under which each run writes its own folder")
      ->capture_default_str();
  cmd->add_option("-o,--out", opts->out, "write this run's results exactly here instead");
  cmd->add_flag("--save-forecasts", opts->save_forecasts,
                "also write forecasts.csv, truth.csv and tracks.csv (docs/formats.md)");
  cmd->add_option("-j,--threads", opts->threads, "CPU threads for the network")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("-q,--quiet", opts->quiet, "no progress, only the final table");
  cmd->callback([opts] { exit_code() = run(*opts); });
}

LGT_REGISTER_COMMAND(10, add);

}  // namespace
}  // namespace lgt::cli
