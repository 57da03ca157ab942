#include "lgt/scenarios/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lgt/maps/error.h"
#include "lgt/scenarios/manifest.h"
#include "lgt/scenarios/suite.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<double> number(const json& group, const char* key) {
  if (!group.is_object() || !group.contains(key) || !group[key].is_number()) return std::nullopt;
  return group[key].get<double>();
}

Verdict judge(const std::optional<double>& base, const std::optional<double>& now,
              const CompareOptions& o) {
  // NEW without a value (no graded forecast, a missing key) can never pass as better.
  if (!now) return Verdict::kWorse;
  if (!base) return Verdict::kAdded;
  if (*base == *now) return Verdict::kEqual;
  const double limit = std::max(o.abs_tolerance, o.tolerance * std::abs(*base));
  const double d = *now - *base;
  if (d > limit) return Verdict::kWorse;
  if (-d > limit) return Verdict::kBetter;
  return Verdict::kWithin;
}

class Comparer {
 public:
  Comparer(const CompareOptions& o, CompareReport& r) : opt_(o), rep_(r) {}

  // The metrics of two groups (metrics.json's "overall" or a summary group).
  // A suite group: its metrics, then its plausibility entries.
  void both(const std::string& scope, const std::string& predictor, const json& b, const json& n) {
    group(scope, predictor, b, n, true);
    plausibility(scope, predictor, b.value("plausibility", json::object()),
                 n.value("plausibility", json::object()));
  }

  void group(const std::string& scope, const std::string& predictor, const json& b, const json& n,
             bool suite) {
    auto count = [](const json& g) -> std::optional<double> { return number(g, "count"); };
    // Fewer graded forecasts beyond the relative tolerance (or none) is a regression: the
    // means of what is left are not comparable, and zero graded means nothing was tested.
    const auto cb = count(b), cn = count(n);
    Verdict cv = Verdict::kEqual;
    if (!cn || *cn <= 0 || (cb && *cb - *cn > opt_.tolerance * *cb)) {
      cv = Verdict::kWorse;
    } else if (cb && cn && *cb != *cn) {
      cv = Verdict::kWithin;
    }
    rep_.rows.push_back({scope, predictor, "n", cb, cn, cv});
    if (suite) {
      const auto fb = number(b, "failed"), fn = number(n, "failed");
      if (fb.value_or(0) != 0 || fn.value_or(0) != 0) {
        rep_.rows.push_back({scope, predictor, "failed runs", fb, fn,
                             fn.value_or(0) > fb.value_or(0)   ? Verdict::kWorse
                             : fn.value_or(0) < fb.value_or(0) ? Verdict::kBetter
                                                               : Verdict::kEqual});
      }
    }
    for (const auto& m : suite_metrics()) {
      const auto vb = number(b, m.key), vn = number(n, m.key);
      rep_.rows.push_back({scope, predictor, m.label, vb, vn, judge(vb, vn, opt_)});
    }
  }

  // Plausibility entries {modes, top_mode, truth} (metrics.json's or a summary group's):
  // the predictor's modes are gated like any metric; the truth is SUMO's own future, so a
  // change there is a note (the traffic differs), never a regression. Figures neither side
  // has are left out.
  void plausibility(const std::string& scope, const std::string& predictor, const json& b,
                    const json& n) {
    const auto entry = [](const json& p, const char* key) {
      return p.is_object() && p.contains(key) ? p[key] : json::object();
    };
    for (const auto& [key, label] :
         {std::pair<const char*, const char*>{kPlausibilityModes, "all modes"},
          {kPlausibilityTopMode, "top mode"}}) {
      const json eb = entry(b, key), en = entry(n, key);
      for (const auto& m : plausibility_metrics()) {
        const auto vb = number(eb, m.key), vn = number(en, m.key);
        if (!vb && !vn) continue;
        rep_.rows.push_back(
            {scope + " [" + label + "]", predictor, m.label, vb, vn, judge(vb, vn, opt_)});
      }
    }
    const json tb = entry(b, kPlausibilityTruth), tn = entry(n, kPlausibilityTruth);
    for (const auto& m : plausibility_metrics()) {
      const auto vb = number(tb, m.key), vn = number(tn, m.key);
      const Verdict v = judge(vb, vn, opt_);
      if (vb && vn && (v == Verdict::kWorse || v == Verdict::kBetter)) {
        char buf[160];
        std::snprintf(buf, sizeof(buf), "%s/%s: the truth's %s changed %.3f -> %.3f", scope.c_str(),
                      predictor.c_str(), m.label, *vb, *vn);
        rep_.notes.push_back(std::string(buf) + " (SUMO's own futures differ; not gated)");
      }
    }
  }

