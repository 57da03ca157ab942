#include "lgt/scenarios/report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "lgt/core/html.h"
#include "lgt/core/metric_keys.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"
#include "lgt/scenarios/compare.h"
#include "lgt/scenarios/plot.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using core::html_escape;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

// A metric value as printed: "-" when absent or null (nothing graded).
std::string value(const json& j, const char* key, bool share) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number()) return "-";
  const double v = j.at(key).get<double>();
  return share ? fmt("%.3f", v) : fmt("%.2f", v);
}

json read_json(const fs::path& p) {
  std::ifstream f(p);
  if (!f) throw InputError(p.string() + ": cannot read (is this a run folder of lgt run?)");
  try {
    return json::parse(f);
  } catch (const json::exception& e) {
    throw InputError(p.string() + ": malformed JSON: " + e.what());
  }
}

// graded.csv streamed into 10 s bins of t0 (bin -> sum of minFDE6, of minFDE1, count): a
// long run's file holds millions of rows, more than the report should hold in memory. None
// when the run graded nothing (the file may then be absent).
using FineBins = std::map<long, std::array<double, 3>>;
constexpr double kFineBinS = 10.0;
FineBins read_graded_bins(const fs::path& p) {
  FineBins bins;
  if (!fs::exists(p)) return bins;
  core::for_each_graded_row(p, [&](const core::GradedRow& r) {
    auto& s = bins[static_cast<long>(std::floor(r.t0_s / kFineBinS))];
    s[0] += r.score.min_fde6;
    s[1] += r.score.min_fde1;
    s[2] += 1.0;
  });
  return bins;
}

LineChart chart(const char* title, const char* x_label, const char* y_label) {
  LineChart c;
  c.title = title;
  c.x_label = x_label;
  c.y_label = y_label;
  return c;
}

// Charts go to a temporary name first: a reader never sees half a PNG.
void write_chart(const fs::path& path, const std::vector<LineChart>& charts) {
  write_line_charts_png(path.string(), charts, 620, 400);  // atomic
}

// minFDE6 and minFDE1 of the forecasts made in each time bin (about 30 bins over the run,
// each a whole number of the 10 s bins read).
LineChart over_time(const FineBins& fine) {
  LineChart c = chart("error of the forecasts made at t0", "t0 (s, simulated)", "metres");
  if (fine.empty()) return c;
  // The latest t0 lies in the last fine bin: its end bounds it.
  const double t_max = static_cast<double>(fine.rbegin()->first + 1) * kFineBinS;
  const double bin = std::max(10.0, std::ceil(t_max / 30.0 / 10.0) * 10.0);
  const long per = std::max(1L, std::lround(bin / kFineBinS));
  std::map<long, std::array<double, 3>> sums;  // bin -> (fde6, fde1, n)
  for (const auto& [b, f] : fine) {
    auto& s = sums[b >= 0 ? b / per : -((-b + per - 1) / per)];
    for (int k = 0; k < 3; ++k) s[k] += f[k];
  }
  Series f6{core::metric::kMinFde6.label, {}, {}}, f1{core::metric::kMinFde1.label, {}, {}};
  for (const auto& [b, s] : sums) {
    const double x = (static_cast<double>(b) + 0.5) * bin;
    f6.x.push_back(x);
    f6.y.push_back(s[0] / s[2]);
    f1.x.push_back(x);
    f1.y.push_back(s[1] / s[2]);
  }
  const double last = f6.x.back();
  c.series = {f6, f1};
  const double step = std::max(bin, std::ceil(t_max / 6.0 / bin) * bin);
  for (double x = 0.0;; x += step) {
    c.x_ticks.push_back(x);
    if (x >= last) break;  // the ticks span every point
  }
  return c;
}

