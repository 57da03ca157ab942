// Suite manifests: good ones parse; bad ones are rejected naming the key and the line, and
// every problem is reported, not only the first.
#include "lgt/scenarios/manifest.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "lgt/maps/error.h"
#include "lgt/scenarios/suite.h"

namespace sc = lgt::scenarios;
namespace fs = std::filesystem;

namespace {

sc::ManifestOptions options() {
  sc::ManifestOptions o;
  o.bundled_dir = std::string(LGT_SOURCE_DIR) + "/scenarios";
  o.known_predictors = {"lgt", "lane", "cv"};
  return o;
}

// The problems of `text`, as check_manifest finds them (manifest in the working directory).
std::vector<sc::ManifestProblem> problems(const std::string& text) {
  sc::SuiteManifest m;
  return sc::check_manifest(text, "suite.json", options(), &m);
}

// The error message parse_manifest throws for `text`.
std::string error_of(const std::string& text) {
  try {
    sc::parse_manifest(text, "suite.json", options());
  } catch (const lgt::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"({
  "name": "mini",
  "scenarios": ["ci_small", "roundabout"],
  "seeds": [1, 2],
  "scales": [0.5, 1],
  "predictors": ["lane", "cv"],
  "end_s": 60,
  "predict_every_s": 2
})";

}  // namespace

TEST(Manifest, GoodManifestParses) {
  const sc::SuiteManifest m = sc::parse_manifest(kGood, "suite.json", options());
  EXPECT_EQ(m.name, "mini");
  ASSERT_EQ(m.scenarios.size(), 2u);
  EXPECT_EQ(m.scenarios[0].name, "ci_small");
  EXPECT_TRUE(fs::is_regular_file(m.scenarios[0].sumocfg)) << m.scenarios[0].sumocfg;
  EXPECT_EQ(m.seeds, (std::vector<int>{1, 2}));
  EXPECT_EQ(m.scales, (std::vector<double>{0.5, 1.0}));
  EXPECT_EQ(m.predictors, (std::vector<std::string>{"lane", "cv"}));
  ASSERT_TRUE(m.end_s.has_value());
  EXPECT_DOUBLE_EQ(*m.end_s, 60.0);
  EXPECT_DOUBLE_EQ(m.predict_every_s.value_or(0), 2.0);
}

TEST(Manifest, ScalesDefaultToOne) {
  const auto m = sc::parse_manifest(
      R"({"name": "x", "scenarios": ["ci_small"], "seeds": [1], "predictors": ["cv"]})", "",
      options());
  EXPECT_EQ(m.scales, std::vector<double>{1.0});
  EXPECT_FALSE(m.end_s.has_value());
}

TEST(Manifest, BundledSuitesParse) {
  for (const char* name : {"default", "ci"}) {
    const std::string path = std::string(LGT_SOURCE_DIR) + "/scenarios/suites/" + name + ".json";
    EXPECT_NO_THROW(sc::load_manifest(path, options())) << path;
  }
  const auto m =
      sc::load_manifest(std::string(LGT_SOURCE_DIR) + "/scenarios/suites/default.json", options());
  for (const auto& s : m.scenarios) EXPECT_NE(s.name, "straight_road");
}

TEST(Manifest, PathsAreRelativeToTheManifest) {
  const fs::path dir = fs::temp_directory_path() / "lgt_manifest_test";
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "town.sumocfg") << "<configuration/>\n";
  std::ofstream(dir / "suite.json")
      << R"({"name": "own", "scenarios": ["mine/town.sumocfg"], "seeds": [3], "predictors": ["lane"]})";
  const auto m = sc::load_manifest((dir / "suite.json").string(), options());
  ASSERT_EQ(m.scenarios.size(), 1u);
  EXPECT_EQ(m.scenarios[0].name, "town");
  EXPECT_EQ(fs::path(m.scenarios[0].sumocfg), (dir / "mine" / "town.sumocfg").lexically_normal());
  fs::remove_all(dir);
}

