// A forecast and its grade as plain values: what predictors produce, the scorer grades,
// graded.csv holds and the renderer shows.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace lgt::core {

inline constexpr int kHorizonSteps = 60;  // 6 s at 10 Hz
inline constexpr double kForecastStepS = 0.1;
inline constexpr double kMissThresholdM = 2.0;  // a miss is minFDE strictly above 2 m
inline constexpr int kHorizonSeconds = 6;       // error vs horizon at 1, 2, ..., 6 s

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

// The grade of one forecast against its truth (AV2 definitions: sim/metrics.h; the
// columns of graded.csv).
struct ForecastScore {
  double min_ade6 = 0.0, min_fde6 = 0.0, brier_min_fde6 = 0.0;
  bool miss6 = false;
  double min_ade1 = 0.0, min_fde1 = 0.0;
  bool miss1 = false;
  double p_best = 0.0;  // renormalised probability of the min-FDE mode among the top 6
  int best_mode = -1;   // index (into the input modes) of the min-FDE mode
  // Error against the horizon: the displacement of the min-FDE6 mode (fde6_at) and of the
  // most probable mode (fde1_at) at 1, 2, ..., 6 s, and their mean displacement up to
  // then (ade6_at, ade1_at). NaN past the end of a shorter truth.
  std::array<float, kHorizonSeconds> ade6_at{}, fde6_at{}, ade1_at{}, fde1_at{};
};

}  // namespace lgt::core