LineChart by_maneuver(const json& metrics, std::vector<std::string>* names) {
  LineChart c = chart("by manoeuvre", "", "metres");
  c.bars = true;
  namespace k = core::metric;
  Series f6{k::kMinFde6.label, {}, {}}, b6{k::kBMinFde6.label, {}, {}},
      f1{k::kMinFde1.label, {}, {}};
  double x = 0.0;
  const json groups = metrics.value("by_maneuver", json::object());
  for (const auto& [name, m] : groups.items()) {
    if (!m.value(k::kMinFde6.key, json()).is_number()) continue;
    names->push_back(name);
    f6.x.push_back(x);
    f6.y.push_back(m[k::kMinFde6.key].get<double>());
    b6.x.push_back(x);
    b6.y.push_back(m.value(k::kBMinFde6.key, 0.0));
    f1.x.push_back(x);
    f1.y.push_back(m.value(k::kMinFde1.key, 0.0));
    c.x_ticks.push_back(x);
    // Short labels: the chart's font is a 5x7 bitmap.
    static const std::map<std::string, std::string> kShort = {{"keep_lane", "keep"},
                                                              {"lane_change", "lane chg"},
                                                              {"junction_straight", "junction"},
                                                              {"turn_left", "turn left"},
                                                              {"turn_right", "turn rt"}};
    const auto it = kShort.find(name);
    c.x_tick_labels.push_back(it == kShort.end() ? name : it->second);
    x += 1.0;
  }
  c.series = {f6, b6, f1};
  return c;
}

// Error against the horizon (metrics.json by_horizon): how the error grows over the 6 s,
// for the best of six modes and for the most probable one.
LineChart horizon(const json& by_horizon) {
  LineChart c = chart("error vs horizon", "horizon (s)", "metres");
  namespace k = core::metric;
  const std::vector<double> t = by_horizon.value("t_s", std::vector<double>{});
  c.x_ticks = t;
  for (const auto* m : {&k::kMinAde6, &k::kMinFde6, &k::kMinAde1, &k::kMinFde1}) {
    Series s{m->label, {}, {}};
    const json v = by_horizon.value(m->key, json::array());
    for (std::size_t i = 0; i < t.size() && i < v.size(); ++i) {
      s.x.push_back(t[i]);
      s.y.push_back(v[i].is_number() ? v[i].get<double>() : NAN);
    }
    c.series.push_back(std::move(s));
  }
  return c;
}

LineChart calibration(const json& metrics) {
  LineChart c = chart("calibration of the modes", "predicted probability", "how often the best");
  Series got{"observed", {}, {}}, ideal{"ideal", {0.0, 1.0}, {0.0, 1.0}};
  const json bins = metrics.value("calibration", json::object()).value("bins", json::array());
  for (const auto& b : bins) {
    if (b.value("count", 0) <= 0) continue;
    got.x.push_back(b.value("mean_p", 0.0));
    got.y.push_back(b.value("best_freq", 0.0));
  }
  c.series = {got, ideal};
  c.x_ticks = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
  return c;
}

void metric_rows(std::ostringstream& h, const std::string& label, const json& m) {
  h << "<tr><td>" << html_escape(label) << "</td><td>" << m.value("count", 0) << "</td>";
  for (const auto& k : core::metric::kForecast) {
    h << "<td>" << value(m, k.key, std::string(k.unit).empty()) << "</td>";
  }
  h << "</tr>\n";
}

