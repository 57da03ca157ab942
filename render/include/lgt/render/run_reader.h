// Reading one recorded forecast back from a run folder (docs/formats.md), for `lgt render`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lgt/render/scene_renderer.h"

namespace lgt::render {

struct RecordedForecast {
  ForecastScene scene;             // vehicles at t0, history (up to 5 s), truth, modes, metrics
  std::filesystem::path net_file;  // metrics.json manifest.net_file (relative: to the run folder)
  std::string scenario_id;         // "<scenario>@<t0>"
};

// Reads forecasts.csv, truth.csv, tracks.csv, graded.csv and metrics.json of `run_dir` and
// assembles the forecast of `vehicle_id` at t0 = time_s (matched to 0.05 s). Throws
// lgt::InputError when the folder or one of the files is missing or malformed (naming it),
// when the vehicle has no forecast (listing the vehicles that have), or when it has none
// at that time (listing its forecast times). A forecast without a truth.csv / graded.csv
// row (not gradable) comes back without truth / metrics.
RecordedForecast load_recorded_forecast(const std::filesystem::path& run_dir,
                                        const std::string& vehicle_id, double time_s);

}  // namespace lgt::render
