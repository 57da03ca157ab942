#include "lgt/sim/session.h"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <pugixml.hpp>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

// SUMO's messages run over several lines ("Error: ...\nQuitting (on error)."): one line,
// so that the CLI prints one error line.
std::string one_line(const std::string& text) {
  std::string out;
  bool gap = false;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      gap = !out.empty();
      continue;
    }
    if (gap) out += "; ";
    gap = false;
    out.push_back(c);
  }
  return out;
}

std::atomic<bool> g_session_alive{false};

constexpr double kPi = 3.14159265358979323846;

// SUMO's angle is navigational (0 = north, clockwise, degrees); ours is mathematical.
double heading_from_sumo_angle(double angle_deg) {
  double h = kPi / 2.0 - angle_deg * kPi / 180.0;
  while (h > kPi) h -= 2.0 * kPi;
  while (h <= -kPi) h += 2.0 * kPi;
  return h;
}

std::string fmt_double(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

// fs::exists without the exception: a name the file system cannot hold (too long, say)
// does not exist either.
bool file_exists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec);
}

std::string net_file_of_sumocfg(const std::string& sumocfg) {
  namespace fs = std::filesystem;
  if (!file_exists(sumocfg)) throw InputError(sumocfg + ": scenario file not found");
  pugi::xml_document doc;
  const auto res = doc.load_file(sumocfg.c_str());
  if (!res) {
    throw InputError(sumocfg + ": malformed XML at offset " + std::to_string(res.offset) + ": " +
                     res.description());
  }
  const auto node = doc.select_node("//input/net-file");
  if (!node) throw InputError(sumocfg + ": no <input><net-file value=...> in the configuration");
  std::string value = node.node().attribute("value").as_string();
  if (value.empty()) throw InputError(sumocfg + ": <net-file> has no value");
  fs::path p(value);
  if (p.is_relative()) p = fs::path(sumocfg).parent_path() / p;
  if (!file_exists(p)) throw InputError(sumocfg + ": net file " + p.string() + " not found");
  return p.lexically_normal().string();
}

Session::Session(const SessionOptions& options) : options_(options) {
  bool expected = false;
  if (!g_session_alive.compare_exchange_strong(expected, true)) {
    throw Error("a libsumo session is already alive in this process (libsumo holds one)");
  }
  try {
    std::vector<std::string> args;  // libsumo takes the arguments without a program name
    if (!options.sumocfg.empty()) {
      net_file_ = net_file_of_sumocfg(options.sumocfg);
      args.insert(args.end(), {"-c", options.sumocfg});
    } else {
      if (options.net_file.empty()) throw InputError("no scenario: give a .sumocfg or a net file");
      if (!file_exists(options.net_file)) {
        throw InputError(options.net_file + ": net file not found");
      }
      net_file_ = options.net_file;
      args.insert(args.end(), {"-n", options.net_file});
      std::string routes;
      for (const auto& r : options.route_files) {
        if (!file_exists(r)) throw InputError(r + ": route file not found");
        routes += (routes.empty() ? "" : ",") + r;
      }
      if (!routes.empty()) args.insert(args.end(), {"-r", routes});
    }
    if (options.step_length_s <= 0.0 || options.step_length_s > 1.0) {
      throw InputError("step length must be in (0, 1] s, got " + fmt_double(options.step_length_s));
    }
    if (options.demand_scale <= 0.0) {
      throw InputError("demand scale must be > 0, got " + fmt_double(options.demand_scale));
    }
    args.insert(args.end(),
                {"--step-length", fmt_double(options.step_length_s), "--seed",
                 std::to_string(options.seed), "--scale", fmt_double(options.demand_scale),
                 "--no-step-log", "true", "--no-warnings", "true", "--duration-log.disable", "true",
                 "--collision.action", "remove", "--xml-validation", "never"});
    if (options.end_s > 0.0) args.insert(args.end(), {"--end", fmt_double(options.end_s)});
    args.insert(args.end(), options.extra_args.begin(), options.extra_args.end());
    try {
      libsumo::Simulation::load(args);
    } catch (const std::exception& e) {
      const std::string what = options.sumocfg.empty() ? net_file_ : options.sumocfg;
      throw InputError(what + ": SUMO could not load the scenario: " + one_line(e.what()) +
                       " (SUMO's details are on stderr above)");
    }
    end_s_ = options.end_s > 0.0 ? options.end_s : libsumo::Simulation::getEndTime();
    read_signal_layout();
    read_state(snapshot_, true);
  } catch (...) {
    if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
    g_session_alive = false;
    throw;
  }
}

