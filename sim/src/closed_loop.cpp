#include "lgt/sim/closed_loop.h"

#include <time.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "lgt/maps/error.h"
#include "lgt/sim/drive.h"

namespace lgt::sim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Everything the loop does with a snapshot after SUMO produced it: grading, history,
// forecasts on ticks, callbacks. Runs on the stepping thread or on the worker.
class Consumer {
 public:
  Consumer(const ForecastFn& forecast, const LoopOptions& options, double dt, double end_s,
           LoopResult& result)
      : forecast_(forecast),
        options_(options),
        dt_(dt),
        end_s_(end_s),
        result_(result),
        scorer_(options.scenario, dt,
                PlausibilityChecker(options.plausibility, options.lane_graph)),
        history_(options.history_steps),
        driver_(options.drive) {
    steps_per_tick_ = static_cast<std::int64_t>(std::lround(options.predict_every_s / dt));
    progress_steps_ = std::max<std::int64_t>(1, std::lround(options.progress_every_s / dt));
    min_points_ = static_cast<std::size_t>(std::lround(options.min_history_s / dt)) + 1;
    driver_.set_lane_graph(options.lane_graph);
  }

  std::int64_t steps_per_tick() const { return steps_per_tick_; }
  // The snapshots consumed so far and the time of the last one.
  std::size_t consumed() const { return consumed_; }
  double last_time_s() const { return last_time_s_; }

  void consume(const SceneSnapshot& snap) {
    ++consumed_;
    last_time_s_ = snap.time_s;
    driver_.on_step(snap);
    for (LoopObserver* o : options_.observers) o->on_step(snap);
    result_.collided_vehicles += snap.collided.size();

    auto t = Clock::now();
    auto graded = scorer_.observe(snap);
    for (const auto& g : graded) {
      running_.add(g.score);
      for (LoopObserver* o : options_.observers) o->on_graded(g);
    }
    result_.score_s += seconds_since(t);

    t = Clock::now();
    history_.push(snap);
    result_.history_s += seconds_since(t);

    if (forecast_ && snap.step % steps_per_tick_ == 0) predict(snap);
    if (!options_.observers.empty() && snap.step % progress_steps_ == 0) {
      const LoopProgress p{snap.time_s,          end_s_,
                           snap.vehicles.size(), running_.count(),
                           scorer_.pending(),    running_.summary().min_fde6};
      for (LoopObserver* o : options_.observers) o->on_progress(p);
    }
  }

  void finish() {
    scorer_.finish();
    result_.metrics = scorer_.metrics();
    result_.driven_steps = driver_.counts().placed_steps;
    result_.drive_refused = driver_.counts().refused;
    result_.drive_handed_back = driver_.counts().handed_back;
    result_.drive_lane_changes = driver_.counts().lane_changes;
    result_.drive_off_route = driver_.counts().off_route;
    result_.drive_overlaps = driver_.counts().overlaps;
    result_.drive_overlapping_vehicles = driver_.counts().overlapping_vehicles;
    result_.never_driven = driver_.never_driven();
    result_.driven = driver_.selected();
    result_.drive_mode = options_.drive.mode;
    result_.drive_realism = driver_.realism();
    result_.driven_spans = driver_.driven_spans();
  }

  // Places the driven vehicles for the coming step along their latest plans.
  void drive(Session& session) { driver_.drive(session); }

 private:
  void predict(const SceneSnapshot& snap) {
    auto t = Clock::now();
    targets_.clear();
    for (const auto& v : snap.vehicles) {
      if (history_.of(v.id).size() >= min_points_) targets_.push_back(v.id);
    }
    if (targets_.empty()) return;
    auto forecasts = forecast_(snap, history_, targets_);
    if (forecasts.size() != targets_.size()) {
      throw Error("predictor returned " + std::to_string(forecasts.size()) + " forecasts for " +
                  std::to_string(targets_.size()) + " targets");
    }
    result_.predict_s += seconds_since(t);
    if (!driver_.empty()) {
      for (auto& f : forecasts) f.driven = driver_.drives(f.vehicle_id);
    }
    driver_.on_forecasts(forecasts, snap, history_);
    for (LoopObserver* o : options_.observers) o->on_forecasts(forecasts, snap, history_);
    t = Clock::now();
    // Targets and vehicles share the snapshot's order, so one forward walk pairs them.
    std::size_t vi = 0;
    for (std::size_t i = 0; i < targets_.size(); ++i) {
      while (snap.vehicles[vi].id != targets_[i]) ++vi;
      if (!driver_.empty() && driver_.drives(targets_[i])) {
        scorer_.not_graded(Unscorable::kDriven);  // it would be graded against itself
        continue;
      }
      scorer_.submit(std::move(forecasts[i]), snap.vehicles[vi],
                     history_bin(history_.of(targets_[i]).size(), history_.capacity(), dt_));
    }
    result_.forecasts += targets_.size();
    result_.score_s += seconds_since(t);
  }

