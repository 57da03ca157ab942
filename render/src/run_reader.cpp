// Streams the results files once each, keeping only the rows of the requested forecast:
// tracks.csv holds every vehicle at every step and can reach hundreds of MB.
#include "lgt/render/run_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>

#include "lgt/maps/error.h"

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

constexpr double kTimeTolS = 0.05;
constexpr double kHistoryS = 5.0;

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = line.find(',', start);
    out.push_back(
        line.substr(start, c == std::string_view::npos ? std::string_view::npos : c - start));
    if (c == std::string_view::npos) break;
    start = c + 1;
  }
  if (!out.empty() && !out.back().empty() && out.back().back() == '\r') out.back().remove_suffix(1);
  return out;
}

double number(std::string_view s, const std::string& where) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw InputError(where + ": '" + std::string(s) + "' is not a number");
  }
  return v;
}

std::ifstream open(const fs::path& p) {
  if (!fs::exists(p)) {
    throw InputError(p.string() + ": file not found (was the run made with --save-forecasts?)");
  }
  std::ifstream in(p);
  if (!in) throw InputError(p.string() + ": cannot open");
  return in;
}

// "<scenario>@<t0>" -> t0, or NaN.
double time_of(std::string_view scenario_id) {
  const auto at = scenario_id.rfind('@');
  if (at == std::string_view::npos) return NAN;
  double t = NAN;
  std::from_chars(scenario_id.data() + at + 1, scenario_id.data() + scenario_id.size(), t);
  return t;
}

std::vector<Eigen::Vector2d> xy_columns(const std::vector<std::string_view>& cols,
                                        std::size_t first, const std::string& where) {
  if (cols.size() < first || (cols.size() - first) % 2 != 0) {
    throw InputError(where + ": odd number of coordinate columns");
  }
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = first; i + 1 < cols.size(); i += 2) {
    pts.emplace_back(number(cols[i], where), number(cols[i + 1], where));
  }
  return pts;
}

std::string list(const std::vector<std::string>& items, std::size_t max_items = 12) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) s += (i ? ", " : "") + items[i];
  if (items.size() > max_items) s += ", ... (" + std::to_string(items.size()) + " in all)";
  return s;
}

std::string fmt_time(double t) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", t);
  return b;
}

}  // namespace

sim::AgentClass agent_class_from_name(const std::string& name) {
  static const std::map<std::string, sim::AgentClass> names = {
      {"car", sim::AgentClass::kCar},         {"bus", sim::AgentClass::kBus},
      {"truck", sim::AgentClass::kTruck},     {"motorcycle", sim::AgentClass::kMotorcycle},
      {"bicycle", sim::AgentClass::kBicycle}, {"other", sim::AgentClass::kOther}};
  const auto it = names.find(name);
  return it == names.end() ? sim::AgentClass::kOther : it->second;
}