TEST(Manifest, SyntaxErrorNamesLineAndKey) {
  // Line 3 lacks the comma after the seeds list.
  const std::string msg =
      error_of("{\n  \"name\": \"x\",\n  \"seeds\": [1, 2]\n  \"predictors\": []\n}");
  EXPECT_NE(msg.find("suite.json:4:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("JSON syntax error"), std::string::npos) << msg;
  EXPECT_NE(msg.find("seeds"), std::string::npos) << msg;
}

TEST(Manifest, ANumberBeyondDoubleIsAProblemWithItsLine) {
  // Found by fuzz_manifest: nlohmann's parser throws out_of_range (not parse_error) for
  // 1e999, which escaped as an internal error.
  const std::string msg = error_of("{\n  \"name\": \"x\",\n  \"seeds\": [222e99999]\n}");
  EXPECT_NE(msg.find("suite.json:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("222e99999"), std::string::npos) << msg;
  EXPECT_NE(msg.find("beyond the range"), std::string::npos) << msg;
}

TEST(Manifest, UnknownKeyNamesKeyLineAndSuggestion) {
  const auto ps = problems(
      "{\n  \"name\": \"x\",\n  \"scenarios\": [\"ci_small\"],\n  \"seed\": [1],\n"
      "  \"predictors\": [\"lane\"]\n}");
  // "seed" is unknown (line 4) and the required "seeds" is missing (the object, line 1):
  // both reported, in line order.
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].line, 1);
  EXPECT_NE(ps[0].message.find("'seeds' is missing"), std::string::npos) << ps[0].message;
  EXPECT_EQ(ps[1].line, 4);
  EXPECT_EQ(ps[1].key, "/seed");
  EXPECT_NE(ps[1].message.find("did you mean 'seeds'"), std::string::npos) << ps[1].message;
}

TEST(Manifest, WrongTypesEmptyListsAndBadElementsAllReported) {
  const std::string text =
      "{\n"
      "  \"name\": \"x\",\n"                      // 2
      "  \"scenarios\": [\"ci_small\",\n"         // 3
      "                \"no_such_scenario\"],\n"  // 4
      "  \"seeds\": [1, 2.5, \"3\", 1],\n"        // 5
      "  \"scales\": [],\n"                       // 6
      "  \"predictors\": [\"lane\",\n"            // 7
      "                 \"kalman\"],\n"           // 8
      "  \"end_s\": \"60\"\n"                     // 9
      "}\n";
  const auto ps = problems(text);
  std::map<std::string, int> line_of;
  for (const auto& p : ps) line_of[p.key] = p.line;
  EXPECT_EQ(line_of["/scenarios/1"], 4);
  EXPECT_EQ(line_of["/seeds/1"], 5);  // 2.5 is not an integer
  EXPECT_EQ(line_of["/seeds/2"], 5);  // "3" is a string
  EXPECT_EQ(line_of["/seeds/3"], 5);  // 1 twice
  EXPECT_EQ(line_of["/scales"], 6);   // empty
  EXPECT_EQ(line_of["/predictors/1"], 8);
  EXPECT_EQ(line_of["/end_s"], 9);
  EXPECT_EQ(ps.size(), 7u);
  const std::string msg = error_of(text);
  EXPECT_NE(msg.find("7 problems"), std::string::npos) << msg;
  EXPECT_NE(msg.find("suite.json:8: key 'predictors[1]': unknown predictor 'kalman'"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("suite.json:4: key 'scenarios[1]': no bundled scenario 'no_such_scenario'"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("suite.json:6: key 'scales': the list is empty"), std::string::npos) << msg;
}

TEST(Manifest, MissingScenarioFileNamesThePath) {
  const auto ps = problems(
      R"({"name": "x", "scenarios": ["nets/gone.sumocfg"], "seeds": [1], "predictors": ["cv"]})");
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps[0].line, 1);
  EXPECT_EQ(ps[0].key, "/scenarios/0");
  EXPECT_NE(ps[0].message.find("nets/gone.sumocfg"), std::string::npos) << ps[0].message;
}

TEST(Manifest, TopLevelMustBeAnObjectAndNamesAreChecked) {
  EXPECT_NE(error_of("[1, 2]").find("a manifest is a JSON object"), std::string::npos);
  const auto ps = problems(
      "{\"name\": \"bad name/x\",\n \"scenarios\": [\"ci_small\", \"ci_small\"],\n"
      " \"seeds\": [-1], \"predictors\": [\"cv\"], \"scales\": [0]}");
  ASSERT_EQ(ps.size(), 4u);
  EXPECT_EQ(ps[0].key, "/name");
  EXPECT_EQ(ps[1].key, "/scenarios/1");  // the same scenario twice
  EXPECT_EQ(ps[1].line, 2);
  EXPECT_EQ(ps[2].key, "/seeds/0");
  EXPECT_EQ(ps[3].key, "/scales/0");
  EXPECT_EQ(ps[3].line, 3);
}

// Issue 11.11: a repeated key kept only its last value; values that pass "positive" but make
// every run fail or never end are bounded; trailing text after the object is an error.
TEST(Manifest, DuplicateKeysTrailingGarbageAndAbsurdValuesAreErrors) {
  const std::string good = kGood;
  const std::string dup = "{\n  \"end_s\": 5,\n" + good.substr(1);
  const std::string msg = error_of(dup);
  EXPECT_NE(msg.find("key 'end_s' appears twice"), std::string::npos) << msg;
  EXPECT_NE(error_of(good + "\n}garbage"), "");
  EXPECT_NE(error_of(good + " {}"), "");
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"end_s", "1e308"},
                                   {"predict_every_s", "1e-300"},
                                   {"predict_every_s", "1e9"}}) {
    std::string t = good;
    const auto at = t.find("\"" + key + "\": ") + key.size() + 4;
    t.replace(at, t.find_first_of(",\n}", at) - at, value);
    const std::string m = error_of(t);
    EXPECT_NE(m.find("is outside"), std::string::npos) << key << "=" << value << ": " << m;
  }
  EXPECT_THROW(sc::parse_scale_list("1,1e9"), lgt::InputError);
}