Session::~Session() {
  try {
    if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
  } catch (...) {
    // closing must not throw from a destructor
  }
  g_session_alive = false;
}

double Session::time_s() const { return libsumo::Simulation::getTime(); }

bool Session::finished() const {
  if (end_s_ > 0.0 && time_s() >= end_s_ - 1e-9) return true;
  return libsumo::Simulation::getMinExpectedNumber() <= 0;
}

void Session::advance() {
  try {
    libsumo::Simulation::step();
  } catch (const std::exception& e) {
    // SUMO reads routes while it runs: a bad vehicle later in a file (a departLane beyond
    // its edge's lanes, an unknown edge) stops it here, and that is bad input.
    throw InputError((options_.sumocfg.empty() ? net_file_ : options_.sumocfg) +
                     ": SUMO stopped at t=" + fmt_double(time_s()) + ": " + one_line(e.what()));
  }
  ++step_;
}

const SceneSnapshot& Session::step(bool lane_positions) {
  advance();
  if (options_.observe) {
    read_state(snapshot_, lane_positions);
  } else {
    snapshot_.time_s = libsumo::Simulation::getTime();
    snapshot_.step =
        static_cast<std::int64_t>(std::llround(snapshot_.time_s / options_.step_length_s));
  }
  return snapshot_;
}

void Session::step_into(SceneSnapshot& out, bool lane_positions) {
  if (!options_.observe) throw Error("Session::step_into needs a session that observes");
  advance();
  read_state(out, lane_positions);
}

