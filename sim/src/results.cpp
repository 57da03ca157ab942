#include "lgt/sim/results.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

// Fixed 3-decimal metres keep files diffable and small; 1 mm is far below any error here.
void put(std::ostream& os, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", v);
  os << buf;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

double parse_double(const std::string& s, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
    throw InputError(where + ": '" + s + "' is not a number");
  }
  return v;
}

std::vector<Eigen::Vector2d> parse_points(const std::vector<std::string>& cols, std::size_t first,
                                          const std::string& where) {
  std::vector<Eigen::Vector2d> pts(kHorizonSteps);
  for (int t = 0; t < kHorizonSteps; ++t) {
    pts[t] = {parse_double(cols[first + 2 * t], where),
              parse_double(cols[first + 2 * t + 1], where)};
  }
  return pts;
}

double t0_of(const std::string& scenario_id) {
  const auto at = scenario_id.rfind('@');
  if (at == std::string::npos) return 0.0;
  return std::strtod(scenario_id.c_str() + at + 1, nullptr);
}

}  // namespace

nlohmann::json to_json(const MetricSummary& m) {
  return {{"count", m.count},       {"b_min_fde6", m.b_min_fde6},
          {"min_ade6", m.min_ade6}, {"min_fde6", m.min_fde6},
          {"mr6", m.mr6},           {"min_ade1", m.min_ade1},
          {"min_fde1", m.min_fde1}, {"mr1", m.mr1}};
}

nlohmann::json to_json(const RunMetrics& m) {
  nlohmann::json j;
  j["overall"] = to_json(m.overall.summary());
  j["by_class"] = nlohmann::json::object();
  for (int c = 0; c < kNumAgentClasses; ++c) {
    if (m.by_class[c].count() > 0) {
      j["by_class"][to_string(static_cast<AgentClass>(c))] = to_json(m.by_class[c].summary());
    }
  }
  j["by_maneuver"] = nlohmann::json::object();
  for (int k = 0; k < kNumManeuvers; ++k) {
    if (m.by_maneuver[k].count() > 0) {
      j["by_maneuver"][to_string(static_cast<Maneuver>(k))] = to_json(m.by_maneuver[k].summary());
    }
  }
  j["unscorable"] = nlohmann::json::object();
  for (int u = 0; u < kNumUnscorable; ++u) {
    j["unscorable"][to_string(static_cast<Unscorable>(u))] = m.unscorable[u];
  }
  return j;
}

void write_graded_header(std::ostream& os) {
  os << "scenario_id,track_id,class,maneuver,min_ade6,min_fde6,miss6,brier_min_fde6,min_ade1,"
        "min_fde1,miss1,p_best\n";
}

void write_graded_row(std::ostream& os, const GradedForecast& g) {
  const auto& s = g.score;
  os << g.scenario_id << ',' << g.forecast.vehicle_id << ',' << to_string(g.cls) << ','
     << to_string(g.maneuver) << ',';
  put(os, s.min_ade6);
  os << ',';
  put(os, s.min_fde6);
  os << ',' << (s.miss6 ? 1 : 0) << ',';
  put(os, s.brier_min_fde6);
  os << ',';
  put(os, s.min_ade1);
  os << ',';
  put(os, s.min_fde1);
  os << ',' << (s.miss1 ? 1 : 0) << ',';
  put(os, s.p_best);
  os << '\n';
}

static void write_xy_header(std::ostream& os) {
  for (int t = 1; t <= kHorizonSteps; ++t) os << ",x_" << t << ",y_" << t;
  os << '\n';
}

static void write_xy(std::ostream& os, const std::vector<Eigen::Vector2d>& pts) {
  for (const auto& p : pts) {
    os << ',';
    put(os, p.x());
    os << ',';
    put(os, p.y());
  }
  os << '\n';
}

void write_forecast_header(std::ostream& os) {
  os << "scenario_id,track_id,probability";
  write_xy_header(os);
}

void write_forecast_rows(std::ostream& os, const std::string& scenario_id, const Forecast& f) {
  for (std::size_t k = 0; k < f.modes.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6f", f.probabilities[k]);
    os << scenario_id << ',' << f.vehicle_id << ',' << buf;
    write_xy(os, f.modes[k]);
  }
}

void write_truth_header(std::ostream& os) {
  os << "scenario_id,track_id,class,maneuver";
  write_xy_header(os);
}

void write_truth_row(std::ostream& os, const GradedForecast& g) {
  os << g.scenario_id << ',' << g.forecast.vehicle_id << ',' << to_string(g.cls) << ','
     << to_string(g.maneuver);
  write_xy(os, g.truth);
}

void write_tracks_header(std::ostream& os) {
  os << "time_s,track_id,class,x,y,heading_rad,length_m,width_m,lane_id\n";
}

void write_tracks_rows(std::ostream& os, const SceneSnapshot& s) {
  char t[32];
  std::snprintf(t, sizeof(t), "%.1f", s.time_s);
  for (const auto& v : s.vehicles) {
    os << t << ',' << v.id << ',' << to_string(v.cls) << ',';
    put(os, v.center_m.x());
    os << ',';
    put(os, v.center_m.y());
    char h[32];
    std::snprintf(h, sizeof(h), ",%.4f,", v.heading_rad);
    os << h;
    put(os, v.length_m);
    os << ',';
    put(os, v.width_m);
    os << ',' << v.lane_id << '\n';
  }
}

