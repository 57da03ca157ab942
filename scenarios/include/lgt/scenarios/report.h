// report.html: one self-contained page per run folder (lgt run writes it; lgt report
// rewrites it): the metric tables, charts drawn into PNG beside the page (minFDE6 over
// simulated time, errors by manoeuvre, calibration) and the snapshot gallery with a filter.
#pragma once

#include <filesystem>

namespace lgt::scenarios {

// Reads <run_dir>/metrics.json (required), graded.csv and snapshots/index.json (when
// present) and writes <run_dir>/report.html and <run_dir>/report/*.png atomically.
// Throws lgt::InputError naming the file for a missing or malformed metrics.json or a
// graded.csv whose header lacks a needed column (file:line for a bad row).
void write_run_report(const std::filesystem::path& run_dir);

}  // namespace lgt::scenarios