void Session::read_state(SceneSnapshot& s, bool lane_positions) {
  using libsumo::Vehicle;
  const auto t0 = std::chrono::steady_clock::now();
  // `s` is overwritten in place (its strings and vectors keep their storage): this is the
  // loop's hot path, and every libsumo getter costs a lookup of the vehicle by id.
  s.time_s = libsumo::Simulation::getTime();
  s.step = static_cast<std::int64_t>(std::llround(s.time_s / options_.step_length_s));
  step_ = s.step;
  const auto ids = Vehicle::getIDList();
  s.vehicles.resize(ids.size());
  // Class and size do not change while a vehicle drives: they are read once and kept in a
  // table sorted by id. SUMO lists vehicles sorted by id too, so one forward walk over the
  // table finds them; should that order ever not hold, vehicles are simply read in full.
  const std::vector<StaticInfo>& known = static_info_;
  std::vector<StaticInfo>& next = next_static_info_;
  next.resize(ids.size());
  std::size_t j = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string& id = ids[i];
    VehicleState& v = s.vehicles[i];
    StaticInfo& info = next[i];
    while (j < known.size() && known[j].id < id) ++j;
    if (j < known.size() && known[j].id == id) {
      info.cls = known[j].cls;
      info.length_m = known[j].length_m;
      info.width_m = known[j].width_m;
    } else {
      info.cls = agent_class_from_sumo(Vehicle::getVehicleClass(id));
      info.length_m = Vehicle::getLength(id);
      info.width_m = Vehicle::getWidth(id);
    }
    info.id = id;
    v.id = id;
    v.cls = info.cls;
    v.length_m = info.length_m;
    v.width_m = info.width_m;
    const auto pos = Vehicle::getPosition(id);
    v.heading_rad = heading_from_sumo_angle(Vehicle::getAngle(id));
    const Eigen::Vector2d dir(std::cos(v.heading_rad), std::sin(v.heading_rad));
    // SUMO reports the middle of the front bumper; we track the box centre.
    v.center_m = Eigen::Vector2d(pos.x, pos.y) - 0.5 * v.length_m * dir;
    v.speed_mps = Vehicle::getSpeed(id);
    v.velocity_mps = v.speed_mps * dir;
    v.lane_id = Vehicle::getLaneID(id);
    v.blinkers =
        static_cast<std::uint8_t>(Vehicle::getSignals(id) & (kRightBlinker | kLeftBlinker));
    v.lane_pos_m =
        lane_positions ? Vehicle::getLanePosition(id) : std::numeric_limits<double>::quiet_NaN();
    // Lane ids are "<edge>_<index>": the road and index follow without two more lookups.
    const auto underscore = v.lane_id.rfind('_');
    if (underscore != std::string::npos) {
      v.road_id.assign(v.lane_id, 0, underscore);
      v.lane_index = std::atoi(v.lane_id.c_str() + underscore + 1);
    } else {
      v.road_id = Vehicle::getRoadID(id);
      v.lane_index = Vehicle::getLaneIndex(id);
    }
  }
  static_info_.swap(next_static_info_);
  read_signals(s);
  s.arrived = libsumo::Simulation::getArrivedIDList();
  s.teleported = libsumo::Simulation::getStartingTeleportIDList();
  s.collided = libsumo::Simulation::getCollidingVehiclesIDList();
  read_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Session::read_signal_layout() {
  auto lanes = std::make_shared<std::vector<std::string>>();
  try {
    tls_ids_ = libsumo::TrafficLight::getIDList();
    for (std::size_t t = 0; t < tls_ids_.size(); ++t) {
      const auto links = libsumo::TrafficLight::getControlledLinks(tls_ids_[t]);
      for (std::size_t i = 0; i < links.size(); ++i) {
        // One signal index can control several connections (lane to lane); each gets it.
        for (const auto& l : links[i]) {
          lanes->push_back(l.viaLane.empty() ? l.fromLane : l.viaLane);
          signal_links_.emplace_back(static_cast<int>(t), static_cast<int>(i));
        }
      }
    }
  } catch (const std::exception& e) {
    throw InputError((options_.sumocfg.empty() ? net_file_ : options_.sumocfg) +
                     ": cannot read the traffic lights: " + one_line(e.what()));
  }
  signal_lanes_ = std::move(lanes);
}

void Session::read_signals(SceneSnapshot& s) {
  s.signal_lanes = signal_lanes_;
  s.signal_states.assign(signal_links_.size(), 'O');
  if (signal_links_.empty()) return;
  std::vector<std::string>& states = tls_states_;  // kept: read at every step
  states.resize(tls_ids_.size());
  for (std::size_t t = 0; t < tls_ids_.size(); ++t) {
    states[t] = libsumo::TrafficLight::getRedYellowGreenState(tls_ids_[t]);
  }
  for (std::size_t k = 0; k < signal_links_.size(); ++k) {
    const auto& [t, i] = signal_links_[k];
    const std::string& st = states[static_cast<std::size_t>(t)];
    if (static_cast<std::size_t>(i) < st.size()) {
      s.signal_states[k] = st[static_cast<std::size_t>(i)];
    }
  }
}

double Session::distance_to_route_end(const std::string& vehicle_id) const {
  try {
    const int index = libsumo::Vehicle::getRouteIndex(vehicle_id);
    const auto route = libsumo::Vehicle::getRoute(vehicle_id);
    if (index < 0 || static_cast<std::size_t>(index) + 1 < route.size()) {
      return std::numeric_limits<double>::infinity();
    }
    const std::string lane = libsumo::Vehicle::getLaneID(vehicle_id);
    return libsumo::Lane::getLength(lane) - libsumo::Vehicle::getLanePosition(vehicle_id);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();  // unknown vehicle: place() reports it
  }
}

