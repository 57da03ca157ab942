// summary.md: the human-readable face of summary.json.
#include <cstdio>
#include <sstream>

#include "lgt/scenarios/suite.h"

namespace lgt::scenarios {
namespace {

using nlohmann::json;

std::string cell(const json& v) {
  if (!v.is_number()) return "—";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", v.get<double>());
  return buf;
}

std::string count_cell(const json& group) {
  std::string s = std::to_string(group.value("count", 0LL));
  if (group.value("failed", 0) > 0) {
    s += " (" + std::to_string(group.value("failed", 0)) + " failed)";
  }
  return s;
}

// One row per key of `rows` (label, group-by-predictor object), columns grouped by predictor.
void table(std::ostream& os, const std::string& first, const std::vector<std::string>& predictors,
           const std::vector<std::pair<std::string, const json*>>& rows,
           const std::vector<MetricInfo>& metrics) {
  os << "| " << first << " |";
  for (const auto& p : predictors) {
    os << " " << p << " n |";
    for (const auto& m : metrics) os << " " << p << " " << m.label << " |";
  }
  os << "\n|---|";
  for (std::size_t i = 0; i < predictors.size(); ++i) {
    for (std::size_t k = 0; k <= metrics.size(); ++k) os << "---:|";
  }
  os << "\n";
  for (const auto& [label, groups] : rows) {
    os << "| " << label << " |";
    for (const auto& p : predictors) {
      const json g = groups && groups->contains(p) ? (*groups)[p] : json::object();
      os << " " << count_cell(g) << " |";
      for (const auto& m : metrics) os << " " << cell(g.value(m.key, json(nullptr))) << " |";
    }
    os << "\n";
  }
}

std::string percent_cell(const json& v) {
  if (!v.is_number()) return "—";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f%%", 100.0 * v.get<double>());
  return buf;
}

// The driven vehicles' realism (runs with --drive*): one row per scenario and predictor
// that drove; nothing when no run did.
void drive_table(std::ostream& os, const std::vector<std::string>& predictors,
                 const std::vector<std::pair<std::string, const json*>>& rows) {
  bool any = false;
  for (const auto& [label, groups] : rows) {
    for (const auto& p : predictors) {
      any = any || (groups && groups->contains(p) && (*groups)[p].contains("drive_realism"));
    }
  }
  if (!any) return;
  os << "\n## Driven vehicles\n\nThe vehicles the predictor drove (`drive_share` / "
        "`drive_mode`), pooled over the runs: km driven, collisions per km, shares of their "
        "steps over the limits (hard brake, jerk, yaw rate, time to collision below 1.5 s, "
        "off every lane), and against the same vehicles undriven (the counterfactual): km "
        "driven / km undriven and the speed distribution's W1 (m/s); definitions in "
        "docs/formats.md.\n\n"
        "| scenario | predictor | runs | km | collisions/km | hard brake | jerk | yaw | TTC < "
        "1.5 s | off-road | progress | speed W1 |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& [label, groups] : rows) {
    for (const auto& p : predictors) {
      if (!groups || !groups->contains(p) || !(*groups)[p].contains("drive_realism")) continue;
      const json& d = (*groups)[p]["drive_realism"];
      char km[32];
      std::snprintf(km, sizeof(km), "%.1f", d.value("km", 0.0));
      os << "| " << label << " | " << p << " | " << d.value("runs", 0) << " | " << km << " | "
         << cell(d.value("collisions_per_km", json())) << " |";
      for (const char* k : {"hard_brake_share", "jerk_share", "yaw_rate_share", "low_ttc_share",
                            "off_road_share"}) {
        os << " " << percent_cell(d.value(k, json())) << " |";
      }
      os << " " << cell(d.value("progress_ratio", json())) << " | "
         << cell(d.value("speed_w1_mps", json())) << " |\n";
    }
  }
}

// The plausibility figures of one entry (modes or truth) as cells.
void plausibility_cells(std::ostream& os, const json& e) {
  for (const auto& m : plausibility_metrics()) {
    const json v = e.is_object() ? e.value(m.key, json(nullptr)) : json(nullptr);
    os << " " << (std::string(m.key) == "wiggle_mean_rad" ? cell(v) : percent_cell(v)) << " |";
  }
}

// One row per scenario (and overall) and predictor: its modes' figures beside the truth's.
void plausibility_table(std::ostream& os, const std::vector<std::string>& predictors,
                        const std::vector<std::pair<std::string, const json*>>& rows) {
  os << "| scenario | predictor | modes |";
  for (const auto& m : plausibility_metrics()) os << " " << m.label << " |";
  for (const auto& m : plausibility_metrics()) os << " truth " << m.label << " |";
  os << "\n|---|---|";
  for (std::size_t k = 0; k <= 2 * plausibility_metrics().size(); ++k) os << "---:|";
  os << "\n";
  for (const auto& [label, groups] : rows) {
    for (const auto& p : predictors) {
      const json g = groups && groups->contains(p) ? (*groups)[p] : json::object();
      const json pl = g.value("plausibility", json::object());
      const json modes = pl.value(kPlausibilityModes, json::object());
      os << "| " << label << " | " << p << " | " << modes.value("count", 0LL) << " |";
      plausibility_cells(os, modes);
      plausibility_cells(os, pl.value(kPlausibilityTruth, json::object()));
      os << "\n";
    }
  }
}

const json* find(const json& j, const std::string& a, const std::string& b = "") {
  if (!j.contains(a)) return nullptr;
  if (b.empty()) return &j[a];
  return j[a].contains(b) ? &j[a][b] : nullptr;
}

}  // namespace