  // How the driven vehicles moved (metrics.json manifest's drive_realism): the driven
  // group's rates (lower is better) and the distances to the same vehicles undriven (lower
  // is better; progress as its gap |1 - ratio|). A side without driving is a note.
  void realism(const std::string& predictor, const json& b, const json& n) {
    if (!b.is_object() && !n.is_object()) return;
    if (!b.is_object() || !n.is_object()) {
      rep_.notes.push_back(std::string("driven vehicles only in ") +
                           (b.is_object() ? "BASE" : "NEW") + "; their realism is not compared");
      return;
    }
    const json db = b.value("driven", json::object()), dn = n.value("driven", json::object());
    for (const auto& [key, label] :
         {std::pair<const char*, const char*>{"collisions_per_km", "collisions/km"},
          {"hard_brake_share", "hard brakes"},
          {"jerk_share", "jerk > 8.37"},
          {"yaw_rate_share", "yaw > 0.95/s"},
          {"low_ttc_share", "TTC < 1.5 s"},
          {"off_road_share", "off-road"}}) {
      const auto vb = number(db, key), vn = number(dn, key);
      if (!vb && !vn) continue;
      rep_.rows.push_back({"driving [driven]", predictor, label, vb, vn, judge(vb, vn, opt_)});
    }
    const json ub = b.value("against_undriven", json::object());
    const json un = n.value("against_undriven", json::object());
    const auto gap = [](const std::optional<double>& r) -> std::optional<double> {
      if (!r) return std::nullopt;
      return std::abs(1.0 - *r);
    };
    const auto pb = gap(number(ub, "progress_ratio")), pn = gap(number(un, "progress_ratio"));
    if (pb || pn) {
      rep_.rows.push_back(
          {"driving [vs undriven]", predictor, "progress gap", pb, pn, judge(pb, pn, opt_)});
    }
    for (const auto& [key, label] :
         {std::pair<const char*, const char*>{"speed_w1_mps", "speed W1"},
          {"accel_w1_mps2", "accel W1"}}) {
      const auto vb = number(ub, key), vn = number(un, key);
      if (!vb && !vn) continue;
      rep_.rows.push_back({"driving [vs undriven]", predictor, label, vb, vn, judge(vb, vn, opt_)});
    }
  }

 private:
  const CompareOptions& opt_;
  CompareReport& rep_;
};

std::vector<std::string> names_of(const json& list, const char* key = nullptr) {
  std::vector<std::string> out;
  for (const auto& x : list) {
    out.push_back(key ? x.at(key).get<std::string>() : x.get<std::string>());
  }
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "(none)" : s;
}

void same_set(const std::string& what, std::vector<std::string> a, std::vector<std::string> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  if (a == b) return;
  std::vector<std::string> only_a, only_b;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(only_a));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(only_b));
  throw InputError("the two suites have different " + what + ": only in BASE: " + join(only_a) +
                   "; only in NEW: " + join(only_b));
}

void compare_suites(const json& b, const json& n, const CompareOptions& o, CompareReport& rep) {
  const json& sb = b.at("suite");
  const json& sn = n.at("suite");
  const auto scenarios = names_of(sb.at("scenarios"), "name");
  same_set("scenarios", scenarios, names_of(sn.at("scenarios"), "name"));
  const auto predictors = names_of(sb.at("predictors"));
  same_set("predictors", predictors, names_of(sn.at("predictors")));
  std::vector<std::string> scales, scales_n;
  for (const auto& x : sb.at("scales")) scales.push_back(format_scale(x.get<double>()));
  for (const auto& x : sn.at("scales")) scales_n.push_back(format_scale(x.get<double>()));
  same_set("scales", scales, scales_n);
  if (sb.at("seeds") != sn.at("seeds")) {
    rep.notes.push_back("seeds differ: BASE " + sb.at("seeds").dump() + ", NEW " +
                        sn.at("seeds").dump());
  }
  for (const char* k : {"end_s", "predict_every_s"}) {
    if (sb.value(k, json()) != sn.value(k, json())) {
      rep.notes.push_back(std::string(k) + " differs: BASE " + sb.value(k, json()).dump() +
                          ", NEW " + sn.value(k, json()).dump());
    }
  }
  Comparer c(o, rep);
  const auto at = [](const json& j, std::initializer_list<std::string> path) {
    const json* p = &j;
    for (const auto& k : path) {
      if (!p->is_object() || !p->contains(k)) return json::object();
      p = &(*p)[k];
    }
    return *p;
  };
  const bool sweep = scales.size() > 1;
  for (const auto& sc : scenarios) {
    for (const auto& p : predictors) {
      c.both(sc, p, at(b, {"scenarios", sc, p}), at(n, {"scenarios", sc, p}));
      if (!sweep) continue;
      for (const auto& x : scales) {
        c.both(sc + " @x" + x, p, at(b, {"scenarios_by_scale", sc, x, p}),
               at(n, {"scenarios_by_scale", sc, x, p}));
      }
    }
  }
  for (const auto& p : predictors) {
    c.both("overall", p, at(b, {"overall", p}), at(n, {"overall", p}));
    if (!sweep) continue;
    for (const auto& x : scales) {
      c.both("overall @x" + x, p, at(b, {"overall_by_scale", x, p}),
             at(n, {"overall_by_scale", x, p}));
    }
  }
}