  const ForecastFn& forecast_;
  const LoopOptions& options_;
  double dt_;
  double end_s_;
  LoopResult& result_;
  Scorer scorer_;
  History history_;
  MetricAccumulator running_;
  std::vector<std::string> targets_;
  DriveController driver_;
  std::int64_t steps_per_tick_ = 1, progress_steps_ = 1;
  std::size_t min_points_ = 1, consumed_ = 0;
  double last_time_s_ = 0.0;
};

// Bounded hand-over of snapshots from the stepping thread to the worker. Slots are reused,
// so each state is written over an old one in place. Waking a thread costs a system call
// (tens of microseconds on a VM, against ~0.5 ms per SUMO step), so the worker is woken
// once `batch` snapshots are ready, and either side is only notified while it waits.
class SnapshotPipe {
 public:
  explicit SnapshotPipe(std::size_t depth)
      : slots_(std::max<std::size_t>(depth, 2)),
        batch_(std::min<std::size_t>(8, slots_.size() / 2)) {
    for (auto& s : slots_) free_.push_back(&s);
  }

  // Stepping thread: a free slot, waiting while all are in flight; nullptr once the
  // worker has failed.
  SceneSnapshot* acquire() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (free_.empty() && !failed_) {
      stepper_waits_ = true;
      freed_.wait(lock, [&] { return !free_.empty() || failed_; });
      stepper_waits_ = false;
    }
    if (failed_) return nullptr;
    SceneSnapshot* s = free_.front();
    free_.pop_front();
    return s;
  }
  void push(SceneSnapshot* s) {
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(s);
      wake = worker_waits_ && ready_.size() >= batch_;
    }
    if (wake) filled_.notify_one();
  }
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    filled_.notify_one();
  }

  // Worker: the next snapshot in order, nullptr when closed and drained.
  SceneSnapshot* pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (ready_.empty() && !closed_) {
      // depth >= 2 * batch: when the stepper waits for a slot, at least `batch` are ready.
      worker_waits_ = true;
      filled_.wait(lock, [&] { return ready_.size() >= batch_ || closed_; });
      worker_waits_ = false;
    }
    if (ready_.empty()) return nullptr;
    SceneSnapshot* s = ready_.front();
    ready_.pop_front();
    return s;
  }
  void release(SceneSnapshot* s) {
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_.push_back(s);
      wake = stepper_waits_;
    }
    if (wake) freed_.notify_one();
  }
  void fail(std::exception_ptr e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      failed_ = true;
      error_ = std::move(e);
    }
    freed_.notify_all();
  }
  std::exception_ptr error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
  }

 private:
  std::vector<SceneSnapshot> slots_;
  std::size_t batch_;
  std::deque<SceneSnapshot*> free_, ready_;
  std::mutex mutex_;
  std::condition_variable filled_, freed_;
  bool closed_ = false, failed_ = false, stepper_waits_ = false, worker_waits_ = false;
  std::exception_ptr error_;
};

}  // namespace

