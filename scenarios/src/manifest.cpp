#include "lgt/scenarios/manifest.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "json_lines.h"
#include "lgt/maps/error.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;
using internal::join;
using internal::JsonLineIndex;
using internal::type_name;
using nlohmann::json;

const std::vector<std::string> kKeys = {
    "name",  "description",     "scenarios",   "seeds",      "scales", "predictors",
    "end_s", "predict_every_s", "drive_share", "drive_mode", "events"};
const std::vector<std::string> kRequired = {"name", "scenarios", "seeds", "predictors"};

std::string display_key(const std::string& pointer) {
  // "/seeds/1" -> "seeds[1]"; "" -> "(top level)".
  if (pointer.empty()) return "(top level)";
  std::string out;
  std::size_t i = 1;
  bool first = true;
  while (i <= pointer.size()) {
    const std::size_t j = std::min(pointer.find('/', i), pointer.size());
    const std::string tok = pointer.substr(i, j - i);
    const bool index = !tok.empty() && std::all_of(tok.begin(), tok.end(), ::isdigit);
    out += index && !first ? "[" + tok + "]" : (first ? "" : ".") + tok;
    first = false;
    i = j + 1;
  }
  return out;
}

}  // namespace

std::string torchscript_display_name(const std::string& file) {
  std::string stem = fs::path(file).stem().string();
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') c = '_';
  }
  return "ts_" + (stem.empty() ? std::string("model") : stem);
}

std::string predictor_argument(const SuiteManifest& m, const std::string& predictor) {
  const auto it = m.torchscript.find(predictor);
  return it == m.torchscript.end() ? predictor : kTorchScriptPrefix + it->second;
}

namespace {

class Checker {
 public:
  Checker(const std::string& text, const std::string& path, const ManifestOptions& options)
      : text_(text), path_(path), opt_(options) {}

  std::vector<ManifestProblem> run(SuiteManifest* out) {
    out->path = path_;
    json doc;
    std::vector<internal::JsonProblem> parsed;
    const bool ok = internal::parse_checked(text_, &doc, &parsed);
    for (const auto& p : parsed) problems_.push_back({p.line, p.key, p.message});
    if (!ok) return problems_;
    lines_.emplace(text_);
    if (!doc.is_object()) {
      add("", "a manifest is a JSON object {\"name\": ..., \"scenarios\": [...], ...}, got " +
                  type_name(doc));
      return problems_;
    }
    for (const auto& [key, value] : doc.items()) {
      if (std::find(kKeys.begin(), kKeys.end(), key) != kKeys.end()) continue;
      add("/" + internal::pointer_token(key),
          "unknown key" + internal::did_you_mean(key, kKeys) + "; known keys: " + join(kKeys));
    }
    for (const auto& k : kRequired) {
      if (!doc.contains(k)) add("", "required key '" + k + "' is missing");
    }
    if (doc.contains("name")) out->name = name(doc["name"]);
    if (doc.contains("description")) {
      if (doc["description"].is_string()) {
        out->description = doc["description"].get<std::string>();
      } else {
        add("/description", "expected a string, got " + type_name(doc["description"]));
      }
    }
    if (doc.contains("scenarios")) out->scenarios = scenarios(doc["scenarios"]);
    if (doc.contains("seeds")) out->seeds = seeds(doc["seeds"]);
    if (doc.contains("scales")) out->scales = scales(doc["scales"], "/scales");
    // Bounds that keep every run possible: beyond them each run would fail or never end.
    if (doc.contains("predictors")) {
      out->predictors = predictors(doc["predictors"]);
      out->torchscript = torchscript_;
    }
    if (doc.contains("end_s")) out->end_s = positive(doc["end_s"], "/end_s", 0.0, kMaxEndS);
    if (doc.contains("predict_every_s")) {
      out->predict_every_s = positive(doc["predict_every_s"], "/predict_every_s", kMinPredictEveryS,
                                      kMaxPredictEveryS);
    }
    if (doc.contains("drive_share")) {
      out->drive_share = positive(doc["drive_share"], "/drive_share", 0.0, 1.0);
    }
    if (doc.contains("drive_mode")) {
      const json& v = doc["drive_mode"];
      if (!v.is_string() || (v != "replay" && v != "follow")) {
        add("/drive_mode", "expected \"replay\" or \"follow\", got " + v.dump());
      } else {
        out->drive_mode = v.get<std::string>();
      }
    }
    if (doc.contains("events")) out->events = events(doc["events"], *out);
    return problems_;
  }

 private:
  std::map<std::string, std::string> torchscript_;  // display name -> .pt file

  void add(const std::string& pointer, const std::string& message) {
    problems_.push_back({lines_ ? lines_->line_of(pointer) : 0, pointer, message});
  }