TEST(Manifest, ScaleList) {
  EXPECT_EQ(sc::parse_scale_list("0.5,1,2"), (std::vector<double>{0.5, 1.0, 2.0}));
  EXPECT_THROW(sc::parse_scale_list("0.5,,2"), lgt::InputError);
  EXPECT_THROW(sc::parse_scale_list("1,-2"), lgt::InputError);
  EXPECT_THROW(sc::parse_scale_list("1,x"), lgt::InputError);
  EXPECT_THROW(sc::parse_scale_list("1,1"), lgt::InputError);
  EXPECT_THROW(sc::parse_scale_list("1,"), lgt::InputError);
  EXPECT_EQ(sc::format_scale(0.5), "0.5");
  EXPECT_EQ(sc::format_scale(2.0), "2");
}

// Issue 13.5: a suite can have the predictor drive a share of the traffic; each run gets
// the drive options, and a bad mode or share is a problem on its line.
TEST(Manifest, DriveSettingsReachEveryRun) {
  const std::string text = R"({
  "name": "driven",
  "scenarios": ["ci_small"],
  "seeds": [1],
  "predictors": ["cv"],
  "drive_share": 0.2,
  "drive_mode": "follow"
})";
  const sc::SuiteManifest m = sc::parse_manifest(text, "suite.json", options());
  ASSERT_TRUE(m.drive_share.has_value());
  EXPECT_DOUBLE_EQ(*m.drive_share, 0.2);
  EXPECT_EQ(m.drive_mode.value_or(""), "follow");
  const auto args = sc::run_arguments(m, sc::plan_runs(m).at(0), "out/x", 1);
  const auto has = [&](const std::string& flag, const std::string& value) {
    for (std::size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == flag && args[i + 1] == value) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("--drive-mode", "follow"));
  EXPECT_TRUE(has("--drive-share", "0.20000000000000001"));

  std::string bad = text;
  bad.replace(bad.find("\"follow\""), 8, "\"steer\"");
  bad.replace(bad.find("0.2,"), 3, "1.5");
  const auto ps = problems(bad);
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].key, "/drive_share");
  EXPECT_EQ(ps[0].line, 6);
  EXPECT_EQ(ps[1].key, "/drive_mode");
  EXPECT_EQ(ps[1].line, 7);
  EXPECT_NE(ps[1].message.find("\"steer\""), std::string::npos) << ps[1].message;
}

