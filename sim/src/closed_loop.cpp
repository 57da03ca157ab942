#include "lgt/sim/closed_loop.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

LoopResult run_closed_loop(Session& session, const ForecastFn& forecast,
                           const LoopOptions& options) {
  if (options.predict_every_s <= 0.0) throw InputError("--predict-every must be > 0");
  const double dt = session.options().step_length_s;
  const auto steps_per_tick = static_cast<std::int64_t>(std::lround(options.predict_every_s / dt));
  if (steps_per_tick < 1) throw InputError("--predict-every is shorter than one step");
  const auto progress_steps = std::max<std::int64_t>(1, std::lround(options.progress_every_s / dt));
  const auto min_points = static_cast<std::size_t>(std::lround(options.min_history_s / dt)) + 1;

  LoopResult result;
  Scorer scorer(options.scenario, dt);
  History history(options.history_steps);
  MetricAccumulator running;
  const auto start = Clock::now();
  std::vector<std::string> targets;

  while (!session.finished()) {
    auto t = Clock::now();
    const SceneSnapshot& snap = session.step();
    result.step_s += seconds_since(t);
    ++result.steps;
    result.max_vehicles = std::max(result.max_vehicles, snap.vehicles.size());
    if (options.on_step) options.on_step(snap);

    t = Clock::now();
    auto graded = scorer.observe(snap);
    for (const auto& g : graded) {
      running.add(g.score);
      if (options.on_graded) options.on_graded(g);
    }
    result.score_s += seconds_since(t);

    t = Clock::now();
    history.push(snap);
    result.history_s += seconds_since(t);

    if (forecast && snap.step % steps_per_tick == 0) {
      t = Clock::now();
      targets.clear();
      for (const auto& v : snap.vehicles) {
        if (history.of(v.id).size() >= min_points) targets.push_back(v.id);
      }
      if (!targets.empty()) {
        auto forecasts = forecast(snap, history, targets);
        if (forecasts.size() != targets.size()) {
          throw Error("predictor returned " + std::to_string(forecasts.size()) + " forecasts for " +
                      std::to_string(targets.size()) + " targets");
        }
        result.predict_s += seconds_since(t);
        if (options.on_forecasts) options.on_forecasts(forecasts, snap, history);
        t = Clock::now();
        // Targets and vehicles share the snapshot's order, so one forward walk pairs them.
        std::size_t vi = 0;
        for (std::size_t i = 0; i < targets.size(); ++i) {
          while (snap.vehicles[vi].id != targets[i]) ++vi;
          scorer.submit(std::move(forecasts[i]), snap.vehicles[vi]);
        }
        result.forecasts += targets.size();
        result.score_s += seconds_since(t);
      }
    }
    if (options.on_progress && snap.step % progress_steps == 0) {
      options.on_progress({snap.time_s, session.end_s(), snap.vehicles.size(), running.count(),
                           scorer.pending(), running.summary().min_fde6});
    }
  }
  scorer.finish();
  result.metrics = scorer.metrics();
  result.sim_time_s = session.time_s();
  result.read_s = session.read_s();
  result.wall_s = seconds_since(start);
  return result;
}

OverheadReport measure_overhead(SessionOptions so, const ForecastFn& forecast,
                                const LoopOptions& options, int reps,
                                const std::function<void(int, const OverheadReport&)>& on_rep) {
  if (reps < 1) throw InputError("--reps must be at least 1");
  OverheadReport report;
  report.bare_s = report.full_s = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    {
      so.observe = false;
      Session session(so);
      const auto t0 = Clock::now();
      while (!session.finished()) session.step();
      report.bare_s = std::min(report.bare_s, seconds_since(t0));
    }
    {
      so.observe = true;
      Session session(so);
      report.full = run_closed_loop(session, forecast, options);
      report.full_s = std::min(report.full_s, report.full.wall_s);
    }
    report.reps = r + 1;
    report.ratio = report.full_s / report.bare_s;
    if (on_rep) on_rep(r + 1, report);
  }
  return report;
}

}  // namespace lgt::sim