  // {"<scenario name>": "<events file>"}: the files relative to the manifest's folder, the
  // names those of the manifest's scenarios.
  std::map<std::string, std::string> events(const json& v, const SuiteManifest& m) {
    std::map<std::string, std::string> out;
    if (!v.is_object()) {
      add("/events",
          "expected an object {\"<scenario name>\": \"<events file>\"}, got " + type_name(v));
      return out;
    }
    const fs::path base = path_.empty() ? fs::path() : fs::path(path_).parent_path();
    std::vector<std::string> names;
    for (const auto& s : m.scenarios) names.push_back(s.name);
    for (const auto& [name, file] : v.items()) {
      const std::string key = "/events/" + internal::pointer_token(name);
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        add(key, "no scenario '" + name + "' in this manifest" +
                     internal::did_you_mean(name, names) +
                     (names.empty() ? "" : "; its scenarios: " + join(names)));
        continue;
      }
      if (!file.is_string() || file.get<std::string>().empty()) {
        add(key, "expected the path of an events file, got " + file.dump());
        continue;
      }
      const fs::path f = fs::path(file.get<std::string>()).is_absolute()
                             ? fs::path(file.get<std::string>())
                             : base / file.get<std::string>();
      if (opt_.check_files && !fs::is_regular_file(f)) {
        add(key, "events file not found: " + f.string());
        continue;
      }
      out[name] = f.string();
    }
    return out;
  }

  // A non-empty list; else a problem and false.
  bool non_empty_list(const json& v, const std::string& ptr, const std::string& what) {
    if (!v.is_array()) {
      add(ptr, "expected a list of " + what + ", got " + type_name(v));
      return false;
    }
    if (v.empty()) {
      add(ptr, "the list is empty: give at least one of " + what);
      return false;
    }
    return true;
  }

  std::string name(const json& v) {
    if (!v.is_string()) {
      add("/name", "expected a string, got " + type_name(v));
      return {};
    }
    std::string s = v.get<std::string>();
    const bool ok = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok) add("/name", "'" + s + "' is not a name (letters, digits, '_', '-', '.')");
    return s;
  }

  std::vector<ScenarioRef> scenarios(const json& v) {
    std::vector<ScenarioRef> out;
    if (!non_empty_list(v, "/scenarios", "scenarios (bundled names or .sumocfg paths)")) return out;
    const fs::path base = path_.empty() ? fs::path() : fs::path(path_).parent_path();
    std::set<std::string> seen;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string ptr = "/scenarios/" + std::to_string(i);
      if (!v[i].is_string() || v[i].get<std::string>().empty()) {
        add(ptr, "expected a scenario name or .sumocfg path, got " +
                     (v[i].is_string() ? std::string("an empty string") : type_name(v[i])));
        continue;
      }
      ScenarioRef ref;
      ref.entry = v[i].get<std::string>();
      const bool is_path =
          ref.entry.find('/') != std::string::npos || fs::path(ref.entry).extension() == ".sumocfg";
      fs::path file;
      if (is_path) {
        file = fs::path(ref.entry).is_absolute() ? fs::path(ref.entry) : base / ref.entry;
      } else {
        file = fs::path(opt_.bundled_dir) / ref.entry / (ref.entry + ".sumocfg");
      }
      ref.sumocfg = file.lexically_normal().string();
      ref.name = file.stem().string();
      if (opt_.check_files && !fs::is_regular_file(file)) {
        add(ptr, is_path ? "scenario file '" + ref.sumocfg + "' not found"
                         : "no bundled scenario '" + ref.entry + "' (looked for " + ref.sumocfg +
                               "); a path needs a '/' or the .sumocfg extension");
        continue;
      }
      if (is_path && fs::path(ref.entry).extension() != ".sumocfg") {
        add(ptr, "'" + ref.entry + "' is not a .sumocfg file");
        continue;
      }
      if (!seen.insert(ref.name).second) {
        add(ptr, "scenario name '" + ref.name + "' appears twice (names key the summary)");
        continue;
      }
      out.push_back(ref);
    }
    return out;
  }

  std::vector<int> seeds(const json& v) {
    std::vector<int> out;
    if (!non_empty_list(v, "/seeds", "integer seeds")) return out;
    std::set<long long> seen;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string ptr = "/seeds/" + std::to_string(i);
      if (!v[i].is_number_integer()) {
        add(ptr, "a seed is an integer >= 0, got " + type_name(v[i]) + " (" + v[i].dump() + ")");
        continue;
      }
      const long long s = v[i].get<long long>();
      if (s < 0 || s > std::numeric_limits<int>::max()) {
        add(ptr, "seed " + std::to_string(s) + " is outside 0 .. 2147483647");
      } else if (!seen.insert(s).second) {
        add(ptr, "seed " + std::to_string(s) + " appears twice");
      } else {
        out.push_back(static_cast<int>(s));
      }
    }
    return out;
  }

  std::vector<double> scales(const json& v, const std::string& key) {
    std::vector<double> out;
    if (!non_empty_list(v, key, "positive demand scales")) return out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string ptr = key + "/" + std::to_string(i);
      const auto s = positive(v[i], ptr, 0.0, kMaxScale);
      if (!s) continue;
      if (std::find(out.begin(), out.end(), *s) != out.end()) {
        add(ptr, "scale " + format_scale(*s) + " appears twice");
      } else {
        out.push_back(*s);
      }
    }
    return out;
  }

  std::vector<std::string> predictors(const json& v) {
    std::vector<std::string> out;
    if (!non_empty_list(v, "/predictors", "predictor names")) return out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string ptr = "/predictors/" + std::to_string(i);
      if (!v[i].is_string()) {
        add(ptr, "expected a predictor name, got " + type_name(v[i]));
        continue;
      }
      std::string p = v[i].get<std::string>();
      const auto& known = opt_.known_predictors;
      if (p.rfind(kTorchScriptPrefix, 0) == 0) {
        // Your own model: named after its file in ids and tables, passed on as the file.
        const std::string file = p.substr(std::string(kTorchScriptPrefix).size());
        if (file.empty()) {
          add(ptr, "torchscript: needs a file, e.g. \"torchscript:models/mine.pt\"");
          continue;
        }
        const fs::path base = path_.empty() ? fs::path() : fs::path(path_).parent_path();
        const fs::path f = fs::path(file).is_absolute() ? fs::path(file) : base / file;
        if (opt_.check_files && !fs::is_regular_file(f)) {
          add(ptr, "TorchScript file not found: " + f.string());
          continue;
        }
        p = torchscript_display_name(file);
        if (std::find(out.begin(), out.end(), p) != out.end()) {
          add(ptr, "two TorchScript models are both named '" + p + "' (by their file names)");
          continue;
        }
        out.push_back(p);
        torchscript_[p] = fs::absolute(f).lexically_normal().string();
        continue;
      }
      if (!known.empty() && std::find(known.begin(), known.end(), p) == known.end()) {
        add(ptr, "unknown predictor '" + p + "' (choose " + join(known) + ")");
      } else if (std::find(out.begin(), out.end(), p) != out.end()) {
        add(ptr, "predictor '" + p + "' appears twice");
      } else {
        out.push_back(p);
      }
    }
    return out;
  }

  // A number in (0, hi], or in [lo, hi] when lo > 0.
  std::optional<double> positive(const json& v, const std::string& ptr, double lo, double hi) {
    if (!v.is_number()) {
      add(ptr, "expected a positive number, got " + type_name(v));
      return std::nullopt;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || d <= 0.0) {
      add(ptr, "expected a positive number, got " + v.dump());
      return std::nullopt;
    }
    if (d < lo || d > hi) {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "%s is outside %s%g, %g]", v.dump().c_str(),
                    lo > 0.0 ? "[" : "(", lo, hi);
      add(ptr, buf);
      return std::nullopt;
    }
    return d;
  }

  const std::string& text_;
  const std::string& path_;
  const ManifestOptions& opt_;
  std::optional<JsonLineIndex> lines_;
  std::vector<ManifestProblem> problems_;
};

