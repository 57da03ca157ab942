#include "lgt/sim/snapshot.h"

#include <algorithm>

namespace lgt::sim {

void History::push(const SceneSnapshot& snapshot) {
  // One hash lookup per vehicle: buffers not touched at this step belong to vehicles that
  // are gone and are dropped after the pass.
  for (const auto& v : snapshot.vehicles) {
    auto& buf = buffers_[v.id];
    if (buf.points.empty()) buf.points.reserve(2 * capacity_);
    buf.last_step = snapshot.step;
    if (buf.points.size() == 2 * capacity_) {
      // Full: keep the newest capacity - 1 points at the front, then append.
      std::copy(buf.points.end() - static_cast<std::ptrdiff_t>(capacity_ - 1), buf.points.end(),
                buf.points.begin());
      buf.points.resize(capacity_ - 1);
      buf.first = 0;
    }
    buf.points.push_back({snapshot.time_s, v.center_m, v.heading_rad, v.velocity_mps});
    if (buf.points.size() - buf.first > capacity_) ++buf.first;
  }
  // A teleport is a jump, not motion: restart the history of that vehicle.
  for (const auto& id : snapshot.teleported) {
    auto it = buffers_.find(id);
    if (it != buffers_.end()) {
      it->second.points.clear();
      it->second.first = 0;
    }
  }
  if (buffers_.size() == snapshot.vehicles.size()) return;
  for (auto it = buffers_.begin(); it != buffers_.end();) {
    if (it->second.last_step != snapshot.step) {
      it = buffers_.erase(it);
    } else {
      ++it;
    }
  }
}

HistoryView History::of(const std::string& id) const {
  const auto it = buffers_.find(id);
  if (it == buffers_.end()) return {};
  const Buffer& b = it->second;
  return {b.points.data() + b.first, b.points.size() - b.first};
}

}  // namespace lgt::sim