bool Session::place(const std::string& vehicle_id, const Eigen::Vector2d& center_m,
                    double heading_rad, double length_m) {
  // SUMO positions a vehicle by the middle of its front bumper.
  const Eigen::Vector2d front =
      center_m + 0.5 * length_m * Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad));
  try {
    // No angle of ours: the vehicle takes the direction of the lane it is mapped onto, so
    // a wobbly forecast cannot turn it sideways (or around) on a straight road.
    libsumo::Vehicle::moveToXY(vehicle_id, "", -1, front.x(), front.y(),
                               libsumo::INVALID_DOUBLE_VALUE, 1);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool Session::set_speed(const std::string& vehicle_id, double speed_mps) {
  try {
    libsumo::Vehicle::setSpeed(vehicle_id, speed_mps < 0.0 ? -1.0 : speed_mps);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool Session::change_lane(const std::string& vehicle_id, int lane_index, double duration_s) {
  try {
    libsumo::Vehicle::changeLane(vehicle_id, lane_index, duration_s);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Session::RoadPosition Session::road_position(const std::string& vehicle_id,
                                             const Eigen::Vector2d& p) const {
  try {
    const std::string vclass = libsumo::Vehicle::getVehicleClass(vehicle_id);
    const libsumo::TraCIRoadPosition r =
        libsumo::Simulation::convertRoad(p.x(), p.y(), false, vclass);
    return {r.edgeID, r.laneIndex};
  } catch (const std::exception&) {
    return {};
  }
}

std::vector<std::string> Session::route_ahead(const std::string& vehicle_id) const {
  try {
    const int index = libsumo::Vehicle::getRouteIndex(vehicle_id);
    const auto route = libsumo::Vehicle::getRoute(vehicle_id);
    if (index < 0 || static_cast<std::size_t>(index) >= route.size()) return {};
    return {route.begin() + index, route.end()};
  } catch (const std::exception&) {
    return {};
  }
}

// ---- scripted events ------------------------------------------------------------------

namespace {
// libsumo's errors on objects the events file named, as one line of bad input.
template <typename F>
auto sumo_call(const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw InputError(what + ": " + e.what());
  }
}
bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}
}  // namespace

std::optional<Session::VehicleNow> Session::vehicle_now(const std::string& vehicle_id) const {
  try {
    const auto p = libsumo::Vehicle::getPosition(vehicle_id);
    return VehicleNow{{p.x, p.y},
                      libsumo::Vehicle::getSpeed(vehicle_id),
                      libsumo::Vehicle::getRoadID(vehicle_id)};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool Session::slow_down(const std::string& vehicle_id, double speed_mps, double duration_s) {
  try {
    libsumo::Vehicle::slowDown(vehicle_id, speed_mps, duration_s);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool Session::has_lane(const std::string& id) const {
  return contains(libsumo::Lane::getIDList(), id);
}
bool Session::has_edge(const std::string& id) const {
  return id.empty() || id[0] == ':' ? false : contains(libsumo::Edge::getIDList(), id);
}
bool Session::has_signal(const std::string& id) const {
  return contains(libsumo::TrafficLight::getIDList(), id);
}

std::vector<std::string> Session::edge_lanes(const std::string& edge_id) const {
  const int n = sumo_call("edge " + edge_id, [&] { return libsumo::Edge::getLaneNumber(edge_id); });
  std::vector<std::string> lanes;
  for (int i = 0; i < n; ++i) lanes.push_back(edge_id + "_" + std::to_string(i));
  return lanes;
}

Eigen::Vector2d Session::lane_midpoint(const std::string& lane_id) const {
  const auto shape =
      sumo_call("lane " + lane_id, [&] { return libsumo::Lane::getShape(lane_id).value; });
  if (shape.empty()) throw InputError("lane " + lane_id + ": no shape");
  double total = 0.0;
  for (std::size_t i = 1; i < shape.size(); ++i) {
    total += std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
  }
  double left = total / 2.0;
  for (std::size_t i = 1; i < shape.size(); ++i) {
    const double len = std::hypot(shape[i].x - shape[i - 1].x, shape[i].y - shape[i - 1].y);
    if (len >= left && len > 0.0) {
      const double f = left / len;
      return {shape[i - 1].x + f * (shape[i].x - shape[i - 1].x),
              shape[i - 1].y + f * (shape[i].y - shape[i - 1].y)};
    }
    left -= len;
  }
  return {shape.back().x, shape.back().y};
}

std::vector<std::string> Session::lane_allowed(const std::string& lane_id) const {
  return sumo_call("lane " + lane_id, [&] { return libsumo::Lane::getAllowed(lane_id); });
}

void Session::close_lane(const std::string& lane_id) {
  sumo_call("lane " + lane_id, [&] { libsumo::Lane::setDisallowed(lane_id, {"all"}); });
}

void Session::reopen_lane(const std::string& lane_id, const std::vector<std::string>& allowed) {
  sumo_call("lane " + lane_id, [&] { libsumo::Lane::setAllowed(lane_id, allowed); });
}

double Session::lane_max_speed(const std::string& lane_id) const {
  return sumo_call("lane " + lane_id, [&] { return libsumo::Lane::getMaxSpeed(lane_id); });
}

void Session::set_lane_max_speed(const std::string& lane_id, double speed_mps) {
  sumo_call("lane " + lane_id, [&] { libsumo::Lane::setMaxSpeed(lane_id, speed_mps); });
}

std::string Session::signal_program(const std::string& tls_id) const {
  return sumo_call("traffic light " + tls_id,
                   [&] { return libsumo::TrafficLight::getProgram(tls_id); });
}

int Session::signal_phases(const std::string& tls_id) const {
  return sumo_call("traffic light " + tls_id, [&] {
    const std::string program = libsumo::TrafficLight::getProgram(tls_id);
    for (const auto& logic : libsumo::TrafficLight::getAllProgramLogics(tls_id)) {
      if (logic.programID == program) return static_cast<int>(logic.phases.size());
    }
    return 0;
  });
}

bool Session::has_signal_program(const std::string& tls_id, const std::string& program) const {
  return sumo_call("traffic light " + tls_id, [&] {
    for (const auto& logic : libsumo::TrafficLight::getAllProgramLogics(tls_id)) {
      if (logic.programID == program) return true;
    }
    return program == "off";  // SUMO's built-in: every light off
  });
}

void Session::set_signal_phase(const std::string& tls_id, int phase) {
  sumo_call("traffic light " + tls_id, [&] { libsumo::TrafficLight::setPhase(tls_id, phase); });
}

void Session::set_signal_program(const std::string& tls_id, const std::string& program) {
  sumo_call("traffic light " + tls_id, [&] { libsumo::TrafficLight::setProgram(tls_id, program); });
}

Eigen::Vector2d Session::signal_place(const std::string& tls_id) const {
  const auto lanes = sumo_call("traffic light " + tls_id,
                               [&] { return libsumo::TrafficLight::getControlledLanes(tls_id); });
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (const auto& lane : lanes) {
    const auto shape = libsumo::Lane::getShape(lane).value;
    if (shape.empty()) continue;
    sum += Eigen::Vector2d(shape.back().x, shape.back().y);
    ++n;
  }
  if (n == 0) throw InputError("traffic light " + tls_id + ": controls no lane");
  return sum / n;
}

double Session::demand_scale() const { return libsumo::Simulation::getScale(); }

void Session::set_demand_scale(double scale) {
  sumo_call("demand scale", [&] { libsumo::Simulation::setScale(scale); });
}

}  // namespace lgt::sim