// Issue 13.5: scripted events per scenario reach that scenario's runs only; a name that
// is not one of the manifest's scenarios and a missing file are problems with their lines.
TEST(Manifest, EventsFilesReachTheirScenariosRuns) {
  const std::string events = std::string(LGT_SOURCE_DIR) + "/scenarios/default/events.json";
  const std::string text = R"({
  "name": "events",
  "scenarios": ["default", "ci_small"],
  "seeds": [1],
  "predictors": ["cv"],
  "events": {"default": ")" +
                           events + R"("}
})";
  const sc::SuiteManifest m = sc::parse_manifest(text, "suite.json", options());
  ASSERT_EQ(m.events.size(), 1u);
  EXPECT_EQ(m.events.at("default"), events);
  const auto plan = sc::plan_runs(m);
  ASSERT_EQ(plan.size(), 2u);
  for (const auto& run : plan) {
    const auto args = sc::run_arguments(m, run, "out/x", 1);
    const auto it = std::find(args.begin(), args.end(), "--events");
    if (run.scenario == "default") {
      ASSERT_NE(it, args.end());
      EXPECT_EQ(*(it + 1), events);
    } else {
      EXPECT_EQ(it, args.end()) << run.id;
    }
  }

  const auto ps = problems(R"({
  "name": "events",
  "scenarios": ["default"],
  "seeds": [1],
  "predictors": ["cv"],
  "events": {"defualt": "events.json",
             "default": "no_such_events.json"}
})");
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_EQ(ps[0].key, "/events/defualt");
  EXPECT_EQ(ps[0].line, 6);
  EXPECT_NE(ps[0].message.find("did you mean 'default'"), std::string::npos) << ps[0].message;
  EXPECT_EQ(ps[1].key, "/events/default");
  EXPECT_EQ(ps[1].line, 7);
  EXPECT_NE(ps[1].message.find("events file not found"), std::string::npos) << ps[1].message;
  EXPECT_EQ(problems(R"({"name": "e", "scenarios": ["default"], "seeds": [1],
    "predictors": ["cv"], "events": ["events.json"]})")
                .at(0)
                .key,
            "/events");
}

// Issue 14: "torchscript:FILE" predictors are named ts_<stem>, passed on as the absolute
// file, and a missing file, an empty one or two files of one stem are problems.
TEST(Manifest, TorchScriptEntriesAreNamedAfterTheirFile) {
  const std::string events = std::string(LGT_SOURCE_DIR) + "/scenarios/default/events.json";
  const std::string text = R"({"name": "ts", "scenarios": ["ci_small"], "seeds": [1],
    "predictors": ["cv", "torchscript:)" +
                           events + R"("]})";
  const sc::SuiteManifest m = sc::parse_manifest(text, "suite.json", options());
  ASSERT_EQ(m.predictors, (std::vector<std::string>{"cv", "ts_events"}));
  EXPECT_EQ(sc::predictor_argument(m, "cv"), "cv");
  EXPECT_EQ(sc::predictor_argument(m, "ts_events"), "torchscript:" + events);
  EXPECT_EQ(sc::plan_runs(m).at(1).id, "ci_small-ts_events-s1-x1");
  EXPECT_EQ(sc::torchscript_display_name("dir/my model-v2.pt"), "ts_my_model_v2");

  const auto ps = problems(R"({"name": "ts", "scenarios": ["ci_small"], "seeds": [1],
    "predictors": ["torchscript:", "torchscript:nowhere/x.pt",
                   "torchscript:)" +
                           events + R"(", "torchscript:)" + events + R"("]})");
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[0].key, "/predictors/0");
  EXPECT_NE(ps[0].message.find("needs a file"), std::string::npos) << ps[0].message;
  EXPECT_EQ(ps[1].key, "/predictors/1");
  EXPECT_NE(ps[1].message.find("TorchScript file not found"), std::string::npos);
  EXPECT_EQ(ps[2].key, "/predictors/3");
  EXPECT_NE(ps[2].message.find("both named 'ts_events'"), std::string::npos) << ps[2].message;
}
