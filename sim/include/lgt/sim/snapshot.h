// A vehicle's recent states (History), over the plain scene values of core/scene.h.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "lgt/core/scene.h"

namespace lgt::sim {

// The plain values live in lgt::core (core/scene.h); sim names them as its own.
using core::agent_class_from_string;
using core::agent_class_from_sumo;
using core::AgentClass;
using core::HistoryPoint;
using core::kLeftBlinker;
using core::kNumAgentClasses;
using core::kRightBlinker;
using core::SceneSnapshot;
using core::signal_aspect;
using core::SignalAspect;
using core::to_string;
using core::VehicleState;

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