LoopResult run_closed_loop(Session& session, const ForecastFn& forecast,
                           const LoopOptions& options) {
  if (options.predict_every_s <= 0.0) throw InputError("--predict-every must be > 0");
  const double dt = session.options().step_length_s;
  if (std::lround(options.predict_every_s / dt) < 1) {
    throw InputError("--predict-every is shorter than one step");
  }

  LoopResult result;
  // Driving needs a tick's forecasts before SUMO's next step: no worker a few steps behind.
  const bool pipelined = options.pipelined && options.drive.empty();
  result.pipelined = pipelined;
  const auto start = Clock::now();
  const double cpu0 = process_cpu_s();
  Consumer consumer(forecast, options, dt, session.end_s(), result);
  const std::int64_t steps_per_tick = consumer.steps_per_tick();

  // Lane positions are only read for the steps that get forecasts.
  const auto next_is_tick = [&] {
    return forecast && (session.step_index() + 1) % steps_per_tick == 0;
  };
  const auto stop_requested = [&] {
    return options.stop != nullptr && options.stop->load(std::memory_order_relaxed) != 0;
  };
  const auto count = [&](const SceneSnapshot& snap, Clock::time_point t) {
    result.step_s += seconds_since(t);
    ++result.steps;
    result.max_vehicles = std::max(result.max_vehicles, snap.vehicles.size());
  };

  // The step hooks act on the newest state before the consumer sees it, in both modes, so
  // an observer asking what has fired by a snapshot's time (the snapshot taker's event
  // pictures) gets the same answer whatever the threads' timing.
  if (!pipelined) {
    const SceneSnapshot* pending = nullptr;  // stepped, its hooks not run yet
    while (!session.finished() && !stop_requested()) {
      for (StepHook* h : options.step_hooks) h->before_step(session);
      if (pending != nullptr) consumer.consume(*pending);
      if (!options.drive.empty()) consumer.drive(session);
      const auto t = Clock::now();
      pending = &session.step(next_is_tick());
      count(*pending, t);
    }
    if (pending != nullptr) consumer.consume(*pending);
  } else {
    // SUMO writes each state straight into a free slot of the pipe: nothing is copied.
    SnapshotPipe pipe(options.pipeline_depth);
    std::thread worker([&] {
      try {
        while (SceneSnapshot* s = pipe.pop()) {
          if (stop_requested()) {  // grade nothing more; the stepper stops as well
            pipe.release(s);
            continue;
          }
          consumer.consume(*s);
          pipe.release(s);
        }
      } catch (...) {
        pipe.fail(std::current_exception());
      }
    });
    SceneSnapshot* pending = nullptr;  // stepped, its hooks not run yet
    const auto hand_over = [&] {
      if (pending == nullptr) return;
      const auto t = Clock::now();
      pipe.push(std::exchange(pending, nullptr));
      result.handoff_s += seconds_since(t);
    };
    try {
      while (!session.finished() && !stop_requested()) {
        for (StepHook* h : options.step_hooks) h->before_step(session);
        hand_over();
        auto t = Clock::now();
        SceneSnapshot* slot = pipe.acquire();
        result.stall_s += seconds_since(t);
        if (slot == nullptr) break;  // the worker failed: its error is rethrown below
        t = Clock::now();
        session.step_into(*slot, next_is_tick());
        count(*slot, t);
        pending = slot;
      }
      hand_over();
    } catch (...) {
      pipe.close();
      worker.join();
      throw;
    }
    pipe.close();
    worker.join();
    if (auto e = pipe.error()) std::rethrow_exception(e);
  }
  consumer.finish();
  // A stop that came after the last step changed nothing: the run is complete.
  const std::size_t stepped = result.steps;
  result.stopped = stop_requested() && (!session.finished() || consumer.consumed() < stepped);
  // Stopped, the worker may have left a few stepped snapshots unseen: report what was graded.
  result.steps = consumer.consumed();
  result.sim_time_s = result.stopped ? consumer.last_time_s() : session.time_s();
  result.read_s = session.read_s();
  result.wall_s = seconds_since(start);
  result.cpu_s = process_cpu_s() - cpu0;
  return result;
}

namespace {

nlohmann::json to_json(const MotionSummary& m) {
  const auto share = [&](std::size_t n) {
    return m.steps > 0 ? nlohmann::json(m.share(n)) : nlohmann::json();
  };
  return {
      {"steps", m.steps},
      {"km", m.km},
      {"collisions", m.collisions},
      {"collisions_per_km", m.km > 0.0 ? nlohmann::json(m.collisions_per_km()) : nlohmann::json()},
      {"accel_share", share(m.accel_over)},
      {"hard_brake_share", share(m.decel_over)},
      {"jerk_share", share(m.jerk_over)},
      {"yaw_rate_share", share(m.yaw_over)},
      {"low_ttc_share", share(m.low_ttc)},
      {"standstill_share", share(m.standstill)},
      {"off_road_share", share(m.off_road)}};
}

nlohmann::json or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json loop_fields(const LoopResult& r);

}  // namespace