void compare_runs(const json& b, const json& n, const CompareOptions& o, CompareReport& rep) {
  const json mb = b.value("manifest", json::object()), mn = n.value("manifest", json::object());
  const std::string scb = mb.value("scenario", ""), scn = mn.value("scenario", "");
  if (scb != scn) {
    throw InputError("the two runs are of different scenarios: BASE '" + scb + "', NEW '" + scn +
                     "'");
  }
  for (const char* k : {"seed", "scale", "predict_every_s"}) {
    if (mb.value(k, json()) != mn.value(k, json())) {
      rep.notes.push_back(std::string(k) + " differs: BASE " + mb.value(k, json()).dump() +
                          ", NEW " + mn.value(k, json()).dump());
    }
  }
  const std::string pb = mb.value("predictor", "?"), pn = mn.value("predictor", "?");
  const std::string pred = pb == pn ? pb : pb + " -> " + pn;
  Comparer c(o, rep);
  c.group("overall", pred, b.at("overall"), n.at("overall"), false);
  c.plausibility("overall", pred, b.value("plausibility", json::object()),
                 n.value("plausibility", json::object()));
  for (const auto& [section, label] : {std::pair<const char*, const char*>{"by_class", "class"},
                                       {"by_maneuver", "maneuver"},
                                       {"by_history", "seen"}}) {
    const json gb = b.value(section, json::object()), gn = n.value(section, json::object());
    std::set<std::string> keys;
    for (const auto& [k, v] : gb.items()) keys.insert(k);
    for (const auto& [k, v] : gn.items()) keys.insert(k);
    for (const auto& k : keys) {
      if (!gb.contains(k) || !gn.contains(k)) {
        rep.notes.push_back(std::string(label) + " " + k + " has forecasts only in " +
                            (gb.contains(k) ? "BASE" : "NEW") + "; not compared");
        continue;
      }
      c.group(std::string(label) + " " + k, pred, gb[k], gn[k], false);
    }
  }
  c.realism(pred, mb.value("drive_realism", json()), mn.value("drive_realism", json()));
}

std::string fmt(const std::optional<double>& v, bool integer) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), integer ? "%.0f" : "%.3f", *v);
  return buf;
}

}  // namespace

LoadedResult load_result(const std::string& path) {
  fs::path file = path;
  LoadedResult r;
  if (fs::is_directory(file)) {
    if (fs::is_regular_file(file / "summary.json")) {
      file /= "summary.json";
    } else if (fs::is_regular_file(file / "metrics.json")) {
      file /= "metrics.json";
    } else {
      throw InputError(path + ": neither summary.json (a suite) nor metrics.json (a run) is here");
    }
  } else if (!fs::is_regular_file(file)) {
    throw InputError(path + ": no such run or suite folder");
  }
  r.file = file.string();
  std::ifstream in(file);
  try {
    r.doc = json::parse(in);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    throw InputError(r.file + ": not valid JSON (" + e.what() + ")");
  }
  if (r.doc.is_object() && r.doc.value("format", "") == "lgt-suite-summary/1") {
    r.kind = ResultKind::kSuite;
  } else if (r.doc.is_object() && r.doc.contains("overall") && r.doc["overall"].contains("count")) {
    r.kind = ResultKind::kRun;
  } else {
    throw InputError(r.file + ": neither a suite summary nor a run's metrics.json");
  }
  return r;
}

std::vector<std::string> CompareReport::regressed_metrics() const {
  std::vector<std::string> out;
  std::vector<std::string> order = {"failed runs", "n"};
  for (const auto& m : suite_metrics()) order.emplace_back(m.label);
  for (const auto& m : plausibility_metrics()) order.emplace_back(m.label);
  for (const auto& label : order) {
    for (const auto& r : rows) {
      if (r.metric == label && r.verdict == Verdict::kWorse) {
        out.push_back(label);
        break;
      }
    }
  }
  return out;
}

bool CompareReport::regression() const { return !regressed_metrics().empty(); }