std::string summary_markdown(const json& s) {
  std::ostringstream os;
  const json& suite = s.at("suite");
  std::vector<std::string> predictors = suite.at("predictors").get<std::vector<std::string>>();
  std::vector<std::string> scenarios;
  for (const auto& sc : suite.at("scenarios")) {
    scenarios.push_back(sc.at("name").get<std::string>());
  }
  std::vector<std::string> scales;
  for (const auto& x : suite.at("scales")) scales.push_back(format_scale(x.get<double>()));

  const std::size_t runs = s.at("runs").size();
  const std::size_t failed = s.at("failed_runs").size();
  os << "# Suite `" << suite.at("name").get<std::string>() << "`\n\n";
  if (!suite.value("description", "").empty()) {
    os << suite["description"].get<std::string>() << "\n\n";
  }
  const auto n = [](std::size_t k, const char* what) {
    return std::to_string(k) + " " + what + (k == 1 ? "" : "s");
  };
  os << n(scenarios.size(), "scenario") << " x " << n(suite.at("seeds").size(), "seed") << " x "
     << n(scales.size(), "scale") << " x " << n(predictors.size(), "predictor") << " = "
     << n(runs, "run") << ", " << failed << " failed. Seeds:";
  for (const auto& x : suite.at("seeds")) os << " " << x.get<int>();
  os << "; scales:";
  for (const auto& x : scales) os << " " << x;
  if (suite["end_s"].is_number()) os << "; end " << suite["end_s"].get<double>() << " s";
  os << ".\n\nMetrics pool every graded forecast of a scenario's runs (means weighted by the "
        "forecast count n); lower is better for all of them. Distances in metres, MR in [0, "
        "1].\n\n";

  os << "## Per scenario and overall\n\n";
  std::vector<std::pair<std::string, const json*>> rows;
  for (const auto& sc : scenarios) rows.emplace_back(sc, find(s, "scenarios", sc));
  rows.emplace_back("**overall**", find(s, "overall"));
  table(os, "scenario", predictors, rows, suite_metrics());

  os << "\n## Plausibility\n\nShares of the graded modes (all of them, up to 6 per forecast) "
        "over a limit, and the mean wiggle (rad), beside the same figures for the truth "
        "(SUMO's own futures of the same forecasts); definitions in docs/formats.md. acc: "
        "acceleration above 10 m/s² at 0.1 s / 0.5 s resolution; yaw: a turn tighter than "
        "the class can drive; off-road: a point off every lane.\n\n";
  plausibility_table(os, predictors, rows);
  drive_table(os, predictors, rows);

  if (scales.size() > 1) {
    namespace k = core::metric;
    const std::vector<MetricInfo> sweep = {k::kMinFde6, k::kMr6, k::kMinAde6, k::kBMinFde6};
    os << "\n## Metric versus density\n\nDemand scale (SUMO `--scale`): 2 = twice the vehicles "
          "of the scenario's demand.\n\n![minFDE6 and MR6 versus scale](density.png)\n\n"
          "### overall\n\n";
    rows.clear();
    for (const auto& x : scales) rows.emplace_back(x, find(s.at("overall_by_scale"), x));
    table(os, "scale", predictors, rows, sweep);
    for (const auto& sc : scenarios) {
      os << "\n### " << sc << "\n\n";
      rows.clear();
      const json* by = find(s.at("scenarios_by_scale"), sc);
      for (const auto& x : scales) rows.emplace_back(x, by ? find(*by, x) : nullptr);
      table(os, "scale", predictors, rows, sweep);
    }
  }

  if (failed > 0) {
    os << "\n## Failed runs\n\n";
    for (const auto& r : s.at("runs")) {
      if (r.at("status") != "ok") {
        os << "- `" << r.at("id").get<std::string>() << "` (exit code "
           << r.at("exit_code").get<int>() << "): see `runs/" << r.at("id").get<std::string>()
           << "/stderr.log`\n";
      }
    }
  }
  return os.str();
}

}  // namespace lgt::scenarios
