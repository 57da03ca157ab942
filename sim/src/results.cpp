#include "lgt/sim/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lgt/core/metric_keys.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

// Fixed 3-decimal metres keep files diffable and small; 1 mm is far below any error here.
void put(std::ostream& os, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", v);
  os << buf;
}

// A coordinate beyond this (10,000 km) is not a position in any SUMO network: distances
// between such points lose every digit or overflow.
constexpr double kMaxCoordinateM = 1e7;

double parse_coordinate(std::string_view s, const std::string& where) {
  const double v = core::csv_number(s, where);
  if (std::abs(v) > kMaxCoordinateM) {
    throw InputError(where + ": coordinate '" + std::string(s) + "' is outside -1e7..1e7 m");
  }
  return v;
}

std::vector<Eigen::Vector2d> parse_points(const std::vector<std::string_view>& cols,
                                          std::size_t first, const std::string& where) {
  std::vector<Eigen::Vector2d> pts(kHorizonSteps);
  for (std::size_t t = 0; t < pts.size(); ++t) {
    pts[t] = {parse_coordinate(cols[first + 2 * t], where),
              parse_coordinate(cols[first + 2 * t + 1], where)};
  }
  return pts;
}

// "12.3" of "<scenario>@12.3" (tracks.csv writes its times the same way).
std::string t0_text_of(const std::string& scenario_id) {
  const auto at = scenario_id.rfind('@');
  return at == std::string::npos ? std::string() : scenario_id.substr(at + 1);
}

using ForecastKey = std::pair<std::string, std::string>;  // scenario_id, track_id

// The vehicle of a forecast at t0, from its tracks.csv row.
struct Origin {
  Eigen::Vector2d position;
  std::optional<VehicleBody> body;  // length and heading, for the off-road check of its centre
  HistoryBin history = HistoryBin::kFull;  // how long the track had been seen at t0
};

// The history window `lgt run` keeps (RunOptions::history_steps, 50 steps at 0.1 s): a
// track seen this long at t0 is in the "full" group.
constexpr double kFullHistoryS = 4.9;

// How long each wanted track had been seen at t0: its rows up to t0 with no gap over 1.5
// steps between them, the step being the least time between two rows of one track (0.1 s
// in lgt's files); the "full" group from kFullHistoryS on, as `lgt run` bins its forecasts.
void bin_histories(const std::map<std::string, std::vector<double>>& times_of,
                   const std::vector<ForecastKey>& wanted, std::map<ForecastKey, Origin>& out) {
  double step = std::numeric_limits<double>::infinity();
  for (const auto& [id, times] : times_of) {
    for (std::size_t i = 1; i < times.size(); ++i) {
      if (times[i] > times[i - 1]) step = std::min(step, times[i] - times[i - 1]);
    }
  }
  if (!std::isfinite(step)) step = 0.1;  // no track has two rows: every one is under 2 s
  const auto capacity = static_cast<std::size_t>(std::lround(kFullHistoryS / step)) + 1;
  for (const auto& key : wanted) {
    const auto& times = times_of.at(key.second);
    const double t0 = core::scenario_time(key.first);
    auto at = std::upper_bound(times.begin(), times.end(), t0 + 1e-6 * step);
    std::size_t points = 0;
    for (double later = t0; at != times.begin(); ++points) {
      --at;
      if (later - *at > 1.5 * step) break;
      later = *at;
    }
    out.at(key).history = history_bin(points, capacity, step);
  }
}

