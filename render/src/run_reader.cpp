// Streams the results files once each, keeping only the rows of the requested forecast:
// tracks.csv holds every vehicle at every step and can reach hundreds of MB.
#include "lgt/render/run_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>

#include "lgt/core/run_files.h"
#include "lgt/maps/error.h"

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

constexpr double kTimeTolS = 0.05;
constexpr double kHistoryS = 5.0;

// A run-folder CSV file with its header checked; a missing file is most often a run made
// without --save-forecasts.
core::CsvReader open(const fs::path& p, const std::vector<std::string>& columns,
                     core::CsvReader::Header header = core::CsvReader::Header::kExact) {
  if (!fs::exists(p)) {
    throw InputError(p.string() + ": file not found (was the run made with --save-forecasts?)");
  }
  return core::CsvReader(p, columns, header);
}

std::vector<Eigen::Vector2d> xy_columns(const std::vector<std::string_view>& cols,
                                        std::size_t first, const std::string& where) {
  if (cols.size() < first || (cols.size() - first) % 2 != 0) {
    throw InputError(where + ": odd number of coordinate columns");
  }
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = first; i + 1 < cols.size(); i += 2) {
    pts.emplace_back(core::csv_number(cols[i], where), core::csv_number(cols[i + 1], where));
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

RecordedForecast load_recorded_forecast(const fs::path& run_dir, const std::string& vehicle_id,
                                        double time_s) {
  if (!fs::is_directory(run_dir)) throw InputError(run_dir.string() + ": run folder not found");
  RecordedForecast rec;
  ForecastScene& sc = rec.scene;
  sc.target_id = vehicle_id;

  // metrics.json: the net the run used.
  {
    const fs::path p = run_dir / "metrics.json";
    if (!fs::exists(p)) throw InputError(p.string() + ": file not found (is this a run folder?)");
    std::ifstream in(p);
    if (!in) throw InputError(p.string() + ": cannot open");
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
    core::CsvReader in = open(p, core::forecast_columns());
    std::set<std::string> vehicles;
    std::set<double> times;
    while (in.next()) {
      // The track id is the second field: rows of other vehicles are skipped unsplit.
      const std::string_view lv(in.line());
      const auto c1 = lv.find(','), c2 = c1 == std::string_view::npos ? c1 : lv.find(',', c1 + 1);
      if (c2 == std::string_view::npos) throw InputError(in.where() + ": not a forecast row");
      const std::string_view track = lv.substr(c1 + 1, c2 - c1 - 1);
      if (track != vehicle_id) {
        if (vehicles.size() < 100000) vehicles.emplace(track);
        continue;
      }
      const double t0 = core::scenario_time(lv.substr(0, c1));
      times.insert(t0);
      if (!(std::abs(t0 - time_s) < kTimeTolS)) continue;
      in.expect_fields(core::forecast_columns().size());
      const auto& cols = in.fields();
      rec.scenario_id = std::string(cols[0]);
      sc.time_s = t0;
      sc.probabilities.push_back(in.number(2));
      sc.modes.push_back(xy_columns(cols, 3, in.where()));
    }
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
    core::CsvReader in = open(run_dir / "truth.csv", core::truth_columns());
    while (in.next()) {
      const auto& cols = in.fields();
      if (cols.size() < 4 || cols[0] != rec.scenario_id || cols[1] != vehicle_id) continue;
      in.expect_fields(core::truth_columns().size());
      sc.truth = xy_columns(cols, 4, in.where());
      break;
    }
  }

  // graded.csv: the metrics.
  {
    const fs::path p = run_dir / "graded.csv";
    if (!fs::exists(p)) throw InputError(p.string() + ": file not found");
    // Streamed: a long run's file holds millions of rows. The first match wins.
    bool found = false;
    core::for_each_graded_row(p, [&](const core::GradedRow& row) {
      if (!found && row.scenario_id == rec.scenario_id && row.track_id == vehicle_id) {
        sc.metrics = row.score;
        found = true;
      }
    });
  }

  // tracks.csv: everyone at t0, the target over the 5 s before. Rows are in time order.
  {
    const fs::path p = run_dir / "tracks.csv";
    // Files written before the blinkers column read with every vehicle's blinkers off.
    const auto& all = core::tracks_columns();
    core::CsvReader in = open(p, {all.begin(), all.begin() + core::kTracksColumnsBeforeBlinkers},
                              core::CsvReader::Header::kPrefix);
    const bool has_blinkers = in.header_size() == all.size();
    if (!has_blinkers && in.header_size() != core::kTracksColumnsBeforeBlinkers) {
      throw InputError(p.string() + ": the header has " + std::to_string(in.header_size()) +
                       " columns, expected " + std::to_string(all.size()) + " (" +
                       core::csv_header_line(all).substr(0, 60) + "...)");
    }
    while (in.next()) {
      const std::string_view lv(in.line());
      const auto c1 = lv.find(',');
      if (c1 == std::string_view::npos) throw InputError(in.where() + ": not a tracks row");
      const double t = core::csv_number(lv.substr(0, c1), in.where());
      if (t < sc.time_s - kHistoryS - kTimeTolS) continue;
      if (t > sc.time_s + kTimeTolS) break;
      const bool at_t0 = std::abs(t - sc.time_s) < 0.5 * kTimeTolS;
      const auto c2 = lv.find(',', c1 + 1);
      const bool is_target = lv.substr(c1 + 1, c2 - c1 - 1) == vehicle_id;
      if (!at_t0 && !is_target) continue;
      in.expect_fields(in.header_size());
      const auto& cols = in.fields();
      const Eigen::Vector2d c(in.number(3), in.number(4));
      if (is_target) sc.history.push_back(c);
      if (at_t0) {
        core::VehicleState v;
        v.id = std::string(cols[1]);
        if (!core::agent_class_from_string(cols[2], &v.cls)) {
          throw InputError(in.where() + ": unknown class '" + std::string(cols[2]) + "'");
        }
        v.center_m = c;
        v.heading_rad = in.number(5);
        v.length_m = in.number(6);
        v.width_m = in.number(7);
        v.lane_id = std::string(cols[8]);
        if (has_blinkers && !core::blinkers_from_string(cols[9], &v.blinkers)) {
          throw InputError(in.where() + ": blinkers '" + std::string(cols[9]) +
                           "' is not one of '', L, R, LR");
        }
        sc.vehicles.push_back(std::move(v));
      }
    }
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