void plausibility_row(std::ostringstream& h, const char* label, const json& p) {
  const auto pct = [&](const char* key) {
    return p.contains(key) && p[key].is_number() ? fmt("%.1f %%", 100.0 * p[key].get<double>())
                                                 : std::string("-");
  };
  h << "<tr><td>" << label << "</td><td>" << p.value("count", 0) << "</td><td>"
    << pct("accel_share_10hz") << "</td><td>" << pct("accel_share_2hz") << "</td><td>"
    << pct("yaw_share") << "</td><td>" << pct("off_road_share") << "</td><td>"
    << value(p, "wiggle_mean_rad", true) << " / " << value(p, "wiggle_median_rad", true)
    << "</td></tr>\n";
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',sans-serif;margin:1.5em 2em;color:#1e2328;max-width:1400px}"
    "h1{margin-bottom:.2em}.meta{color:#5f6368;font-size:.9em}"
    ".cards{display:flex;gap:1em;margin:1em 0}.card{border:1px solid #ddd;border-radius:6px;"
    "padding:.6em 1em}.card b{display:block;font-size:1.6em}"
    "table{border-collapse:collapse;margin:.5em 0 1.5em}td,th{padding:3px 10px;border-bottom:"
    "1px solid #e3e3e3;text-align:right}td:first-child,th:first-child{text-align:left}"
    "tr.group td{font-weight:bold;background:#f6f6f4}img.chart{max-width:100%;margin:.3em 0}"
    ".gallery{display:flex;flex-wrap:wrap;gap:10px}figure{margin:0;width:256px}"
    "figure img{width:256px;height:256px;object-fit:contain;border:1px solid #ddd}"
    "figcaption{font-size:.8em}.miss{color:#b3261e;font-weight:bold}";

// Filters the gallery by text and misses; marks <body data-images="loaded/total"> once the
// page has loaded (how a headless test tells that every picture was found).
const char* kScript =
    "function filt(){var q=document.getElementById('q').value.toLowerCase();"
    "var m=document.getElementById('m').checked;var n=0;"
    "document.querySelectorAll('figure').forEach(function(f){"
    "var ok=f.dataset.key.indexOf(q)>=0&&(!m||f.dataset.miss==='1');"
    "f.style.display=ok?'':'none';n+=ok?1:0;});"
    "document.getElementById('shown').textContent=n;}"
    "window.addEventListener('load',function(){var im=document.images,k=0;"
    "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)k++;}"
    "document.body.setAttribute('data-images',k+'/'+im.length);});";

}  // namespace