// The t0 state of each wanted forecast, from tracks.csv rows (time_s, track_id, class, x, y,
// and when the file has them, as lgt writes it, heading_rad and length_m), and how long its
// track had been seen then (bin_histories).
std::map<ForecastKey, Origin> read_origins(const std::string& tracks_csv,
                                           const std::vector<ForecastKey>& wanted) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> by_time;  // t0, id
  for (const auto& key : wanted) by_time[{t0_text_of(key.first), key.second}].push_back(key.first);
  // time_s,track_id,class,x,y and anything after them.
  const auto& all = core::tracks_columns();
  core::CsvReader in(tracks_csv, {all.begin(), all.begin() + 5}, core::CsvReader::Header::kPrefix,
                     "cannot open tracks file");
  const bool with_body = in.header_size() >= 7;  // heading_rad, length_m
  std::map<ForecastKey, Origin> out;
  std::map<std::string, std::vector<double>> times_of;  // the wanted tracks' row times
  for (const auto& key : wanted) times_of[key.second];
  while (in.next()) {
    const auto& cols = in.fields();
    if (cols.size() < (with_body ? 7u : 5u)) {
      throw InputError(in.where() + ": expected " +
                       (with_body ? "time_s,track_id,class,x,y,heading_rad,length_m,..."
                                  : "time_s,track_id,class,x,y,...") +
                       ", found " + std::to_string(cols.size()) + " columns");
    }
    if (const auto track = times_of.find(std::string(cols[1])); track != times_of.end()) {
      track->second.push_back(core::csv_number(cols[0], in.where()));
    }
    const auto it = by_time.find({std::string(cols[0]), std::string(cols[1])});
    if (it == by_time.end()) continue;
    const std::string where = in.where();
    Origin o{{parse_coordinate(cols[3], where), parse_coordinate(cols[4], where)}, std::nullopt};
    if (with_body) {
      o.body = VehicleBody{parse_coordinate(cols[6], where), parse_coordinate(cols[5], where)};
      if (o.body->length_m < 0.0) throw InputError(where + ": negative length_m");
    }
    for (const auto& scenario_id : it->second) out[{scenario_id, std::string(cols[1])}] = o;
  }
  for (const auto& key : wanted) {
    if (out.count(key) == 0) {
      throw InputError(tracks_csv + ": no state of track " + key.second + " at t0 of " + key.first);
    }
  }
  for (auto& [id, times] : times_of) {  // a row repeated is one step, not two
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
  }
  bin_histories(times_of, wanted, out);
  return out;
}

}  // namespace

nlohmann::json to_json(const MetricSummary& m) {
  // No graded forecast: the means are undefined, written as null, never as a perfect 0.
  const auto mean = [&](double v) { return m.count > 0 ? nlohmann::json(v) : nlohmann::json(); };
  namespace k = core::metric;
  return {{"count", m.count},
          {k::kBMinFde6.key, mean(m.b_min_fde6)},
          {k::kMinAde6.key, mean(m.min_ade6)},
          {k::kMinFde6.key, mean(m.min_fde6)},
          {k::kMr6.key, mean(m.mr6)},
          {k::kMinAde1.key, mean(m.min_ade1)},
          {k::kMinFde1.key, mean(m.min_fde1)},
          {k::kMr1.key, mean(m.mr1)}};
}

nlohmann::json to_json(const HorizonSummary& h) {
  const auto series = [](const std::array<double, kHorizonSeconds>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json());
    return a;
  };
  nlohmann::json t = nlohmann::json::array();
  for (int i = 1; i <= kHorizonSeconds; ++i) t.push_back(i);
  namespace k = core::metric;
  return {{"t_s", t},
          {"count", h.count},
          {k::kMinAde6.key, series(h.min_ade6)},
          {k::kMinFde6.key, series(h.min_fde6)},
          {k::kMinAde1.key, series(h.min_ade1)},
          {k::kMinFde1.key, series(h.min_fde1)}};
}

nlohmann::json to_json(const PlausibilitySummary& s) {
  const auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  const bool any = s.count > 0;
  return {{"count", s.count},
          {"accel_share_10hz", any ? nlohmann::json(s.accel_10hz) : nlohmann::json(nullptr)},
          {"accel_share_2hz", any ? nlohmann::json(s.accel_2hz) : nlohmann::json(nullptr)},
          {"yaw_share", any ? nlohmann::json(s.yaw) : nlohmann::json(nullptr)},
          {"off_road_count", s.off_road_count},
          {"off_road_share", opt(s.off_road)},
          {"wiggle_count", s.wiggle_count},
          {"wiggle_mean_rad", opt(s.wiggle_mean_rad)},
          {"wiggle_median_rad", opt(s.wiggle_median_rad)}};
}

