// lgt score: grade forecasts made outside lgt against recorded ground truth, with the same
// scorer as `lgt run`, so predictors in any language are graded alike.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/av2_json.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/sim/results.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;

struct ScoreArgs {
  std::string forecasts, truth, out, tracks, net;
  bool quiet = false;
};

// A SUMO network or an AV2 map JSON (as `lgt map` writes it).
maps::LaneGraph load_graph(const std::string& path) {
  if (fs::path(path).extension() == ".json") return maps::read_av2_json(path);
  return maps::build_lane_graph(path);
}

int score(const ScoreArgs& a) {
  std::optional<maps::LaneGraph> graph;
  if (!a.net.empty()) graph = load_graph(a.net);
  sim::ScoreFilesOptions so;
  so.tracks_csv = a.tracks;
  so.lane_graph = graph ? &*graph : nullptr;
  const auto r = sim::score_files(a.forecasts, a.truth, so);
  if (!a.out.empty()) {
    fs::create_directories(a.out);
    AtomicFile graded((fs::path(a.out) / "graded.csv").string());
    sim::write_graded_header(graded.stream());
    for (const auto& g : r.graded) sim::write_graded_row(graded.stream(), g);
    graded.commit();
    nlohmann::json out = sim::to_json(r.metrics);
    auto manifest = base_manifest("score");
    manifest.update({{"forecasts", fs::absolute(a.forecasts).string()},
                     {"truth", fs::absolute(a.truth).string()},
                     {"forecasts_without_truth", r.forecasts_without_truth}});
    if (!a.tracks.empty()) manifest["tracks"] = fs::absolute(a.tracks).string();
    if (!a.net.empty()) manifest["net_file"] = fs::absolute(a.net).string();
    out["manifest"] = manifest;
    write_file_atomic((fs::path(a.out) / "metrics.json").string(), out.dump(2) + "\n");
  }
  if (r.forecasts_without_truth > 0 && !a.quiet) {
    std::cerr << "lgt score: " << r.forecasts_without_truth
              << " forecasts have no truth row and were not graded\n";
  }
  sim::print_metric_table(std::cout, r.metrics);
  if (!a.out.empty()) std::cout << "results: " << a.out << "\n";
  return 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<ScoreArgs>();
  auto* cmd = app.add_subcommand(
      "score",
      "Grade forecasts from outside lgt (forecasts.csv, AV2-submission-like) against a truth\n"
      "file (truth.csv) with the AV2 metrics; formats in docs/formats.md.");
  cmd->add_option("forecasts", opts->forecasts,
                  "forecasts CSV: scenario_id,track_id,probability,x_1,y_1,...")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("truth", opts->truth,
                  "truth CSV: scenario_id,track_id,class,maneuver,x_1,y_1,...")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--tracks", opts->tracks,
                  "tracks CSV (time_s,track_id,class,x,y,...; a run's tracks.csv): adds the "
                  "metrics by how long each vehicle had been seen at t0, and the plausibility "
                  "checks then start at each vehicle's t0 position, as in `lgt run`, instead "
                  "of the first forecast point")
      ->check(CLI::ExistingFile);
  cmd->add_option("--net", opts->net,
                  "the network (.net.xml, or an AV2 map .json from `lgt map`): adds the off-road "
                  "check")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opts->out, "write metrics.json and graded.csv into this folder");
  cmd->add_flag("-q,--quiet", opts->quiet, "only the table");
  cmd->callback([opts] { exit_code() = score(*opts); });
}

LGT_REGISTER_COMMAND(15, add);

}  // namespace
}  // namespace lgt::cli