nlohmann::json to_json(const LoopResult& r) {
  nlohmann::json j = loop_fields(r);
  if (!r.driven.empty()) {
    j["drive_realism"] = {{"driven", to_json(r.drive_realism.driven)},
                          {"sumo", to_json(r.drive_realism.sumo)},
                          {"accel_limit_mps2", r.drive_realism.accel_limit_mps2},
                          {"hard_brake_mps2", kHardBrakeMps2},
                          {"jerk_limit_mps3", kJerkLimitMps3},
                          {"yaw_rate_limit_radps", kYawRateLimitRadps},
                          {"low_ttc_s", kLowTtcS},
                          {"off_road_checked", r.drive_realism.off_road_checked}};
    const auto& u = r.drive_realism.undriven;
    const MotionSummary& d = r.drive_realism.driven;
    j["drive_realism"]["undriven"] = u ? to_json(*u) : nlohmann::json();
    if (u) {
      const UndrivenComparison c = compare_to_undriven(d, *u);
      j["drive_realism"]["against_undriven"] = {{"progress_ratio", or_null(c.progress_ratio)},
                                                {"speed_w1_mps", or_null(c.speed_w1_mps)},
                                                {"accel_w1_mps2", or_null(c.accel_w1_mps2)}};
    }
  }
  return j;
}

namespace {

nlohmann::json loop_fields(const LoopResult& r) {
  return {{"steps", r.steps},
          {"simulated_s", r.sim_time_s},
          {"forecasts", r.forecasts},
          {"max_vehicles", r.max_vehicles},
          {"timing_s",
           {{"sumo_step", r.step_s},
            {"read_states", r.read_s},
            {"history", r.history_s},
            {"predict", r.predict_s},
            {"score", r.score_s},
            {"handoff", r.handoff_s},
            {"stall", r.stall_s},
            {"cpu", r.cpu_s}}},
          {"pipelined", r.pipelined},
          {"driven_steps", r.driven_steps},
          {"drive_refused", r.drive_refused},
          {"drive_handed_back", r.drive_handed_back},
          {"drive_mode", to_string(r.drive_mode)},
          {"drive_lane_changes", r.drive_lane_changes},
          {"drive_off_route", r.drive_off_route},
          {"driven_vehicles", r.driven.size()},
          {"drive_overlaps", r.drive_overlaps},
          {"drive_overlapping_vehicles", r.drive_overlapping_vehicles},
          {"collided_vehicles", r.collided_vehicles}};
}

}  // namespace

OverheadReport measure_overhead(SessionOptions so, const ForecastFn& forecast,
                                const LoopOptions& options, int reps,
                                const std::function<void(int, const OverheadReport&)>& on_rep,
                                const LoopOptions* baseline) {
  if (reps < 1) throw InputError("--reps must be at least 1");
  OverheadReport report;
  report.bare_s = report.full_s = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    if (baseline != nullptr) {
      so.observe = true;
      Session session(so);
      const LoopResult base = run_closed_loop(session, forecast, *baseline);
      if (base.wall_s < report.bare_s) {
        report.bare_s = base.wall_s;
        report.bare_cpu_s = base.cpu_s;
      }
    } else {
      so.observe = false;
      Session session(so);
      const auto t0 = Clock::now();
      const double cpu0 = process_cpu_s();
      while (!session.finished()) session.step();
      const double wall = seconds_since(t0);
      if (wall < report.bare_s) {
        report.bare_s = wall;
        report.bare_cpu_s = process_cpu_s() - cpu0;
      }
    }
    {
      so.observe = true;
      Session session(so);
      report.full = run_closed_loop(session, forecast, options);
      if (report.full.wall_s < report.full_s) {
        report.full_s = report.full.wall_s;
        report.full_cpu_s = report.full.cpu_s;
      }
    }
    report.reps = r + 1;
    report.ratio = report.full_s / report.bare_s;
    report.cpu_ratio = report.bare_cpu_s > 0.0 ? report.full_cpu_s / report.bare_cpu_s : 0.0;
    if (on_rep) on_rep(r + 1, report);
  }
  return report;
}

}  // namespace lgt::sim
