// What the closed loop tells the objects that watch it (the run folder's CSV recorder, the
// progress line, the snapshot taker, a test's probe): one interface instead of callbacks.
#pragma once

#include <cstddef>
#include <vector>

#include "lgt/sim/forecast.h"
#include "lgt/sim/scorer.h"
#include "lgt/sim/snapshot.h"

namespace lgt::sim {

struct LoopProgress {
  double time_s = 0.0, end_s = 0.0;  // end_s <= 0: the scenario's end is not known
  std::size_t vehicles = 0, graded = 0, pending = 0;
  double running_min_fde6 = 0.0;
};

// Every method has an empty default. The loop calls its observers in the order they were
// given, one call at a time, on the thread that consumes snapshots (the worker thread of a
// pipelined loop, the caller's otherwise), in the order of simulated time:
//   on_step      after each SUMO step, with the new state;
//   on_graded    for each forecast whose horizon has elapsed (after on_step of that step);
//   on_forecasts on each prediction tick, with the forecasts and the states they were
//                made from (before they are graded or drive anyone);
//   on_progress  every LoopOptions::progress_every_s simulated seconds.
// The references are valid only during the call. An exception thrown here ends the run
// and reaches run_closed_loop's caller.
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  virtual void on_step(const SceneSnapshot& /*snapshot*/) {}
  virtual void on_graded(const GradedForecast& /*graded*/) {}
  virtual void on_forecasts(const std::vector<Forecast>& /*forecasts*/,
                            const SceneSnapshot& /*snapshot*/, const History& /*history*/) {}
  virtual void on_progress(const LoopProgress& /*progress*/) {}
};

}  // namespace lgt::sim
