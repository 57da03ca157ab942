// A forecast as data: what predictors produce and the scorer grades.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace lgt::sim {

inline constexpr int kHorizonSteps = 60;  // 6 s at 10 Hz
inline constexpr double kForecastStepS = 0.1;

// One forecast for one vehicle: K trajectories of kHorizonSteps points (world frame, box
// centre, points at t0 + 0.1 s ... t0 + 6.0 s) with probabilities that sum to 1.
struct Forecast {
  std::string vehicle_id;
  double time_s = 0.0;  // t0, the time of the last observed state
  std::vector<std::vector<Eigen::Vector2d>> modes;
  std::vector<double> probabilities;
  // Set by the closed loop: this vehicle is driven along the forecast (lgt run --drive*)
  // and the forecast is not graded. Predictors leave it false.
  bool driven = false;
};

}  // namespace lgt::sim