RecordedForecast load_recorded_forecast(const fs::path& run_dir, const std::string& vehicle_id,
                                        double time_s) {
  if (!fs::is_directory(run_dir)) throw InputError(run_dir.string() + ": run folder not found");
  RecordedForecast rec;
  ForecastScene& sc = rec.scene;
  sc.target_id = vehicle_id;

  // metrics.json: the net the run used.
  {
    const fs::path p = run_dir / "metrics.json";
    std::ifstream in = open(p);
    nlohmann::json j;
    try {
      in >> j;
    } catch (const nlohmann::json::exception& e) {
      throw InputError(p.string() + ": not valid JSON: " + e.what());
    }
    const auto m = j.find("manifest");
    if (m == j.end() || !m->contains("net_file") || !(*m)["net_file"].is_string()) {
      throw InputError(p.string() + ": no manifest.net_file (the map of the run)");
    }
    fs::path net = (*m)["net_file"].get<std::string>();
    if (net.is_relative()) net = run_dir / net;
    if (!fs::exists(net)) {
      throw InputError(p.string() + ": manifest.net_file " + net.string() + " not found");
    }
    rec.net_file = net;
  }

  // forecasts.csv: the modes; also which vehicles / times exist, for the error messages.
  {
    const fs::path p = run_dir / "forecasts.csv";
    std::ifstream in = open(p);
    std::string line;
    std::set<std::string> vehicles;
    std::set<double> times;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      if (n++ == 0) continue;  // header
      const std::string_view lv(line);
      const auto c1 = lv.find(','), c2 = c1 == std::string_view::npos ? c1 : lv.find(',', c1 + 1);
      if (c2 == std::string_view::npos) continue;
      const std::string_view track = lv.substr(c1 + 1, c2 - c1 - 1);
      if (track != vehicle_id) {
        if (vehicles.size() < 100000) vehicles.emplace(track);
        continue;
      }
      const double t0 = time_of(lv.substr(0, c1));
      times.insert(t0);
      if (!(std::abs(t0 - time_s) < kTimeTolS)) continue;
      const std::string where = p.string() + ":" + std::to_string(n);
      const auto cols = split(lv);
      rec.scenario_id = std::string(cols[0]);
      sc.time_s = t0;
      sc.probabilities.push_back(number(cols[2], where));
      sc.modes.push_back(xy_columns(cols, 3, where));
    }
    if (n == 0) throw InputError(p.string() + ": empty file (no header)");
    if (times.empty()) {
      throw InputError("vehicle '" + vehicle_id + "' has no forecast in " + p.string() +
                       (vehicles.empty() ? std::string("; the file holds no forecasts")
                                         : "; vehicles with forecasts: " +
                                               list(std::vector<std::string>(vehicles.begin(),
                                                                             vehicles.end()))));
    }
    if (sc.modes.empty()) {
      std::vector<std::string> ts;
      for (double t : times) ts.push_back(fmt_time(t));
      throw InputError("vehicle '" + vehicle_id + "' has no forecast at t = " + fmt_time(time_s) +
                       " s in " + p.string() + "; its forecasts are at t = " + list(ts, 40) + " s");
    }
  }
  sc.title = rec.scenario_id;

  // truth.csv: the true future, when the forecast was gradable.
  {
    const fs::path p = run_dir / "truth.csv";
    std::ifstream in = open(p);
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      if (n++ == 0) continue;
      const auto cols = split(line);
      if (cols.size() < 4 || cols[0] != rec.scenario_id || cols[1] != vehicle_id) continue;
      sc.truth = xy_columns(cols, 4, p.string() + ":" + std::to_string(n));
      break;
    }
  }

  // graded.csv: the metrics.
  {
    const fs::path p = run_dir / "graded.csv";
    std::ifstream in = open(p);
    std::string line;
    std::size_t n = 0;
    std::map<std::string, std::size_t> col;
    while (std::getline(in, line)) {
      const auto cols = split(line);
      if (n++ == 0) {
        for (std::size_t i = 0; i < cols.size(); ++i) col[std::string(cols[i])] = i;
        for (const char* need : {"scenario_id", "track_id", "min_ade6", "min_fde6", "miss6",
                                 "brier_min_fde6", "min_ade1", "min_fde1", "miss1"}) {
          if (!col.count(need)) throw InputError(p.string() + ": header lacks column " + need);
        }
        continue;
      }
      if (cols.size() != col.size() || cols[col["scenario_id"]] != rec.scenario_id ||
          cols[col["track_id"]] != vehicle_id) {
        continue;
      }
      const std::string where = p.string() + ":" + std::to_string(n);
      auto get = [&](const char* name) { return number(cols[col[name]], where); };
      ForecastMetrics m;
      m.min_ade6 = get("min_ade6");
      m.min_fde6 = get("min_fde6");
      m.miss6 = get("miss6") != 0.0;
      m.brier_min_fde6 = get("brier_min_fde6");
      m.min_ade1 = get("min_ade1");
      m.min_fde1 = get("min_fde1");
      m.miss1 = get("miss1") != 0.0;
      sc.metrics = m;
      break;
    }
    if (n == 0) throw InputError(p.string() + ": empty file (no header)");
  }

  // tracks.csv: everyone at t0, the target over the 5 s before. Rows are in time order.
  {
    const fs::path p = run_dir / "tracks.csv";
    std::ifstream in = open(p);
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      if (n++ == 0) continue;
      const std::string_view lv(line);
      const auto c1 = lv.find(',');
      if (c1 == std::string_view::npos) continue;
      const std::string where = p.string() + ":" + std::to_string(n);
      const double t = number(lv.substr(0, c1), where);
      if (t < sc.time_s - kHistoryS - kTimeTolS) continue;
      if (t > sc.time_s + kTimeTolS) break;
      const bool at_t0 = std::abs(t - sc.time_s) < 0.5 * kTimeTolS;
      const auto c2 = lv.find(',', c1 + 1);
      const bool is_target = lv.substr(c1 + 1, c2 - c1 - 1) == vehicle_id;
      if (!at_t0 && !is_target) continue;
      const auto cols = split(lv);
      if (cols.size() < 8) throw InputError(where + ": expected 9 columns");
      const Eigen::Vector2d c(number(cols[3], where), number(cols[4], where));
      if (is_target) sc.history.push_back(c);
      if (at_t0) {
        sim::VehicleState v;
        v.id = std::string(cols[1]);
        v.cls = agent_class_from_name(std::string(cols[2]));
        v.center_m = c;
        v.heading_rad = number(cols[5], where);
        v.length_m = number(cols[6], where);
        v.width_m = number(cols[7], where);
        if (cols.size() > 8) v.lane_id = std::string(cols[8]);
        sc.vehicles.push_back(std::move(v));
      }
    }
    if (n == 0) throw InputError(p.string() + ": empty file (no header)");
    if (sc.vehicles.empty()) {
      throw InputError(p.string() + ": no vehicles at t = " + fmt_time(sc.time_s) + " s");
    }
    if (std::none_of(sc.vehicles.begin(), sc.vehicles.end(),
                     [&](const auto& v) { return v.id == vehicle_id; })) {
      throw InputError(p.string() + ": vehicle '" + vehicle_id +
                       "' is not in the tracks at t = " + fmt_time(sc.time_s) + " s");
    }
  }
  return rec;
}

}  // namespace lgt::render