nlohmann::json plausibility_json(const RunPlausibility& p, const PlausibilityLimits& limits,
                                 bool from_t0_position) {
  nlohmann::json classes = nlohmann::json::object();
  for (int c = 0; c < kNumAgentClasses; ++c) {
    classes[to_string(static_cast<AgentClass>(c))] = {
        {"min_turn_radius_m", limits.classes[c].min_turn_radius_m},
        {"max_lateral_accel_mps2", limits.classes[c].max_lateral_accel_mps2}};
  }
  return {{"modes", to_json(p.modes.summary())},
          {"top_mode", to_json(p.top_mode.summary())},
          {"truth", to_json(p.truth.summary())},
          {"limits",
           {{"max_accel_mps2", limits.max_accel_mps2},
            {"min_step_m", limits.min_step_m},
            {"min_chord_m", limits.min_chord_m},
            {"max_chord_steps", limits.max_chord_steps},
            {"off_road_tolerance_m", limits.off_road_tolerance_m},
            {"off_road_return_steps", limits.off_road_return_steps},
            {"from_t0_position", from_t0_position},
            {"classes", classes}}}};
}

nlohmann::json to_json(const CalibrationSummary& c) {
  const auto bins = [](const std::array<CalibrationBin, kCalibrationBins>& bs) {
    nlohmann::json out = nlohmann::json::array();
    for (int b = 0; b < kCalibrationBins; ++b) {
      out.push_back({{"p_lo", static_cast<double>(b) / kCalibrationBins},
                     {"p_hi", static_cast<double>(b + 1) / kCalibrationBins},
                     {"count", bs[b].count},
                     {"mean_p", bs[b].mean_p},
                     {"best_freq", bs[b].best_freq}});
    }
    return out;
  };
  return {{"forecasts", c.forecasts},
          {"modes", c.modes},
          {"ece", c.ece},
          {"top_ece", c.top_ece},
          {"top_mean_p", c.top_mean_p},
          {"top_best_freq", c.top_best_freq},
          {"bins", bins(c.bins)},
          {"top_bins", bins(c.top_bins)}};
}

nlohmann::json to_json(const RunMetrics& m) {
  nlohmann::json j;
  j["overall"] = to_json(m.overall.summary());
  if (m.overall.count() > 0) j["by_horizon"] = to_json(m.by_horizon.summary());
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
  j["by_history"] = nlohmann::json::object();
  for (int h = 0; h < kNumHistoryBins; ++h) {
    if (m.by_history[h].count() > 0) {
      j["by_history"][to_string(static_cast<HistoryBin>(h))] = to_json(m.by_history[h].summary());
    }
  }
  j["unscorable"] = nlohmann::json::object();
  for (int u = 0; u < kNumUnscorable; ++u) {
    j["unscorable"][to_string(static_cast<Unscorable>(u))] = m.unscorable[u];
  }
  j["plausibility"] =
      plausibility_json(m.plausibility, m.plausibility_limits, m.plausibility_has_origin);
  j["calibration"] = to_json(m.calibration.summary());
  return j;
}

void write_graded_header(std::ostream& os) { os << core::csv_header_line(core::graded_columns()); }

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
  os << core::csv_header_line(core::forecast_columns());
}

void write_forecast_rows(std::ostream& os, const std::string& scenario_id, const Forecast& f) {
  for (std::size_t k = 0; k < f.modes.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6f", f.probabilities[k]);
    os << scenario_id << ',' << f.vehicle_id << ',' << buf;
    write_xy(os, f.modes[k]);
  }
}

void write_truth_header(std::ostream& os) { os << core::csv_header_line(core::truth_columns()); }

void write_truth_row(std::ostream& os, const GradedForecast& g) {
  os << g.scenario_id << ',' << g.forecast.vehicle_id << ',' << to_string(g.cls) << ','
     << to_string(g.maneuver);
  write_xy(os, g.truth);
}

