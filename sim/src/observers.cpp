#include "lgt/sim/observers.h"

#include <algorithm>
#include <cstdio>

#include "lgt/sim/results.h"

namespace lgt::sim {

RunRecorder::RunRecorder(const std::filesystem::path& dir, std::string scenario,
                         bool save_forecasts)
    : scenario_(std::move(scenario)), graded_((dir / "graded.csv").string()) {
  write_graded_header(graded_.stream());
  if (save_forecasts) {
    forecasts_.emplace((dir / "forecasts.csv").string());
    truth_.emplace((dir / "truth.csv").string());
    tracks_.emplace((dir / "tracks.csv").string());
    write_forecast_header(forecasts_->stream());
    write_truth_header(truth_->stream());
    write_tracks_header(tracks_->stream());
  }
}

void RunRecorder::on_step(const SceneSnapshot& s) {
  if (tracks_) write_tracks_rows(tracks_->stream(), s);
}

void RunRecorder::on_graded(const GradedForecast& g) {
  write_graded_row(graded_.stream(), g);
  if (truth_) write_truth_row(truth_->stream(), g);
}

void RunRecorder::on_forecasts(const std::vector<Forecast>& forecasts, const SceneSnapshot& s,
                               const History&) {
  if (!forecasts_) return;
  const std::string id = make_scenario_id(scenario_, s.time_s);
  for (const auto& f : forecasts) write_forecast_rows(forecasts_->stream(), id, f);
}

void RunRecorder::commit() {
  graded_.commit();
  for (auto* f : {&forecasts_, &truth_, &tracks_}) {
    if (*f) (*f)->commit();
  }
}

std::string ProgressPrinter::text_of(const LoopProgress& p) {
  char text[160];
  std::snprintf(text, sizeof(text),
                "t=%.0fs  vehicles %zu  graded %zu  pending %zu  minFDE6 %.2f m", p.time_s,
                p.vehicles, p.graded, p.pending, p.running_min_fde6);
  return text;
}

void ProgressPrinter::on_progress(const LoopProgress& p) {
  progress_.update(p.end_s > 0 ? std::min(1.0, p.time_s / p.end_s) : -1.0, text_of(p));
}

}  // namespace lgt::sim
