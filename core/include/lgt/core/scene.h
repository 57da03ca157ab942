// What lgt sees of the traffic at one step, as plain values: the vehicles, the signals and
// a vehicle's past states. sim fills them from libsumo, render draws them and reads them
// back from a run folder; neither needs the other for it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lgt::core {

// Agent classes, collapsed from SUMO's vehicle classes (vClass).
enum class AgentClass : std::uint8_t { kCar, kBus, kTruck, kMotorcycle, kBicycle, kOther };
inline constexpr int kNumAgentClasses = 6;
// "car", "bus", "truck", "motorcycle", "bicycle", "other" (the class column of the run
// folder's CSV files).
const char* to_string(AgentClass c);
// The inverse of to_string: false (and *out untouched) for any other name.
bool agent_class_from_string(std::string_view name, AgentClass* out);
// SUMO's vClass ("passenger", "coach", "delivery", ...) -> its class.
AgentClass agent_class_from_sumo(const std::string& vclass);

struct VehicleState {
  std::string id;
  AgentClass cls = AgentClass::kCar;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();      // box centre (SUMO gives the front)
  double heading_rad = 0.0;                                // math convention: 0 = +x, CCW
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();  // world frame
  double speed_mps = 0.0;
  double length_m = 5.0;
  double width_m = 1.8;
  std::string lane_id;  // SUMO lane (may be an internal ":..." lane)
  // Front bumper position along the lane. Session reads it only when asked (it costs a
  // libsumo lookup per vehicle): NaN in snapshots taken without lane positions.
  double lane_pos_m = 0.0;
  int lane_index = 0;
  std::string road_id;
  // The turn signals SUMO shows at this step: kRightBlinker | kLeftBlinker (libsumo's
  // getSignals bits 0 and 1; both for hazard lights). 0 in states read back from files.
  std::uint8_t blinkers = 0;
};
inline constexpr std::uint8_t kRightBlinker = 1, kLeftBlinker = 2;

struct SceneSnapshot {
  std::int64_t step = 0;  // step index since load
  double time_s = 0.0;
  std::vector<VehicleState> vehicles;
  // What SUMO reported since the previous step (ids).
  std::vector<std::string> arrived, teleported, collided;
  // Traffic lights: one entry per signalised link. `signal_lanes` (fixed for a session,
  // shared between snapshots) names the lane each link's signal belongs to: the junction's
  // internal lane the link enters, or the approach lane in networks without internal
  // lanes. `signal_states` holds SUMO's state letter of each link at this step (G/g green,
  // y amber, r red, u red-amber, s green arrow after a stop, o/O off), same order.
  std::shared_ptr<const std::vector<std::string>> signal_lanes;
  std::string signal_states;
};

// How a signal state letter reads to a driver approaching it.
enum class SignalAspect : std::uint8_t { kNone, kGreen, kAmber, kRed };
inline SignalAspect signal_aspect(char sumo_state) {
  switch (sumo_state) {
    case 'G':
    case 'g':
    case 's':
      return SignalAspect::kGreen;
    case 'y':
    case 'Y':
      return SignalAspect::kAmber;
    case 'r':
    case 'u':
      return SignalAspect::kRed;
    default:
      return SignalAspect::kNone;  // o, O (off) and anything unknown
  }
}

// One past state of a vehicle, sampled each simulation step (plain values: the history is
// written for every vehicle at every step, so it holds no strings).
struct HistoryPoint {
  double time_s = 0.0;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
};

}  // namespace lgt::core
