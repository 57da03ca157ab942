// The loop observers of a run folder: the CSV recorder and the progress line.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "lgt/core/progress.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/sim/loop_observer.h"

namespace lgt::sim {

// Writes a run folder's CSV files as the loop goes (formats in docs/formats.md):
// graded.csv always; with `save_forecasts` also forecasts.csv, truth.csv and tracks.csv.
// Each file is written beside its final name and moved into place by commit(); a recorder
// destroyed without commit() leaves no partial file behind.
class RunRecorder : public LoopObserver {
 public:
  RunRecorder(const std::filesystem::path& run_dir, std::string scenario, bool save_forecasts);

  void on_step(const SceneSnapshot& snapshot) override;
  void on_graded(const GradedForecast& graded) override;
  void on_forecasts(const std::vector<Forecast>& forecasts, const SceneSnapshot& snapshot,
                    const History& history) override;
  // Flushes, syncs and renames every file into place. Throws lgt::Error on I/O failure.
  void commit();

 private:
  std::string scenario_;
  AtomicFile graded_;
  std::optional<AtomicFile> forecasts_, truth_, tracks_;
};

// The closed loop's progress line: simulated time against the end, vehicles, forecasts
// graded and pending, the running minFDE6.
class ProgressPrinter : public LoopObserver {
 public:
  explicit ProgressPrinter(core::Progress& progress) : progress_(progress) {}
  void on_progress(const LoopProgress& p) override;
  // The text of one progress line (without the bar).
  static std::string text_of(const LoopProgress& p);

 private:
  core::Progress& progress_;
};

}  // namespace lgt::sim
