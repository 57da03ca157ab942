// The predictor contract: snapshot + history + lane graph -> K futures per vehicle.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "lgt/maps/lane_graph.h"
#include "lgt/sim/forecast.h"
#include "lgt/sim/snapshot.h"

namespace lgt::predictor {

inline constexpr int kHorizonSteps = sim::kHorizonSteps;  // 6 s at 10 Hz
inline constexpr double kStepS = sim::kForecastStepS;
inline constexpr int kModes = 6;

// K trajectories of kHorizonSteps world-frame points plus probabilities (see forecast.h).
using Forecast = sim::Forecast;

struct PredictionRequest {
  const sim::SceneSnapshot* snapshot = nullptr;
  const sim::History* history = nullptr;
  const maps::LaneGraph* graph = nullptr;
  std::vector<std::string> targets;  // vehicle ids to forecast (all present in snapshot)
};

class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual std::string name() const = 0;
  // One forecast per target, in target order. Batched: one call per prediction tick.
  virtual std::vector<Forecast> predict(const PredictionRequest& request) = 0;
};

// Physics baseline: every mode is the current velocity held for 6 s (K = 1, p = 1).
std::unique_ptr<Predictor> make_constant_velocity();
// Lane-graph baseline: follows reachable successor paths from the vehicle's lane at the
// current speed, slowing for lanes with lower speed limits ahead (junction turns) and for
// bends, along the centerlines with their corners cut; one mode per distinct branch (up to
// kModes), probabilities from branch counts; falls back to constant velocity off the graph.
std::unique_ptr<Predictor> make_lane_following();

}  // namespace lgt::predictor
