// What the closed-loop driver sees of SUMO at one step, as plain values (no libsumo here).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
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
  std::string lane_id;  // SUMO lane (may be an internal ":..." lane)
  // Front bumper position along the lane. Session reads it only when asked (it costs a
  // libsumo lookup per vehicle): NaN in snapshots taken without lane positions.
  double lane_pos_m = 0.0;
  int lane_index = 0;
  std::string road_id;
};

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

// How a signal state letter reads to a driver approaching it (inline: the renderer uses
// it and links no sim code).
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

// A vehicle's recent states, oldest first: a view into History, valid until the next push.
class HistoryView {
 public:
  HistoryView() = default;
  HistoryView(const HistoryPoint* data, std::size_t size) : data_(data), size_(size) {}
  const HistoryPoint* begin() const { return data_; }
  const HistoryPoint* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const HistoryPoint& operator[](std::size_t i) const { return data_[i]; }
  const HistoryPoint& front() const { return data_[0]; }
  const HistoryPoint& back() const { return data_[size_ - 1]; }

 private:
  const HistoryPoint* data_ = nullptr;
  std::size_t size_ = 0;
};

// Per-vehicle buffers of recent states; capacity in steps (default 5 s at 10 Hz).
class History {
 public:
  explicit History(std::size_t capacity = 50) : capacity_(capacity < 1 ? 1 : capacity) {}
  // Appends the snapshot's states; drops vehicles that are no longer present.
  void push(const SceneSnapshot& snapshot);
  // Oldest first; empty if unknown.
  HistoryView of(const std::string& id) const;
  std::size_t capacity() const { return capacity_; }
  void clear() { buffers_.clear(); }

 private:
  // A sliding window over a vector of 2 x capacity points: appends are O(1) and the
  // window is compacted to the front once the vector is full, so the view is contiguous.
  struct Buffer {
    std::vector<HistoryPoint> points;
    std::size_t first = 0;
    std::int64_t last_step = -1;
  };
  std::size_t capacity_;
  std::unordered_map<std::string, Buffer> buffers_;
};

}  // namespace lgt::sim
