// RAII owner of the one libsumo simulation a process may hold.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lgt/sim/snapshot.h"

namespace lgt::sim {

struct SessionOptions {
  std::string sumocfg;                   // either a .sumocfg ...
  std::string net_file;                  // ... or a net plus route files
  std::vector<std::string> route_files;  //
  double step_length_s = 0.1;            // 10 Hz, the forecast resolution
  int seed = 42;
  double demand_scale = 1.0;            // SUMO's --scale
  double end_s = -1.0;                  // stop time; < 0 = the scenario's own end
  std::vector<std::string> extra_args;  // passed to SUMO verbatim
  // false: step() advances SUMO without reading vehicle states (bare-stepping baseline).
  bool observe = true;
};

class Session {
 public:
  // Loads the scenario. Throws lgt::InputError (with SUMO's message) on bad input and
  // lgt::Error if another Session is alive in this process.
  explicit Session(const SessionOptions& options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Advances one step and returns the new state. Without lane_positions, lane_pos_m is NaN
  // (one libsumo lookup less per vehicle: the closed loop asks only on forecast ticks).
  const SceneSnapshot& step(bool lane_positions = true);
  // The same, but the state goes into `out` (overwritten in place, its storage reused)
  // and snapshot() is left as it was: lets a caller hand snapshots to another thread
  // without copying them. Needs SessionOptions::observe.
  void step_into(SceneSnapshot& out, bool lane_positions = true);
  // Steps since load (the step index of the newest state, whichever way it was read).
  std::int64_t step_index() const { return step_; }
  const SceneSnapshot& snapshot() const { return snapshot_; }
  // True when the end time is reached or no vehicle is running or waiting.
  bool finished() const;
  double time_s() const;
  // The end time in simulated seconds (the option, or the scenario's own; < 0 = none).
  double end_s() const { return end_s_; }
  // The network file the scenario uses (resolved from the .sumocfg).
  const std::string& net_file() const { return net_file_; }
  const SessionOptions& options() const { return options_; }
  // Wall time spent reading vehicle states from libsumo so far (part of step()).
  double read_s() const { return read_s_; }

  // Places a vehicle for the next step with its box centre at `center_m` (`heading_rad`
  // and the length locate the front bumper SUMO positions by). libsumo moveToXY with
  // keepRoute = 1: mapped onto the nearest point of its own route and facing along that
  // lane, so the forecast sets where along the route the vehicle is and how fast it went,
  // while which way it turns stays SUMO's. Used when the predictor drives chosen
  // vehicles. Returns false when SUMO refuses (e.g. the vehicle has left).
  bool place(const std::string& vehicle_id, const Eigen::Vector2d& center_m, double heading_rad,
             double length_m);
  // Follow mode: the vehicle is asked to drive at `speed_mps` (libsumo setSpeed, which
  // holds until changed). SUMO's safe speed still caps it: it brakes for the vehicle ahead,
  // red lights and curves as its driver model would. A negative speed gives the vehicle
  // back to SUMO. Returns false when SUMO refuses (e.g. the vehicle has left).
  bool set_speed(const std::string& vehicle_id, double speed_mps);
  // Follow mode: asks for a change to lane `lane_index` of the current edge, held for
  // `duration_s` (libsumo changeLane: SUMO's lane-change model waits for a safe gap).
  bool change_lane(const std::string& vehicle_id, int lane_index, double duration_s);
  // Where a point lies on the road network for this vehicle's class: the nearest lane's
  // edge and lane index (libsumo convertRoad); edge "" when SUMO finds none.
  struct RoadPosition {
    std::string edge;
    int lane_index = -1;
  };
  RoadPosition road_position(const std::string& vehicle_id, const Eigen::Vector2d& p) const;
  // The edges still ahead of the vehicle on its route, the current one first (empty for a
  // vehicle SUMO does not know).
  std::vector<std::string> route_ahead(const std::string& vehicle_id) const;
  // ---- Scripted events (events.h) ----------------------------------------------------
  struct VehicleNow {
    Eigen::Vector2d position_m;  // front bumper
    double speed_mps = 0.0;
    std::string edge;  // SUMO's road id (an internal edge inside junctions)
  };
  // nullopt when SUMO does not know the vehicle (not departed yet, or gone).
  std::optional<VehicleNow> vehicle_now(const std::string& vehicle_id) const;
  // libsumo slowDown: to `speed_mps` over `duration_s`. False when SUMO refuses.
  bool slow_down(const std::string& vehicle_id, double speed_mps, double duration_s);
  bool has_lane(const std::string& lane_id) const;
  bool has_edge(const std::string& edge_id) const;
  bool has_signal(const std::string& tls_id) const;
  std::vector<std::string> edge_lanes(const std::string& edge_id) const;  // lane 0 first
  Eigen::Vector2d lane_midpoint(const std::string& lane_id) const;  // half-way along the shape
  // The classes allowed on a lane (libsumo getAllowed; empty = all), closing it to every
  // class, and opening it again to `allowed`.
  std::vector<std::string> lane_allowed(const std::string& lane_id) const;
  void close_lane(const std::string& lane_id);
  void reopen_lane(const std::string& lane_id, const std::vector<std::string>& allowed);
  double lane_max_speed(const std::string& lane_id) const;
  void set_lane_max_speed(const std::string& lane_id, double speed_mps);
  // Traffic lights: the running programme, its number of phases, whether a programme
  // exists, switching phase or programme, and where it is (the mean of the ends of the
  // lanes it controls). Errors are lgt::InputError with SUMO's message.
  std::string signal_program(const std::string& tls_id) const;
  int signal_phases(const std::string& tls_id) const;
  bool has_signal_program(const std::string& tls_id, const std::string& program) const;
  void set_signal_phase(const std::string& tls_id, int phase);
  void set_signal_program(const std::string& tls_id, const std::string& program);
  Eigen::Vector2d signal_place(const std::string& tls_id) const;
  // SUMO's demand scale (--scale), changeable while running (libsumo setScale).
  double demand_scale() const;
  void set_demand_scale(double scale);

  // Metres to the end of the vehicle's last route edge once it drives on that edge,
  // infinity before (a placed vehicle never passes its arrival point, so the caller hands
  // it back to SUMO near there to finish the trip).
  double distance_to_route_end(const std::string& vehicle_id) const;

 private:
  void advance();
  void read_state(SceneSnapshot& out, bool lane_positions);
  SessionOptions options_;
  std::string net_file_;
  SceneSnapshot snapshot_;
  std::int64_t step_ = 0;
  // Class and size of the vehicles of the last read, sorted by id (see read_state).
  struct StaticInfo {
    std::string id;
    AgentClass cls = AgentClass::kCar;
    double length_m = 0.0, width_m = 0.0;
  };
  std::vector<StaticInfo> static_info_, next_static_info_;
  // Traffic lights (see SceneSnapshot::signal_lanes): for each signalised link, the
  // programme it belongs to and its index in that programme's state string.
  void read_signal_layout();
  void read_signals(SceneSnapshot& out);
  std::vector<std::string> tls_ids_, tls_states_;
  std::vector<std::pair<int, int>> signal_links_;  // (index into tls_ids_, link index)
  std::shared_ptr<const std::vector<std::string>> signal_lanes_;
  double end_s_ = -1.0;
  double read_s_ = 0.0;
};

// Resolves the net file a .sumocfg names (relative to the .sumocfg). Throws InputError.
std::string net_file_of_sumocfg(const std::string& sumocfg);

}  // namespace lgt::sim