void write_run_report(const fs::path& run_dir) {
  const json metrics = read_json(run_dir / "metrics.json");
  if (!metrics.is_object() || !metrics.contains("overall")) {
    throw InputError((run_dir / "metrics.json").string() +
                     ": no \"overall\" metrics (not a run folder of lgt run?)");
  }
  const json man = metrics.value("manifest", json::object());
  const FineBins graded = read_graded_bins(run_dir / "graded.csv");
  const fs::path charts = run_dir / "report";
  fs::create_directories(charts);

  std::vector<std::string> maneuvers;
  const LineChart mnv = by_maneuver(metrics, &maneuvers);
  const bool horizons = metrics.contains("by_horizon");
  if (horizons) write_chart(charts / "horizon.png", {horizon(metrics["by_horizon"])});
  if (!graded.empty()) write_chart(charts / "over_time.png", {over_time(graded)});
  if (!maneuvers.empty()) write_chart(charts / "by_maneuver.png", {mnv});
  const bool calibrated = metrics.contains("calibration");
  if (calibrated) write_chart(charts / "calibration.png", {calibration(metrics)});

  const std::string scenario = man.value("scenario", std::string("run"));
  const std::string predictor = man.value("predictor", std::string("?"));
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(scenario)
    << " - " << html_escape(predictor) << "</title><style>" << kStyle << "</style><script>"
    << kScript << "</script></head><body>\n";
  h << "<h1>" << html_escape(scenario) << " &mdash; " << html_escape(predictor)
    << "</h1>\n<p class=\"meta\">";
  const auto meta = [&](const char* label, const char* key) {
    if (!man.contains(key) || man[key].is_null()) return;
    const json& v = man[key];
    if (v.is_string() && v.get<std::string>().empty()) return;
    const std::string text = v.is_string()         ? v.get<std::string>()
                             : v.is_number_float() ? fmt("%.1f", v.get<double>())
                                                   : v.dump();
    h << label << ": " << html_escape(text) << " &middot; ";
  };
  meta("seed", "seed");
  meta("scale", "scale");
  meta("simulated s", "simulated_s");
  meta("wall s", "wall_s");
  meta("forecasts", "forecasts");
  meta("model", "model");
  meta("started (UTC)", "started_utc");
  meta("lgt", "git_revision");
  h << "<br>" << html_escape(man.value("command", std::string())) << "</p>\n";
  if (man.value("interrupted", false)) {
    h << (man.value("interrupted_during", json()) == "counterfactual"
              ? "<p class=\"miss\">Interrupted during the counterfactual: every forecast is "
                "graded, but the driven vehicles have no undriven comparison.</p>\n"
              : "<p class=\"miss\">Interrupted: the numbers cover what was graded before the "
                "signal.</p>\n");
  }

  const json& all = metrics["overall"];
  h << "<div class=\"cards\">";
  for (const auto& k : {core::metric::kMinFde6, core::metric::kBMinFde6, core::metric::kMr6,
                        core::metric::kMinFde1}) {
    h << "<div class=\"card\">" << k.label << "<b>" << value(all, k.key, !*k.unit) << "</b>"
      << (*k.unit ? k.unit : "") << "</div>";
  }
  h << "<div class=\"card\">graded<b>" << all.value("count", 0) << "</b>forecasts</div></div>\n";

  h << "<h2>Forecast metrics</h2>\n<table><tr><th></th><th>count</th>";
  for (const auto& k : core::metric::kForecast) h << "<th>" << k.label << "</th>";
  h << "</tr>\n";
  metric_rows(h, "all", all);
  for (const auto& [group, title] : {std::pair<const char*, const char*>{"by_class", "by class"},
                                     {"by_maneuver", "by manoeuvre"},
                                     {"by_history", "by how long the vehicle had been seen"}}) {
    const json g = metrics.value(group, json::object());
    if (g.empty()) continue;
    h << "<tr class=\"group\"><td colspan=\"9\">" << title << "</td></tr>\n";
    if (std::string(group) == "by_history") {  // youngest first (sim::HistoryBin), not by name
      for (const char* name : {"under_2s", "2s_to_full", "full"}) {
        if (g.contains(name)) metric_rows(h, name, g[name]);
      }
      continue;
    }
    for (const auto& [name, m] : g.items()) metric_rows(h, name, m);
  }
  h << "</table>\n<p class=\"meta\">Argoverse 2 definitions (docs/formats.md); a miss is a "
       "minFDE over 2 m.</p>\n";
  const json un = metrics.value("unscorable", json::object());
  if (!un.empty()) {
    h << "<h3>Not graded</h3>\n<table><tr><th>cause</th><th>forecasts</th></tr>\n";
    for (const auto& [cause, n] : un.items()) {
      h << "<tr><td>" << html_escape(cause) << "</td><td>" << n.dump() << "</td></tr>\n";
    }
    h << "</table>\n";
  }

  h << "<h2>Charts</h2>\n";
  if (horizons) {
    h << "<img class=\"chart\" src=\"report/horizon.png\" alt=\"error vs horizon\">\n";
  }
  if (!graded.empty()) {
    h << "<img class=\"chart\" src=\"report/over_time.png\" alt=\"error over time\">\n";
  }
  if (!maneuvers.empty()) {
    h << "<img class=\"chart\" src=\"report/by_maneuver.png\" alt=\"error by manoeuvre\">\n";
  }
  if (calibrated) {
    h << "<img class=\"chart\" src=\"report/calibration.png\" alt=\"calibration\">\n";
  }

  const json pl = metrics.value("plausibility", json::object());
  if (pl.contains("modes")) {
    h << "<h2>Plausibility</h2>\n<table><tr><th></th><th>count</th><th>acc &gt; 10 m/s&sup2; "
         "@0.1 s</th><th>@0.5 s</th><th>yaw</th><th>off-road</th><th>wiggle mean / median "
         "(rad)</th></tr>\n";
    plausibility_row(h, "modes (top 6)", pl["modes"]);
    if (pl.contains("top_mode")) plausibility_row(h, "most probable", pl["top_mode"]);
    if (pl.contains("truth")) plausibility_row(h, "truth (SUMO)", pl["truth"]);
    h << "</table>\n";
  }

  const fs::path index = run_dir / "snapshots" / "index.json";
  if (fs::exists(index)) {
    const json pics = read_json(index).value("pictures", json::array());
    h << "<h2>Snapshots</h2>\n<p><input id=\"q\" placeholder=\"vehicle or t0\" "
         "oninput=\"filt()\"> <label><input id=\"m\" type=\"checkbox\" onchange=\"filt()\"> "
         "misses only</label> &middot; <span id=\"shown\">"
      << pics.size() << "</span> of " << pics.size() << " shown</p>\n<div class=\"gallery\">\n";
    for (const auto& p : pics) {
      const std::string file = "snapshots/" + p.value("file", std::string());
      const std::string id = p.value("vehicle_id", std::string());
      const double t0 = p.value("t0_s", 0.0);
      const bool miss = p.value("miss6", false);
      std::string key = id + " " + fmt("%.1f", t0);
      std::transform(key.begin(), key.end(), key.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      h << "<figure data-key=\"" << html_escape(key) << "\" data-miss=\"" << (miss ? 1 : 0)
        << "\"><a href=\"" << html_escape(file) << "\"><img src=\"" << html_escape(file)
        << "\" alt=\"" << html_escape(id) << "\"></a><figcaption>" << html_escape(id) << " at "
        << fmt("%.1f", t0) << " s";
      if (p.contains(core::metric::kMinFde6.key)) {
        h << ": " << core::metric::kMinFde6.label << " "
          << fmt("%.2f", p[core::metric::kMinFde6.key].get<double>()) << " m"
          << (miss ? " <span class=\"miss\">miss</span>" : "");
      }
      h << "</figcaption></figure>\n";
    }
    h << "</div>\n";
  }
  h << "</body></html>\n";
  write_file_atomic((run_dir / "report.html").string(), h.str());
}

void write_suite_report(const fs::path& suite_dir, const fs::path& baseline) {
  const json summary = read_json(suite_dir / "summary.json");
  if (!summary.is_object() || !summary.contains("overall") || !summary.contains("suite")) {
    throw InputError((suite_dir / "summary.json").string() +
                     ": no \"suite\" and \"overall\" (not a suite folder of lgt suite?)");
  }
  const json& suite = summary["suite"];
  std::vector<std::string> predictors;
  for (const auto& p : suite.value("predictors", json::array())) {
    predictors.push_back(p.get<std::string>());
  }
  const json scenarios = summary.value("scenarios", json::object());
  const fs::path charts = suite_dir / "report";
  fs::create_directories(charts);

  // minFDE6 by scenario, a bar per predictor.
  LineChart bars = chart("minFDE6 by scenario", "", "metres");
  bars.bars = true;
  double x = 0.0;
  for (const auto& [name, by_pred] : scenarios.items()) {
    bars.x_ticks.push_back(x);
    bars.x_tick_labels.push_back(name.size() > 14 ? name.substr(0, 13) + "." : name);
    x += 1.0;
  }
  for (const auto& p : predictors) {
    Series s{p, {}, {}};
    double xi = 0.0;
    for (const auto& [name, by_pred] : scenarios.items()) {
      const json m = by_pred.value(p, json::object());
      s.x.push_back(xi);
      s.y.push_back(m.contains(core::metric::kMinFde6.key) &&
                            m[core::metric::kMinFde6.key].is_number()
                        ? m[core::metric::kMinFde6.key].get<double>()
                        : NAN);
      xi += 1.0;
    }
    bars.series.push_back(std::move(s));
  }
  const bool have_bars = !bars.x_ticks.empty() && !predictors.empty();
  if (have_bars) write_chart(charts / "by_scenario.png", {bars});

  const std::string name = suite.value("name", std::string("suite"));
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>suite " << html_escape(name)
    << "</title><style>" << kStyle << "</style><script>" << kScript
    << "</script></head><body>\n<h1>suite " << html_escape(name) << "</h1>\n<p class=\"meta\">"
    << html_escape(suite.value("description", std::string())) << "<br>";
  const json runs = summary.value("runs", json::array());
  const json failed = summary.value("failed_runs", json::array());
  h << runs.size() << " runs &middot; " << scenarios.size() << " scenarios &middot; seeds "
    << html_escape(suite.value("seeds", json::array()).dump()) << " &middot; scales "
    << html_escape(suite.value("scales", json::array()).dump()) << " &middot; predictors "
    << html_escape(suite.value("predictors", json::array()).dump()) << "</p>\n";
  if (!failed.empty()) {
    h << "<p class=\"miss\">" << failed.size() << " failed: " << html_escape(failed.dump())
      << "</p>\n";
  }

  const auto header = [&](const char* first) {
    h << "<table><tr><th>" << first << "</th><th>count</th>";
    for (const auto& k : core::metric::kForecast) h << "<th>" << k.label << "</th>";
    h << "</tr>\n";
  };
  h << "<h2>Forecast metrics</h2>\n";
  header("predictor");
  for (const auto& p : predictors) metric_rows(h, p, summary["overall"].value(p, json::object()));
  h << "</table>\n<h2>By scenario</h2>\n";
  header("scenario / predictor");
  for (const auto& [scn, by_pred] : scenarios.items()) {
    h << "<tr class=\"group\"><td colspan=\"" << 2 + core::metric::kForecast.size() << "\">"
      << html_escape(scn) << "</td></tr>\n";
    for (const auto& p : predictors) metric_rows(h, "  " + p, by_pred.value(p, json::object()));
  }
  h << "</table>\n<h2>Charts</h2>\n";
  if (have_bars) {
    h << "<img class=\"chart\" src=\"report/by_scenario.png\" alt=\"minFDE6 by scenario\">\n";
  }
  if (fs::exists(suite_dir / "density.png")) {
    h << "<img class=\"chart\" src=\"density.png\" alt=\"metrics vs demand scale\">\n";
  }

  if (!baseline.empty()) {
    const LoadedResult base = load_result(baseline.string());
    const LoadedResult now = load_result(suite_dir.string());
    const CompareOptions options;
    const CompareReport cmp = compare_results(base, now, options);
    h << "<h2>Against " << html_escape(baseline.string()) << "</h2>\n<p class=\""
      << (cmp.regression() ? "miss\">regression" : "meta\">no regression") << " (tolerance "
      << fmt("%.0f %%", 100.0 * options.tolerance) << ", " << fmt("%.2f", options.abs_tolerance)
      << " absolute)</p>\n<pre>" << html_escape(format_report(cmp, options, base.file, now.file))
      << "</pre>\n";
  }

  h << "<h2>Runs</h2>\n<table><tr><th>run</th><th>status</th><th>forecasts</th><th>"
    << core::metric::kMinFde6.label << "</th><th>" << core::metric::kMr6.label << "</th></tr>\n";
  for (const auto& r : runs) {
    const std::string id = r.value("id", std::string());
    const fs::path page = fs::path("runs") / id / "report.html";
    h << "<tr><td>";
    if (fs::exists(suite_dir / page)) {
      h << "<a href=\"" << html_escape(page.string()) << "\">" << html_escape(id) << "</a>";
    } else {
      h << html_escape(id);
    }
    const json o = r.value("overall", json::object());
    h << "</td><td>" << html_escape(r.value("status", std::string())) << "</td><td>"
      << r.value("forecasts", 0) << "</td><td>" << value(o, core::metric::kMinFde6.key, false)
      << "</td><td>" << value(o, core::metric::kMr6.key, true) << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  write_file_atomic((suite_dir / "report.html").string(), h.str());
}

}  // namespace lgt::scenarios