std::string problems_message(const std::string& file, const std::vector<ManifestProblem>& ps) {
  if (ps.size() == 1) return format_problem(file, ps[0]);
  std::string msg = file + ": " + std::to_string(ps.size()) + " problems in the suite manifest:";
  for (const auto& p : ps) msg += "\n  " + format_problem(file, p);
  return msg;
}

}  // namespace

std::string format_problem(const std::string& file, const ManifestProblem& p) {
  std::string s = file.empty() ? std::string("<manifest>") : file;
  if (p.line > 0) s += ":" + std::to_string(p.line);
  s += ": ";
  if (!p.key.empty()) s += "key '" + display_key(p.key) + "': ";
  return s + p.message;
}

std::vector<ManifestProblem> check_manifest(const std::string& text, const std::string& path,
                                            const ManifestOptions& options, SuiteManifest* out) {
  SuiteManifest scratch;
  auto problems = Checker(text, path, options).run(out ? out : &scratch);
  // In file order, as an editor would walk them (ties keep the order they were found in).
  std::stable_sort(
      problems.begin(), problems.end(),
      [](const ManifestProblem& a, const ManifestProblem& b) { return a.line < b.line; });
  return problems;
}

SuiteManifest parse_manifest(const std::string& text, const std::string& path,
                             const ManifestOptions& options) {
  SuiteManifest m;
  const auto problems = check_manifest(text, path, options, &m);
  if (!problems.empty()) throw InputError(problems_message(path, problems));
  return m;
}

SuiteManifest load_manifest(const std::string& path, const ManifestOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the suite manifest");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_manifest(ss.str(), path, options);
}

std::vector<double> parse_scale_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  int n = 0;
  while (std::getline(ss, item, ',')) {
    ++n;
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v) || v <= 0.0 ||
        v > kMaxScale) {
      throw InputError("--scale: item " + std::to_string(n) + " '" + item +
                       "' is not a number in (0, 100] (expected e.g. 0.5,1,2)");
    }
    if (std::find(out.begin(), out.end(), v) != out.end()) {
      throw InputError("--scale: scale '" + item + "' appears twice");
    }
    out.push_back(v);
  }
  if (out.empty() || (!text.empty() && text.back() == ',')) {
    throw InputError("--scale: '" + text + "' is not a comma-separated list of scales");
  }
  return out;
}

std::string format_scale(double scale) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", scale);
  return buf;
}

}  // namespace lgt::scenarios
