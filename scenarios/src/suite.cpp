#include "lgt/scenarios/suite.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace lgt::scenarios {
namespace {

using nlohmann::json;

// Rounded to 1e-6: far below any meaningful difference, and keeps the file readable.
json rounded(double sum, double count) {
  return count > 0.0 ? json(std::round(sum / count * 1e6) / 1e6) : json(nullptr);
}

double number_or_zero(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

// Pools one plausibility entry of runs: each share weighted by the count it is over.
struct PlausibilityPool {
  double count = 0.0, accel10 = 0.0, accel2 = 0.0, yaw = 0.0;
  double off_road_count = 0.0, off_road = 0.0, wiggle_count = 0.0, wiggle = 0.0;

  void add(const json& e) {
    if (!e.is_object()) return;
    const double n = number_or_zero(e, "count");
    count += n;
    accel10 += n * number_or_zero(e, "accel_share_10hz");
    accel2 += n * number_or_zero(e, "accel_share_2hz");
    yaw += n * number_or_zero(e, "yaw_share");
    const double no = number_or_zero(e, "off_road_count");
    off_road_count += no;
    off_road += no * number_or_zero(e, "off_road_share");
    const double nw = number_or_zero(e, "wiggle_count");
    wiggle_count += nw;
    wiggle += nw * number_or_zero(e, "wiggle_mean_rad");
  }

  json to_json() const {
    return {{"count", static_cast<long long>(count)},
            {"accel_share_10hz", rounded(accel10, count)},
            {"accel_share_2hz", rounded(accel2, count)},
            {"yaw_share", rounded(yaw, count)},
            {"off_road_count", static_cast<long long>(off_road_count)},
            {"off_road_share", rounded(off_road, off_road_count)},
            {"wiggle_count", static_cast<long long>(wiggle_count)},
            {"wiggle_mean_rad", rounded(wiggle, wiggle_count)}};
  }
};

// Pools the driven vehicles' realism of runs with --drive* (the run manifest's
// drive_realism): km and collisions summed, shares weighted by the steps they are over,
// the progress against the undriven counterfactual as km driven / km undriven over the runs
// that have one, the W1 distances as the step-weighted mean of the runs'.
struct DrivePool {
  static constexpr std::array<const char*, 6> kShares = {"hard_brake_share", "jerk_share",
                                                         "yaw_rate_share",   "low_ttc_share",
                                                         "off_road_share",   "standstill_share"};
  double runs = 0.0, steps = 0.0, km = 0.0, collisions = 0.0;
  std::array<double, kShares.size()> shares{};
  double compared_km = 0.0, undriven_km = 0.0, w1_steps = 0.0, speed_w1 = 0.0, accel_w1 = 0.0;

  void add(const json& realism) {
    if (!realism.is_object() || !realism.contains("driven")) return;
    const json& d = realism["driven"];
    const double n = number_or_zero(d, "steps");
    if (n <= 0.0) return;
    runs += 1.0;
    steps += n;
    km += number_or_zero(d, "km");
    collisions += number_or_zero(d, "collisions");
    for (std::size_t i = 0; i < kShares.size(); ++i) {
      shares[i] += n * number_or_zero(d, kShares[i]);
    }
    const json u = realism.value("undriven", json());
    const json a = realism.value("against_undriven", json());
    if (u.is_object() && a.is_object()) {
      compared_km += number_or_zero(d, "km");
      undriven_km += number_or_zero(u, "km");
      w1_steps += n;
      speed_w1 += n * number_or_zero(a, "speed_w1_mps");
      accel_w1 += n * number_or_zero(a, "accel_w1_mps2");
    }
  }

  json to_json() const {
    json j = {{"runs", static_cast<long long>(runs)},
              {"steps", static_cast<long long>(steps)},
              {"km", std::round(km * 1e6) / 1e6},
              {"collisions", static_cast<long long>(collisions)},
              {"collisions_per_km",
               km > 0.0 ? json(std::round(collisions / km * 1e6) / 1e6) : json(nullptr)}};
    for (std::size_t i = 0; i < kShares.size(); ++i) j[kShares[i]] = rounded(shares[i], steps);
    j["progress_ratio"] = rounded(compared_km, undriven_km);
    j["speed_w1_mps"] = rounded(speed_w1, w1_steps);
    j["accel_w1_mps2"] = rounded(accel_w1, w1_steps);
    return j;
  }
};

const std::array<const char*, 3>& plausibility_entries() {
  static const std::array<const char*, 3> e = {kPlausibilityModes, kPlausibilityTopMode,
                                               kPlausibilityTruth};
  return e;
}

// Pools runs: means weighted by their forecast counts.
struct Pool {
  int runs = 0, failed = 0;
  double count = 0.0;
  std::vector<double> sums = std::vector<double>(suite_metrics().size(), 0.0);
  std::array<PlausibilityPool, 3> plausibility;
  DrivePool drive;

  void add(const RunOutcome& o) {
    ++runs;
    if (!o.ok) {
      ++failed;
      return;
    }
    drive.add(o.metrics.value("manifest", json::object()).value("drive_realism", json()));
    const json& m = o.metrics.at("overall");
    const double n = m.value("count", 0.0);
    if (n <= 0.0) return;
    count += n;
    for (std::size_t i = 0; i < sums.size(); ++i) {
      sums[i] += n * m.at(suite_metrics()[i].key).get<double>();
    }
    const json p = o.metrics.value("plausibility", json::object());
    for (std::size_t i = 0; i < plausibility.size(); ++i) {
      plausibility[i].add(p.value(plausibility_entries()[i], json()));
    }
  }

  json to_json() const {
    json j = {{"runs", runs}, {"failed", failed}, {"count", static_cast<long long>(count)}};
    for (std::size_t i = 0; i < sums.size(); ++i) {
      j[suite_metrics()[i].key] = rounded(sums[i], count);
    }
    for (std::size_t i = 0; i < plausibility.size(); ++i) {
      j["plausibility"][plausibility_entries()[i]] = plausibility[i].to_json();
    }
    if (drive.runs > 0.0) j["drive_realism"] = drive.to_json();
    return j;
  }
};

}  // namespace

const std::vector<MetricInfo>& suite_metrics() {
  static const std::vector<MetricInfo> m(core::metric::kForecast.begin(),
                                         core::metric::kForecast.end());
  return m;
}

const std::vector<MetricInfo>& plausibility_metrics() {
  static const std::vector<MetricInfo> m = {{"accel_share_10hz", "acc@0.1s"},
                                            {"accel_share_2hz", "acc@0.5s"},
                                            {"yaw_share", "yaw"},
                                            {"off_road_share", "off-road"},
                                            {"wiggle_mean_rad", "wiggle"}};
  return m;
}

std::vector<RunSpec> plan_runs(const SuiteManifest& m) {
  std::vector<RunSpec> out;
  for (const auto& sc : m.scenarios) {
    for (double scale : m.scales) {
      for (int seed : m.seeds) {
        for (const auto& p : m.predictors) {
          RunSpec r;
          r.scenario = sc.name;
          r.sumocfg = sc.sumocfg;
          r.seed = seed;
          r.scale = scale;
          r.predictor = p;
          r.id = sc.name + "-" + p + "-s" + std::to_string(seed) + "-x" + format_scale(scale);
          out.push_back(r);
        }
      }
    }
  }
  return out;
}

// --overwrite: the run's folder already holds the suite's stdout.log and stderr.log.
std::vector<std::string> run_arguments(const SuiteManifest& m, const RunSpec& r,
                                       const std::string& out_dir, int threads) {
  char scale[32];
  std::snprintf(scale, sizeof(scale), "%.17g", r.scale);
  std::vector<std::string> a = {"run",     r.sumocfg,
                                "-p",      predictor_argument(m, r.predictor),
                                "-s",      std::to_string(r.seed),
                                "--scale", scale,
                                "-j",      std::to_string(threads),
                                "-q",      "--overwrite",
                                "-o",      out_dir};
  char num[32];
  if (m.end_s) {
    std::snprintf(num, sizeof(num), "%.17g", *m.end_s);
    a.insert(a.end(), {"--end", num});
  }
  if (m.predict_every_s) {
    std::snprintf(num, sizeof(num), "%.17g", *m.predict_every_s);
    a.insert(a.end(), {"--predict-every", num});
  }
  if (m.drive_share) {
    std::snprintf(num, sizeof(num), "%.17g", *m.drive_share);
    a.insert(a.end(), {"--drive-share", num});
  }
  if (m.drive_mode) a.insert(a.end(), {"--drive-mode", *m.drive_mode});
  const auto events = m.events.find(r.scenario);
  if (events != m.events.end()) a.insert(a.end(), {"--events", events->second});
  return a;
}

namespace {
// The run's predictor: the manifest's name, or for a TorchScript entry "torchscript" with
// the manifest's file as its model.
bool same_predictor(const json& man, const SuiteManifest& m, const RunSpec& r) {
  const auto it = m.torchscript.find(r.predictor);
  if (it == m.torchscript.end()) return man.value("predictor", std::string()) == r.predictor;
  return man.value("predictor", std::string()) == "torchscript" &&
         man.value("model", std::string()) == it->second;
}

// The run had the manifest's events file for its scenario, or none when it has none.
bool same_events(const json& metrics, const SuiteManifest& m, const RunSpec& r) {
  const auto it = m.events.find(r.scenario);
  if (it == m.events.end()) return !metrics.contains("events");
  return metrics.contains("events") && metrics["events"].is_object() &&
         metrics["events"].value("file", std::string()) ==
             std::filesystem::absolute(it->second).lexically_normal().string();
}
}  // namespace

bool is_finished_run(const json& metrics, const SuiteManifest& m, const RunSpec& r,
                     const std::string& git_revision) {
  if (!metrics.is_object() || !metrics.contains("overall") || !metrics.contains("manifest")) {
    return false;
  }
  const json& man = metrics["manifest"];
  if (!man.is_object() || man.value("interrupted", true)) return false;
  const auto same = [&](const char* key, const json& want) {
    return man.contains(key) && man[key] == want;
  };
  const std::string sumocfg = std::filesystem::absolute(r.sumocfg).lexically_normal().string();
  const json end_s = m.end_s ? json(*m.end_s) : json(nullptr);
  return same("command", "run") && same("sumocfg", sumocfg) && same("seed", r.seed) &&
         same("scale", r.scale) && same_predictor(man, m, r) && same("end_s", end_s) &&
         same("predict_every_s", m.predict_every_s.value_or(1.0)) &&
         // A run manifest without drive settings drove nothing, in replay mode.
         man.value("drive_share", 0.0) == m.drive_share.value_or(0.0) &&
         (!m.drive_share ||
          man.value("drive_mode", std::string("replay")) == m.drive_mode.value_or("replay")) &&
         same_events(metrics, m, r) && (git_revision.empty() || same("git_revision", git_revision));
}

json make_summary(const SuiteManifest& m, const std::vector<RunOutcome>& outcomes) {
  // Index outcomes by id, then walk the plan: the order (and so every sum) is fixed.
  std::map<std::string, const RunOutcome*> by_id;
  for (const auto& o : outcomes) by_id[o.spec.id] = &o;

  json suite = {{"name", m.name},
                {"description", m.description},
                {"seeds", m.seeds},
                {"predictors", m.predictors},
                {"end_s", m.end_s ? json(*m.end_s) : json(nullptr)},
                {"predict_every_s", m.predict_every_s ? json(*m.predict_every_s) : json(nullptr)}};
  // Drive settings only when given: suites without them keep their summary as it was.
  if (m.drive_share) suite["drive_share"] = *m.drive_share;
  if (m.drive_mode) suite["drive_mode"] = *m.drive_mode;
  if (!m.events.empty()) {  // by scenario; file names only, no absolute paths
    suite["events"] = json::object();
    for (const auto& [name, file] : m.events) {
      suite["events"][name] = std::filesystem::path(file).filename().string();
    }
  }
  suite["scenarios"] = json::array();
  for (const auto& s : m.scenarios) {
    suite["scenarios"].push_back({{"name", s.name}, {"entry", s.entry}});
  }
  suite["scales"] = json::array();
  for (double s : m.scales) suite["scales"].push_back(s);

  std::map<std::string, std::map<std::string, Pool>> per_scenario;
  std::map<std::string, std::map<std::string, std::map<std::string, Pool>>> per_scenario_scale;
  std::map<std::string, Pool> overall;
  std::map<std::string, std::map<std::string, Pool>> overall_scale;
  json runs = json::array();
  json failed = json::array();
  for (const auto& spec : plan_runs(m)) {
    const auto it = by_id.find(spec.id);
    RunOutcome missing;
    missing.spec = spec;
    missing.exit_code = -1;
    const RunOutcome& o = it == by_id.end() ? missing : *it->second;
    const std::string sc = format_scale(spec.scale);
    per_scenario[spec.scenario][spec.predictor].add(o);
    per_scenario_scale[spec.scenario][sc][spec.predictor].add(o);
    overall[spec.predictor].add(o);
    overall_scale[sc][spec.predictor].add(o);

    json r = {{"id", spec.id},
              {"scenario", spec.scenario},
              {"seed", spec.seed},
              {"scale", spec.scale},
              {"predictor", spec.predictor},
              {"status", o.ok ? "ok" : "failed"},
              {"exit_code", o.exit_code}};
    if (o.ok) {
      r["overall"] = o.metrics.at("overall");
      r["unscorable"] = o.metrics.value("unscorable", json::object());
      json p = o.metrics.value("plausibility", json::object());
      p.erase("limits");  // the same for every run; metrics.json has them
      r["plausibility"] = p;
      const json man = o.metrics.value("manifest", json::object());
      for (const char* k : {"forecasts", "max_vehicles", "simulated_s"}) {
        r[k] = man.value(k, json(nullptr));
      }
    } else {
      failed.push_back(spec.id);
    }
    runs.push_back(r);
  }

  json j = {{"format", "lgt-suite-summary/1"}, {"suite", suite}, {"runs", runs}};
  for (const auto& [name, preds] : per_scenario) {
    for (const auto& [p, pool] : preds) j["scenarios"][name][p] = pool.to_json();
  }
  for (const auto& [name, scales] : per_scenario_scale) {
    for (const auto& [s, preds] : scales) {
      for (const auto& [p, pool] : preds) j["scenarios_by_scale"][name][s][p] = pool.to_json();
    }
  }
  for (const auto& [p, pool] : overall) j["overall"][p] = pool.to_json();
  for (const auto& [s, preds] : overall_scale) {
    for (const auto& [p, pool] : preds) j["overall_by_scale"][s][p] = pool.to_json();
  }
  j["failed_runs"] = failed;
  return j;
}

}  // namespace lgt::scenarios
