// Suite manifests: which scenarios, seeds, demand scales and predictors `lgt suite` runs.
//
//   {
//     "name": "default",                        // [A-Za-z0-9_.-]+, names the suite
//     "description": "...",                     // optional, free text
//     "scenarios": ["default", "my/net.sumocfg"],
//     "seeds": [1, 2],                          // SUMO seeds, integers >= 0
//     "scales": [1],                            // optional (default [1]): scales in (0, 100]
//     "predictors": ["lane", "cv", "torchscript:models/mine.pt"],   // your own model: named
//                                               //   ts_<file stem> in ids and tables, the
//                                               //   file relative to the manifest's folder
//     "end_s": 120,                             // optional: stop each run after this (s),
//                                               //   at most 1e7
//     "predict_every_s": 1.0,                   // optional: seconds between prediction ticks,
//                                               //   0.1 to 3600
//     "drive_share": 0.2,                       // optional: the predictor drives this share
//                                               //   of the vehicles, (0, 1] (lgt run
//                                               --drive-share)
//     "drive_mode": "follow",                   // optional: "replay" (default) or "follow"
//     "events": {"default": "events.json"}      // optional: scripted events (lgt run
//                                               //   --events) per scenario name, paths
//                                               //   relative to the manifest's folder
//   }
//
// A scenario entry that ends in ".sumocfg" or contains '/' is a path relative to the
// manifest's folder; any other entry is a bundled scenario name, resolved to
// <bundled_dir>/<name>/<name>.sumocfg. Scenario names (file name without .sumocfg) must be
// unique: they key the summary.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lgt::scenarios {

// Bounds beyond which every run would fail or never end (`lgt run` has the same).
inline constexpr double kMaxScale = 100.0;
inline constexpr double kMaxEndS = 1e7;
inline constexpr double kMinPredictEveryS = 0.1;
inline constexpr double kMaxPredictEveryS = 3600.0;

struct ScenarioRef {
  std::string name;     // "default": the .sumocfg file name without extension
  std::string entry;    // the manifest's text for it
  std::string sumocfg;  // resolved path (relative to the working directory or absolute)
};

struct SuiteManifest {
  std::string path;  // the file it was read from ("" when parsed from text)
  std::string name;
  std::string description;
  std::vector<ScenarioRef> scenarios;
  std::vector<int> seeds;
  std::vector<double> scales{1.0};
  std::vector<std::string> predictors;
  std::optional<double> end_s;
  std::optional<double> predict_every_s;
  std::optional<double> drive_share;
  std::optional<std::string> drive_mode;      // "replay" or "follow"
  std::map<std::string, std::string> events;  // scenario name -> events file (resolved)
  // TorchScript entries of `predictors`: display name (ts_<stem>) -> absolute .pt path.
  std::map<std::string, std::string> torchscript;
};

inline constexpr const char* kTorchScriptPrefix = "torchscript:";
// "ts_mine" for "models/mine.pt" (characters other than letters, digits, '_' and '.' -> '_').
std::string torchscript_display_name(const std::string& file);
// What `lgt run -p` gets for one of the manifest's predictors: the name itself, or
// "torchscript:<absolute file>" for a TorchScript entry.
std::string predictor_argument(const SuiteManifest& m, const std::string& predictor);

struct ManifestOptions {
  std::string bundled_dir;                    // folder of the bundled scenarios
  std::vector<std::string> known_predictors;  // empty: any name is accepted
  bool check_files = true;                    // scenario files must exist
};

// One thing wrong with a manifest, at a 1-based line (0 when unknown).
struct ManifestProblem {
  int line = 0;
  std::string key;      // JSON pointer of the offending value, e.g. "/seeds/1" ("" = whole file)
  std::string message;  // what is wrong
};

// "<file>:<line>: key '<key>': <message>"
std::string format_problem(const std::string& file, const ManifestProblem& p);

// Parses and checks a manifest held in `text`; `path` names it in messages and anchors the
// relative scenario paths (its folder; "" = the working directory). Returns every problem
// found, in line order (a JSON syntax error stops at the first, with its line and column);
// the manifest is filled from whatever parts were valid.
std::vector<ManifestProblem> check_manifest(const std::string& text, const std::string& path,
                                            const ManifestOptions& options, SuiteManifest* out);

// check_manifest on text or a file, throwing lgt::InputError that lists every problem
// (each with file, line and key) when there is any, or when the file cannot be read.
SuiteManifest parse_manifest(const std::string& text, const std::string& path,
                             const ManifestOptions& options);
SuiteManifest load_manifest(const std::string& path, const ManifestOptions& options);

// Parses "0.5,1,2" (as --scale takes it): positive, finite, distinct numbers.
// Throws lgt::InputError naming the bad item.
std::vector<double> parse_scale_list(const std::string& text);

// "0.5", "1", "2": the canonical spelling of a scale in ids, keys and tables.
std::string format_scale(double scale);

}  // namespace lgt::scenarios
