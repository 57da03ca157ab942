// One closed-loop run as a library call: what `lgt run` does between parsing its options and
// printing its summary. SUMO steps the scenario, the predictor forecasts every vehicle each
// tick, the scorer grades online, and the run folder (metrics.json, the CSVs, snapshots,
// report.html) is written into a folder the caller made ready.
#pragma once

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lgt/render/snapshot_taker.h"
#include "lgt/sim/closed_loop.h"
#include "lgt/sim/events.h"

namespace lgt::scenarios {

// Which vehicles the predictor drives (lgt run --drive*), as the user named them: the
// classes and edges are checked against the class names and the network by run_scenario.
struct DriveRequest {
  std::vector<std::string> ids;
  sim::DriveMode mode = sim::DriveMode::kReplay;
  double share = 0.0;
  std::vector<std::string> classes;     // agent class names (car, bus, ...)
  std::vector<std::string> from_edges;  // SUMO edge ids
  // After the run, the same scenario (seed, scale, events) again with nobody driven, to
  // measure the driven vehicles undriven over the same spans of time (DriveRealism::undriven).
  bool counterfactual = true;
};

struct SnapshotRequest {
  render::SnapshotPolicy policy;  // as given; run_scenario applies the defaults below
  render::SnapshotOptions picture;
  std::string animate;                 // a vehicle id: its forecasts as an animation
  std::string animate_format = "gif";  // gif or mp4
  // Pictures of the forecasts of this many vehicles nearest each scripted event, at the
  // tick it starts (render::SnapshotTaker::picture_events); 0 = none.
  std::size_t at_events = 0;
};

struct RunRequest {
  std::string sumocfg;                // an existing .sumocfg
  std::string predictor = "default";  // predictor::make_predictor's names
  std::string model;                  // checkpoint for lgt ("" = the shipped one)
  int threads = 1;
  int seed = 42;
  double scale = 1.0;
  double end_s = -1.0;  // <= 0: the scenario's end
  double predict_every_s = 1.0;
  double min_history_s = 1.0;
  bool save_forecasts = false;
  bool serial = false;
  DriveRequest drive;
  std::optional<SnapshotRequest> snapshots;
  std::string events_file;  // scripted events (events_file.h); "" = none
  // The manifest's fields before the run's own (lgt version, revision, command, time).
  nlohmann::json manifest_base = nlohmann::json::object();
  // 0, or a signal number: polled by the loop, which then stops and the folder is written
  // with what was graded so far ("interrupted": true).
  const std::atomic<int>* stop = nullptr;
  bool progress = true;         // the progress bar and the one-line header on `log`
  std::ostream* log = nullptr;  // notes ("lgt run: note: ..."); nullptr = none
};

struct RunOutcome {
  std::string scenario;   // the sumocfg's name without .sumocfg
  std::string predictor;  // the predictor's own name (lgt, lane, cv, torchscript)
  int seed = 0;
  std::filesystem::path dir;
  sim::LoopResult loop;
  sim::DriveSelection drive;  // as resolved (share 1 for a filter alone)
  std::size_t pictures = 0;
  std::filesystem::path snapshot_index;  // empty without snapshots
  std::filesystem::path report;          // empty when report.html could not be written
  std::vector<sim::EventReport> events;  // one per scripted event, in file order
  double event_radius_m = 0.0;
  std::vector<std::filesystem::path> event_plots;  // <dir>/events/*.png
  double wall_s = 0.0;
  double counterfactual_wall_s = 0.0;  // of the undriven run (0: none made)
  int stop_signal = 0;                 // the signal that stopped the run, 0 when it ran to its end
  // A signal came during the counterfactual (the graded run itself was complete).
  bool counterfactual_interrupted = false;
};

// The policy `lgt run --snapshots` means: the 12 worst forecasts when nothing else is chosen
// (nothing but the event pictures when only those are asked for); --animate's vehicle
// selects its forecasts.
render::SnapshotPolicy effective_policy(const SnapshotRequest& s);

// A run in two steps, so the caller can name its folder after the predictor: the
// constructor reads the network, makes the predictor, checks the drive options and reads
// the events file (lgt::InputError for bad input, before any file is written); run() steps the
// scenario into `dir` (a folder the caller made ready: cli's OutputDir), once.
class ScenarioRun {
 public:
  explicit ScenarioRun(RunRequest request);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  const std::string& scenario() const;
  const std::string& predictor() const;  // the predictor's own name ("default" resolved)
  RunOutcome run(const std::filesystem::path& dir);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The summary `lgt run` prints: the header line (unless quiet), the metric table, the
// driving counts, snapshots, report and results lines on `out`; per-vehicle notes on `err`.
void print_run_summary(std::ostream& out, std::ostream& err, const RunOutcome& outcome, bool quiet);

}  // namespace lgt::scenarios