ExternalScoreResult score_files(const std::string& forecasts_csv, const std::string& truth_csv) {
  struct Truth {
    AgentClass cls;
    Maneuver maneuver;
    std::vector<Eigen::Vector2d> pts;
    bool used = false;
  };
  std::map<std::pair<std::string, std::string>, Truth> truth;
  {
    std::ifstream in(truth_csv);
    if (!in) throw InputError(truth_csv + ": cannot open truth file");
    std::string line;
    std::size_t n = 0;
    const std::size_t want = 4 + 2 * kHorizonSteps;
    while (std::getline(in, line)) {
      ++n;
      if (n == 1 || line.empty()) continue;
      const std::string where = truth_csv + ":" + std::to_string(n);
      const auto cols = split_csv(line);
      if (cols.size() != want) {
        throw InputError(where + ": expected " + std::to_string(want) + " columns, found " +
                         std::to_string(cols.size()));
      }
      Truth t;
      if (!agent_class_from_string(cols[2], &t.cls)) {
        throw InputError(where + ": unknown class '" + cols[2] + "'");
      }
      if (!maneuver_from_string(cols[3], &t.maneuver)) {
        throw InputError(where + ": unknown maneuver '" + cols[3] + "'");
      }
      t.pts = parse_points(cols, 4, where);
      if (!truth.emplace(std::make_pair(cols[0], cols[1]), std::move(t)).second) {
        throw InputError(where + ": duplicate truth for " + cols[0] + " track " + cols[1]);
      }
    }
    if (n == 0) throw InputError(truth_csv + ": empty file (no header)");
  }

  std::map<std::pair<std::string, std::string>, Forecast> forecasts;
  {
    std::ifstream in(forecasts_csv);
    if (!in) throw InputError(forecasts_csv + ": cannot open forecasts file");
    std::string line;
    std::size_t n = 0;
    const std::size_t want = 3 + 2 * kHorizonSteps;
    while (std::getline(in, line)) {
      ++n;
      if (n == 1 || line.empty()) continue;
      const std::string where = forecasts_csv + ":" + std::to_string(n);
      const auto cols = split_csv(line);
      if (cols.size() != want) {
        throw InputError(where + ": expected " + std::to_string(want) + " columns, found " +
                         std::to_string(cols.size()));
      }
      auto& f = forecasts[{cols[0], cols[1]}];
      f.vehicle_id = cols[1];
      f.time_s = t0_of(cols[0]);
      const double p = parse_double(cols[2], where);
      if (p < 0.0) throw InputError(where + ": negative probability");
      f.probabilities.push_back(p);
      f.modes.push_back(parse_points(cols, 3, where));
    }
    if (n == 0) throw InputError(forecasts_csv + ": empty file (no header)");
  }

  ExternalScoreResult r;
  for (auto& [key, f] : forecasts) {
    const auto it = truth.find(key);
    if (it == truth.end()) {
      ++r.forecasts_without_truth;
      ++r.metrics.unscorable[static_cast<int>(Unscorable::kRunEnded)];
      continue;
    }
    it->second.used = true;
    GradedForecast g;
    g.scenario_id = key.first;
    g.cls = it->second.cls;
    g.maneuver = it->second.maneuver;
    g.score = score_forecast(f.modes, f.probabilities, it->second.pts);
    g.truth = it->second.pts;
    g.forecast = std::move(f);
    r.metrics.add(g);
    r.graded.push_back(std::move(g));
  }
  for (const auto& [key, t] : truth) {
    if (!t.used) {
      throw InputError(forecasts_csv + ": no forecast for " + key.first + " track " + key.second +
                       " that " + truth_csv + " has");
    }
  }
  return r;
}

void print_metric_table(std::ostream& os, const RunMetrics& m) {
  auto row = [&](const std::string& name, const MetricSummary& s) {
    os << std::left << std::setw(20) << name << std::right << std::setw(8) << s.count << std::fixed
       << std::setprecision(2) << std::setw(10) << s.b_min_fde6 << std::setw(9) << s.min_ade6
       << std::setw(9) << s.min_fde6 << std::setw(7) << s.mr6 << std::setw(9) << s.min_ade1
       << std::setw(9) << s.min_fde1 << std::setw(7) << s.mr1 << '\n';
  };
  os << std::left << std::setw(20) << "" << std::right << std::setw(8) << "count" << std::setw(10)
     << "b-minFDE6" << std::setw(9) << "minADE6" << std::setw(9) << "minFDE6" << std::setw(7)
     << "MR6" << std::setw(9) << "minADE1" << std::setw(9) << "minFDE1" << std::setw(7) << "MR1"
     << '\n';
  row("all", m.overall.summary());
  for (int c = 0; c < kNumAgentClasses; ++c) {
    if (m.by_class[c].count() > 0) {
      row(std::string("  class ") + to_string(static_cast<AgentClass>(c)), m.by_class[c].summary());
    }
  }
  for (int k = 0; k < kNumManeuvers; ++k) {
    if (m.by_maneuver[k].count() > 0) {
      row(std::string("  ") + to_string(static_cast<Maneuver>(k)), m.by_maneuver[k].summary());
    }
  }
  os << "unscorable:";
  for (int u = 0; u < kNumUnscorable; ++u) {
    os << ' ' << to_string(static_cast<Unscorable>(u)) << '=' << m.unscorable[u];
  }
  os << '\n';
  os.unsetf(std::ios::fixed);
}

}  // namespace lgt::sim
