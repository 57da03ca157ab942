// What history, forecasting and scoring add to bare SUMO stepping, as a ratio measured in
// one process: bare and full runs of the same scenario alternate, best of N each.
//
//   bench_closed_loop [SCENARIO.sumocfg] [--scale S] [--end S] [--reps N]
// Default: scenarios/grid_signalized at scale 2 for 300 s (~200 simultaneous vehicles).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lgt/maps/builder.h"
#include "lgt/predictor/predictor.h"
#include "lgt/sim/closed_loop.h"

int main(int argc, char** argv) {
  std::string cfg = std::string(LGT_SOURCE_DIR) + "/scenarios/grid_signalized/grid_signalized.sumocfg";
  double scale = 2.0, end_s = 300.0;
  int reps = 3;
  std::string predictor_name = "cv";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scale" && i + 1 < argc) scale = std::atof(argv[++i]);
    else if (a == "--end" && i + 1 < argc) end_s = std::atof(argv[++i]);
    else if (a == "--reps" && i + 1 < argc) reps = std::atoi(argv[++i]);
    else if (a == "--predictor" && i + 1 < argc) predictor_name = argv[++i];
    else cfg = a;
  }
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  using namespace lgt;
  const auto graph = maps::build_lane_graph(sim::net_file_of_sumocfg(cfg));
  auto predictor = predictor_name == "lane" ? predictor::make_lane_following()
                                            : predictor::make_constant_velocity();
  sim::SessionOptions so;
  so.sumocfg = cfg;
  so.demand_scale = scale;
  so.end_s = end_s;

  double best_bare = 1e30, best_full = 1e30;
  sim::LoopResult last;
  for (int r = 0; r < reps; ++r) {
    {
      so.observe = false;
      sim::Session s(so);
      const auto t0 = std::chrono::steady_clock::now();
      while (!s.finished()) s.step();
      best_bare = std::min(best_bare, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    {
      so.observe = true;
      sim::Session s(so);
      const auto fn = [&](const sim::SceneSnapshot& snap, const sim::History& h,
                          const std::vector<std::string>& targets) {
        return predictor->predict({&snap, &h, &graph, targets});
      };
      sim::LoopOptions lo;
      last = sim::run_closed_loop(s, fn, lo);
      best_full = std::min(best_full, last.wall_s);
    }
    std::fprintf(stderr, "rep %d: bare %.2f s, full %.2f s\n", r + 1, best_bare, best_full);
  }
  std::printf("scenario %s, scale %.2f, %.0f s simulated, predictor %s, forecast every 1 s\n",
              cfg.c_str(), scale, end_s, predictor->name().c_str());
  std::printf("max simultaneous vehicles %zu, forecasts %zu, graded %zu\n", last.max_vehicles,
              last.forecasts, last.metrics.overall.count());
  std::printf("bare SUMO stepping  %.3f s (best of %d)\n", best_bare, reps);
  std::printf("closed loop         %.3f s (best of %d): step %.3f of which reading states %.3f, "
              "history %.3f, predict %.3f, score %.3f\n",
              best_full, reps, last.step_s, last.read_s, last.history_s, last.predict_s,
              last.score_s);
  std::printf("overhead ratio      %.3f (target <= 1.25)\n", best_full / best_bare);
  return 0;
}