void write_tracks_header(std::ostream& os) { os << core::csv_header_line(core::tracks_columns()); }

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
    os << ',' << v.lane_id << ',' << core::blinkers_to_string(v.blinkers) << '\n';
  }
}

ExternalScoreResult score_files(const std::string& forecasts_csv, const std::string& truth_csv,
                                const ScoreFilesOptions& options) {
  struct Truth {
    AgentClass cls;
    Maneuver maneuver;
    std::vector<Eigen::Vector2d> pts;
    bool used = false;
  };
  std::map<std::pair<std::string, std::string>, Truth> truth;
  {
    core::CsvReader in(truth_csv, core::truth_columns(), core::CsvReader::Header::kExact,
                       "cannot open truth file");
    while (in.next()) {
      in.expect_fields(core::truth_columns().size());
      const auto& cols = in.fields();
      const std::string where = in.where();
      Truth t;
      if (!agent_class_from_string(cols[2], &t.cls)) {
        throw InputError(where + ": unknown class '" + std::string(cols[2]) + "'");
      }
      if (!maneuver_from_string(std::string(cols[3]), &t.maneuver)) {
        throw InputError(where + ": unknown maneuver '" + std::string(cols[3]) + "'");
      }
      t.pts = parse_points(cols, 4, where);
      ForecastKey key{std::string(cols[0]), std::string(cols[1])};
      if (!truth.emplace(key, std::move(t)).second) {
        throw InputError(where + ": duplicate truth for " + key.first + " track " + key.second);
      }
    }
  }

  std::map<std::pair<std::string, std::string>, Forecast> forecasts;
  std::map<ForecastKey, std::vector<std::size_t>> mode_lines;  // each mode's line
  {
    core::CsvReader in(forecasts_csv, core::forecast_columns(), core::CsvReader::Header::kExact,
                       "cannot open forecasts file");
    ForecastKey last_key;
    while (in.next()) {
      in.expect_fields(core::forecast_columns().size());
      const auto& cols = in.fields();
      const std::string where = in.where();
      // A forecast's rows come together: the same forecast again after another one is a
      // second copy (a file concatenated twice, a rerun appended), never more modes.
      // (Identical rows within one block are allowed: a predictor may repeat a mode.)
      ForecastKey key{std::string(cols[0]), std::string(cols[1])};
      if (key != last_key) {
        if (const auto seen = mode_lines.find(key); seen != mode_lines.end()) {
          throw InputError(where + ": " + key.first + " track " + key.second +
                           " already has rows from line " + std::to_string(seen->second.front()) +
                           " (a duplicate forecast: each forecast's rows come together)");
        }
        last_key = key;
      }
      auto& lines = mode_lines[key];
      auto& f = forecasts[key];
      f.vehicle_id = key.second;
      const double t0 = core::scenario_time(key.first);
      f.time_s = std::isfinite(t0) ? t0 : 0.0;
      const double p = core::csv_number(cols[2], where);
      if (p < 0.0) throw InputError(where + ": negative probability");
      lines.push_back(in.line_number());
      f.probabilities.push_back(p);
      f.modes.push_back(parse_points(cols, 3, where));
    }
  }

  std::map<ForecastKey, Origin> origins;
  if (!options.tracks_csv.empty()) {
    std::vector<ForecastKey> wanted;
    for (const auto& [key, f] : forecasts) {
      if (truth.count(key) > 0) wanted.push_back(key);
    }
    origins = read_origins(options.tracks_csv, wanted);
  }
  const PlausibilityChecker checker(options.plausibility, options.lane_graph);

  ExternalScoreResult r;
  r.metrics.plausibility_limits = options.plausibility;
  r.metrics.plausibility_has_origin = !options.tracks_csv.empty();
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
    try {
      g.score = score_forecast(f.modes, f.probabilities, it->second.pts);
    } catch (const InputError& e) {
      throw InputError(forecasts_csv + ":" + std::to_string(mode_lines.at(key).front()) + ": " +
                       key.first + " track " + key.second + ": " + e.what());
    }
    g.truth = it->second.pts;
    std::optional<VehicleBody> body;
    if (!origins.empty()) {
      g.origin_m = origins.at(key).position;
      body = origins.at(key).body;
      g.history = origins.at(key).history;
    }
    g.plausibility =
        check_forecast(checker, g.origin_m, f.modes, f.probabilities, g.truth, g.cls, body);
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
    os << std::left << std::setw(20) << name << std::right << std::setw(8) << s.count;
    if (s.count == 0) {  // nothing graded: no means to show
      os << std::setw(10) << "-" << std::setw(9) << "-" << std::setw(9) << "-" << std::setw(7)
         << "-" << std::setw(9) << "-" << std::setw(9) << "-" << std::setw(7) << "-" << '\n';
      return;
    }
    os << std::fixed << std::setprecision(2) << std::setw(10) << s.b_min_fde6 << std::setw(9)
       << s.min_ade6 << std::setw(9) << s.min_fde6 << std::setw(7) << s.mr6 << std::setw(9)
       << s.min_ade1 << std::setw(9) << s.min_fde1 << std::setw(7) << s.mr1 << '\n';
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
  // Only when the vehicles were not all seen for the whole window: a row that repeats "all"
  // says nothing.
  if (m.by_history[static_cast<int>(HistoryBin::kUnder2s)].count() +
          m.by_history[static_cast<int>(HistoryBin::k2sToFull)].count() >
      0) {
    for (int h = 0; h < kNumHistoryBins; ++h) {
      if (m.by_history[h].count() > 0) {
        row(std::string("  seen ") + to_string(static_cast<HistoryBin>(h)),
            m.by_history[h].summary());
      }
    }
  }
  os << "unscorable:";
  for (int u = 0; u < kNumUnscorable; ++u) {
    os << ' ' << to_string(static_cast<Unscorable>(u)) << '=' << m.unscorable[u];
  }
  os << '\n';
  os.unsetf(std::ios::fixed);
  if (m.plausibility.truth.count() > 0) print_plausibility_table(os, m.plausibility);
  if (m.calibration.forecasts() > 0) print_calibration_line(os, m.calibration.summary());
}

