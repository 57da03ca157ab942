// What the closed-loop driver sees of SUMO at one step, as plain values (no libsumo here).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

namespace lgt::sim {

// Agent classes, collapsed from SUMO's vehicle classes (vClass).
enum class AgentClass : std::uint8_t { kCar, kBus, kTruck, kMotorcycle, kBicycle, kOther };
inline constexpr int kNumAgentClasses = 6;
const char* to_string(AgentClass c);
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
  std::string lane_id;      // SUMO lane (may be an internal ":..." lane)
  double lane_pos_m = 0.0;  // front bumper position along the lane
  int lane_index = 0;
  std::string road_id;
};

struct SceneSnapshot {
  std::int64_t step = 0;  // step index since load
  double time_s = 0.0;
  std::vector<VehicleState> vehicles;
  // What SUMO reported since the previous step (ids).
  std::vector<std::string> arrived, teleported, collided;
};

// One past state of a vehicle, sampled each simulation step.
struct HistoryPoint {
  double time_s = 0.0;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  std::string lane_id;
  int lane_index = 0;
  std::string road_id;
};

// Per-vehicle ring buffers of recent states; capacity in steps (default 5 s at 10 Hz).
class History {
 public:
  explicit History(std::size_t capacity = 50) : capacity_(capacity) {}
  // Appends the snapshot's states; drops vehicles that are no longer present.
  void push(const SceneSnapshot& snapshot);
  // Oldest first; empty if unknown.
  const std::deque<HistoryPoint>& of(const std::string& id) const;
  std::size_t capacity() const { return capacity_; }
  void clear() { buffers_.clear(); }

 private:
  struct Buffer {
    std::deque<HistoryPoint> points;
    std::int64_t last_step = -1;
  };
  std::size_t capacity_;
  std::unordered_map<std::string, Buffer> buffers_;
};

}  // namespace lgt::sim
