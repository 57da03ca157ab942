// lgt collect: run SUMO scenarios and write LGT training samples as dataset shards.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "commands.h"
#include "lgt/core/resources.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/dataset.h"
#include "run_common.h"

namespace lgt::cli {
namespace {
namespace fs = std::filesystem;

struct CollectArgs {
  std::vector<std::string> scenarios;
  std::vector<int> seeds{1};
  std::vector<double> scales{1.0};
  std::string out = "data/lgt";
  std::vector<std::string> test_scenarios{"roundabout", "lefthand", "random_net"};
  std::vector<int> val_seeds;
  double end_s = -1.0;
  double period_s = 1.0;
  double min_history_s = 1.0;
  bool skip_existing = false;
  bool quiet = false;
  predictor::FeatureOptions features;  // with the lane decoder's candidate paths
};

// A bare name means the bundled scenarios/<name>/<name>.sumocfg.
std::string resolve_scenario(const std::string& s) {
  if (s.size() > 8 && s.rfind(".sumocfg") == s.size() - 8) return s;
  const fs::path p = core::resource_dir() / "scenarios" / s / (s + ".sumocfg");
  if (!fs::exists(p)) {
    throw InputError("collect: no scenario '" + s + "' (looked for " + p.string() + ")");
  }
  return p.string();
}

std::string scale_tag(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", s);
  return buf;
}

int run(const CollectArgs& a) {
  if (a.scenarios.empty()) throw InputError("collect: no scenarios given");
  if (!(a.period_s > 0)) throw InputError("collect: --period must be > 0");
  const std::set<std::string> test(a.test_scenarios.begin(), a.test_scenarios.end());
  const std::set<int> val(a.val_seeds.begin(), a.val_seeds.end());
  std::size_t total = 0, total_dropped = 0;
  const auto t_start = std::chrono::steady_clock::now();
  for (const auto& sc : a.scenarios) {
    const std::string cfg = resolve_scenario(sc);
    const std::string name = scenario_name(cfg);
    for (int seed : a.seeds) {
      for (double scale : a.scales) {
        const std::string sp = test.count(name) ? "test" : val.count(seed) ? "val" : "train";
        const fs::path dir = fs::path(a.out) / sp;
        const fs::path shard = dir / (name + "-s" + std::to_string(seed) + "-x" + scale_tag(scale) +
                                      predictor::kShardExtension);
        if (a.skip_existing && fs::exists(shard)) {
          std::fprintf(stderr, "collect: %s exists, skipped\n", shard.string().c_str());
          continue;
        }
        std::error_code ec;
        fs::create_directories(dir, ec);
        if (ec) throw InputError("collect: cannot create " + dir.string() + ": " + ec.message());

        predictor::CollectRunOptions co;
        co.sumocfg = cfg;
        co.scenario = name;
        co.seed = seed;
        co.scale = scale;
        co.end_s = a.end_s;
        co.collector.features = a.features;
        co.collector.sample_period_s = a.period_s;
        co.collector.min_history_steps =
            std::max(1, static_cast<int>(std::lround(a.min_history_s / 0.1)));
        co.collector.history_capacity = static_cast<std::size_t>(a.features.history_steps);
        co.label = sp;
        co.progress = !a.quiet;
        const predictor::CollectRunResult run = predictor::collect_run(co);
        const auto& samples = run.samples;
        predictor::write_shard(shard.string(), samples, a.features, sp);
        total += samples.size();
        total_dropped += run.dropped;
        std::fprintf(
            stderr,
            "collect: %s: %zu samples (%zu dropped: vehicle left / teleported before 6 s), %.0f s "
            "elapsed\n",
            shard.string().c_str(), samples.size(), run.dropped,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
      }
    }
  }
  std::printf("lgt collect: %zu samples written below %s (%zu dropped)\n", total, a.out.c_str(),
              total_dropped);
  return 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<CollectArgs>();
  auto* cmd = app.add_subcommand(
      "collect",
      "Run SUMO scenarios and write LGT training samples: every vehicle once per --period\n"
      "whose full 6 s future then happens in the simulation (vehicles that leave or teleport\n"
      "earlier are dropped and counted), with its 5 s history (shorter ones padded and\n"
      "flagged), its neighbours and nearby lane segments in its own frame. One shard per\n"
      "(scenario, seed, scale) in <out>/<split>/; splits are by scenario and seed, never by\n"
      "sample: --test scenarios go to test/ whole, --val-seeds to val/, the rest to train/.");
  cmd->add_option("scenarios", a->scenarios,
                  "scenario names (scenarios/<name>/<name>.sumocfg) or .sumocfg paths")
      ->required();
  cmd->add_option("--seeds", a->seeds, "SUMO seeds, one run each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--scale", a->scales, "demand scales (SUMO --scale), one run each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("-o,--out", a->out, "dataset folder")->capture_default_str();
  cmd->add_option("--test", a->test_scenarios, "scenarios held out whole for test/")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--val-seeds", a->val_seeds, "seeds whose runs go to val/ (non-test scenarios)")
      ->delimiter(',');
  cmd->add_option("--end", a->end_s,
                  "stop each run after this many simulated seconds (default: the scenario's end)");
  cmd->add_option("--period", a->period_s, "seconds between two samples of one vehicle")
      ->capture_default_str();
  cmd->add_option("--min-history", a->min_history_s,
                  "skip vehicles observed for less than this (s)")
      ->capture_default_str();
  cmd->add_option("--max-agents", a->features.max_agents, "agents per sample (target included)")
      ->capture_default_str();
  cmd->add_option("--max-lanes", a->features.max_lanes, "lane segments per sample")
      ->capture_default_str();
  cmd->add_flag("--skip-existing", a->skip_existing,
                "keep shards that already exist (resume a collection)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->callback([a] { exit_code() = run(*a); });
}

}  // namespace

LGT_REGISTER_COMMAND(60, add);

}  // namespace lgt::cli