void print_plausibility_table(std::ostream& os, const RunPlausibility& p) {
  const auto pct = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.1f%%", 100.0 * v);
    return std::string(buf);
  };
  const auto row = [&](const std::string& name, const PlausibilitySummary& s) {
    char wiggle[48] = "-";
    if (s.wiggle_mean_rad) {
      std::snprintf(wiggle, sizeof(wiggle), "%.3f / %.3f", *s.wiggle_mean_rad,
                    *s.wiggle_median_rad);
    }
    os << std::left << std::setw(20) << name << std::right << std::setw(8) << s.count
       << std::setw(11) << pct(s.accel_10hz) << std::setw(11) << pct(s.accel_2hz) << std::setw(9)
       << pct(s.yaw) << std::setw(10) << (s.off_road ? pct(*s.off_road) : std::string("-")) << "  "
       << wiggle << '\n';
  };
  os << std::left << std::setw(20) << "plausibility" << std::right << std::setw(8) << "count"
     << std::setw(11) << "acc@0.1s" << std::setw(11) << "acc@0.5s" << std::setw(9) << "yaw"
     << std::setw(10) << "off-road"
     << "  wiggle mean / median (rad)\n";
  row("  modes (top 6)", p.modes.summary());
  row("  most probable", p.top_mode.summary());
  row("  truth", p.truth.summary());
}

void print_calibration_line(std::ostream& os, const CalibrationSummary& c) {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "calibration: ECE %.3f over %zu modes; most probable mode: mean p %.2f, best "
                "mode %.2f of the time (ECE %.3f)\n",
                c.ece, c.modes, c.top_mean_p, c.top_best_freq, c.top_ece);
  os << buf;
}

}  // namespace lgt::sim
