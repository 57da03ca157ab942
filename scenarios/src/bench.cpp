#include "lgt/scenarios/bench.h"

#include <cstdint>

#include "lgt/core/resources.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/builder.h"
#include "lgt/predictor/factory.h"

namespace lgt::scenarios {

BenchOutcome run_bench(const BenchRequest& a, std::FILE* log) {
  const std::string cfg =
      a.sumocfg.empty() ? core::resource_path("scenarios/grid_signalized/grid_signalized.sumocfg")
                        : a.sumocfg;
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
  if (log != nullptr) {
    std::fprintf(
        log,
        "lgt bench: %s at scale %g, %g s, predictor %s, %d alternating %s repetitions, %s loop\n",
        lo.scenario.c_str(), a.scale, a.end_s, predictor->name().c_str(), a.reps,
        driving ? "undriven/driven closed-loop" : "bare/closed-loop",
        a.serial ? "serial" : "pipelined");
  }
  const auto r = sim::measure_overhead(
      so, fn, lo, a.reps,
      [driving, log](int rep, const sim::OverheadReport& o) {
        if (log == nullptr) return;
        std::fprintf(log, "  rep %d: best %s %.2f s, best %s %.2f s\n", rep,
                     driving ? "undriven" : "bare", o.bare_s, driving ? "driven" : "closed loop",
                     o.full_s);
      },
      driving ? &undriven : nullptr);
  BenchOutcome out;
  out.request = a;
  out.scenario = lo.scenario;
  out.predictor = predictor->name();
  out.driving = driving;
  out.report = r;
  return out;
}

void print_bench(std::FILE* out, const BenchOutcome& o) {
  const BenchRequest& a = o.request;
  const sim::OverheadReport& r = o.report;
  const bool driving = o.driving;
  const auto& f = r.full;
  const double per_vehicle_ms = f.forecasts > 0 ? 1e3 * f.predict_s / f.forecasts : 0.0;
  std::fprintf(out, "scenario %s, scale %.2f, %.0f s simulated, predictor %s, forecast every 1 s\n",
               o.scenario.c_str(), a.scale, a.end_s, o.predictor.c_str());
  std::fprintf(out, "max simultaneous vehicles %zu, forecasts %zu, graded %zu\n", f.max_vehicles,
               f.forecasts, f.metrics.overall.count());
  if (driving) {
    std::fprintf(out, "driving %.0f %% of the vehicles (%s), %zu driven\n", 100.0 * a.drive_share,
                 a.drive_mode.c_str(), f.driven.size());
  }
  std::fprintf(out, "%-21s %.3f s (best of %d)\n",
               driving ? "closed loop, undriven" : "bare SUMO stepping", r.bare_s, r.reps);
  std::fprintf(out, "%-21s %.3f s (best of %d, %s)\n",
               driving ? "closed loop, driven" : "closed loop", r.full_s, r.reps,
               f.pipelined ? "pipelined" : "serial: driving needs each tick's plans first");
  std::fprintf(out,
               "  SUMO step %.3f s (reading states %.3f), history %.3f, predict %.3f "
               "(%.3f ms per vehicle), score %.3f\n",
               f.step_s, f.read_s, f.history_s, f.predict_s, per_vehicle_ms, f.score_s);
  if (f.pipelined) {
    std::fprintf(
        out,
        "  (history, predict and score ran on the worker thread; the stepping thread spent "
        "%.3f s handing snapshots over and %.3f s waiting for it)\n",
        f.handoff_s, f.stall_s);
  }
  std::fprintf(out, "%s %.3f  (wall time%s)\n",
               driving ? "drive cost ratio   " : "overhead ratio     ", r.ratio,
               driving ? ": driven / undriven" : ", the target's measure");
  std::fprintf(out, "CPU time            %s %.3f s, %s %.3f s, ratio %.3f (all threads)\n",
               driving ? "undriven" : "bare", r.bare_cpu_s, driving ? "driven" : "closed loop",
               r.full_cpu_s, r.cpu_ratio);
}

nlohmann::json to_json(const BenchOutcome& o) {
  const BenchRequest& a = o.request;
  const sim::OverheadReport& r = o.report;
  const bool driving = o.driving;
  const auto& f = r.full;
  const double per_vehicle_ms = f.forecasts > 0 ? 1e3 * f.predict_s / f.forecasts : 0.0;
  nlohmann::json j;
  j.update({{"scenario", o.scenario},
            {"scale", a.scale},
            {"end_s", a.end_s},
            {"predictor", o.predictor},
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
  return j;
}

}  // namespace lgt::scenarios