CompareReport compare_results(const LoadedResult& base, const LoadedResult& now,
                              const CompareOptions& options) {
  if (base.kind != now.kind) {
    const auto name = [](ResultKind k) { return k == ResultKind::kSuite ? "a suite" : "a run"; };
    throw InputError("cannot compare " + std::string(name(base.kind)) + " (" + base.file +
                     ") with " + name(now.kind) + " (" + now.file + ")");
  }
  CompareReport rep;
  rep.kind = base.kind;
  try {
    if (base.kind == ResultKind::kSuite) {
      compare_suites(base.doc, now.doc, options, rep);
    } else {
      compare_runs(base.doc, now.doc, options, rep);
    }
  } catch (const json::exception& e) {
    throw InputError("malformed result file (" + std::string(e.what()) + "): " + base.file +
                     " or " + now.file);
  }
  return rep;
}

std::string format_report(const CompareReport& rep, const CompareOptions& o,
                          const std::string& base_name, const std::string& new_name) {
  std::ostringstream os;
  os << "BASE " << base_name << "\nNEW  " << new_name << "\n";
  os << "A change counts when it exceeds both " << o.tolerance * 100.0 << "% of BASE and "
     << o.abs_tolerance << " absolute; lower is better.\n\n";
  std::size_t w_scope = 5, w_pred = 9;
  for (const auto& r : rep.rows) {
    w_scope = std::max(w_scope, r.scope.size());
    w_pred = std::max(w_pred, r.predictor.size());
  }
  char line[512];
  std::snprintf(line, sizeof(line), "%-*s  %-*s  %-11s %10s %10s  %-20s %s\n",
                static_cast<int>(w_scope), "scope", static_cast<int>(w_pred), "predictor", "metric",
                "base", "new", "change", "");
  os << line;
  int worse = 0, better = 0, within = 0;
  std::string last_group;
  for (const auto& r : rep.rows) {
    const bool integer = r.metric == "n" || r.metric == "failed runs";
    std::string change, mark;
    if (r.base && r.now && *r.base != *r.now) {
      char buf[64];
      const double d = *r.now - *r.base;
      if (integer) {
        std::snprintf(buf, sizeof(buf), "%+.0f", d);
      } else if (*r.base != 0.0) {
        std::snprintf(buf, sizeof(buf), "%+.3f (%+.1f%%)", d, 100.0 * d / std::abs(*r.base));
      } else {
        std::snprintf(buf, sizeof(buf), "%+.3f", d);
      }
      change = buf;
    }
    const bool count_row = r.metric == "n" && r.verdict != Verdict::kWorse;
    switch (count_row ? Verdict::kEqual : r.verdict) {
      case Verdict::kWorse:
        mark = "WORSE", ++worse;
        break;
      case Verdict::kBetter:
        mark = "better", ++better;
        break;
      case Verdict::kWithin:
        mark = "~ within tolerance", ++within;
        break;
      case Verdict::kAdded:
        mark = "new in NEW";
        break;
      case Verdict::kEqual:
        mark = integer || !r.base ? "" : "=";
        break;
    }
    if (count_row && r.base != r.now) mark = "(count differs)";
    const std::string group = r.scope + "|" + r.predictor;
    const bool first = group != last_group;
    last_group = group;
    std::snprintf(line, sizeof(line), "%-*s  %-*s  %-11s %10s %10s  %-20s %s\n",
                  static_cast<int>(w_scope), first ? r.scope.c_str() : "", static_cast<int>(w_pred),
                  first ? r.predictor.c_str() : "", r.metric.c_str(), fmt(r.base, integer).c_str(),
                  fmt(r.now, integer).c_str(), change.c_str(), mark.c_str());
    os << line;
  }
  for (const auto& n : rep.notes) os << "note: " << n << "\n";
  const auto regressed = rep.regressed_metrics();
  if (regressed.empty()) {
    os << "\nno regression: " << better << " better, " << within << " within tolerance, 0 worse\n";
  } else {
    // The first few places keep the line readable; the table above has all of them.
    std::string where;
    int listed = 0;
    for (const auto& r : rep.rows) {
      if (r.verdict != Verdict::kWorse || ++listed > 6) continue;
      where += (where.empty() ? "" : ", ") + r.scope + "/" + r.predictor + " " + r.metric;
    }
    if (listed > 6) where += " and " + std::to_string(listed - 6) + " more";
    std::string names;
    for (const auto& m : regressed) names += (names.empty() ? "" : ", ") + m;
    os << "\nREGRESSION in " << names << " (" << worse << " worse, " << better << " better; "
       << where << ")\n";
  }
  return os.str();
}

}  // namespace lgt::scenarios
