// report.html: one self-contained page per run folder and per suite folder (lgt run and
// lgt suite write it; lgt report rewrites it). A run's: the metric tables, charts drawn into PNG
// beside the page (minFDE6 over simulated time, errors by manoeuvre, calibration) and the snapshot
// gallery with a filter.
#pragma once

#include <filesystem>

namespace lgt::scenarios {

// Reads <run_dir>/metrics.json (required), graded.csv and snapshots/index.json (when
// present) and writes <run_dir>/report.html and <run_dir>/report/*.png atomically.
// Throws lgt::InputError naming the file for a missing or malformed metrics.json or a
// graded.csv whose header lacks a needed column (file:line for a bad row).
void write_run_report(const std::filesystem::path& run_dir);

// The same for a suite folder of lgt suite: reads <suite_dir>/summary.json (required) and
// writes <suite_dir>/report.html and report/*.png: the overall table per predictor, the
// per-scenario table and a chart of minFDE6 by scenario, the density plot when the suite
// swept scales, every run with a link to its own report.html, the failed runs, and with
// `baseline` (a suite folder or summary.json) lgt compare's table against it.
void write_suite_report(const std::filesystem::path& suite_dir,
                        const std::filesystem::path& baseline = {});

}  // namespace lgt::scenarios
