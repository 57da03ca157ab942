// The closed-loop overhead benchmark (`lgt bench` as a library call): what history,
// forecasting and scoring add to bare SUMO stepping, or what driving vehicles adds to the
// closed loop, as a ratio of best wall times measured in one process with the two arms
// alternating (sim::measure_overhead).
#pragma once

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "lgt/sim/closed_loop.h"

namespace lgt::scenarios {

struct BenchRequest {
  std::string sumocfg;  // "" = the bundled grid_signalized (~200 vehicles at scale 2)
  std::string predictor = "cv";
  std::string model;  // LGT checkpoint ("" = the shipped one)
  double scale = 2.0;
  double end_s = 300.0;
  int reps = 3;
  int threads = 2;
  bool serial = false;
  // > 0: the arms are the closed loop undriven and with this share driven (drive_mode).
  double drive_share = 0.0;
  std::string drive_mode = "follow";
};

struct BenchOutcome {
  BenchRequest request;
  std::string scenario, predictor;  // the scenario's and the predictor's own names
  bool driving = false;
  sim::OverheadReport report;
};

// Runs the benchmark; a line per repetition on `log` (nullptr: none). Throws
// lgt::InputError for a scenario SUMO refuses or an unknown predictor.
BenchOutcome run_bench(const BenchRequest& request, std::FILE* log = stderr);
// The table `lgt bench` prints.
void print_bench(std::FILE* out, const BenchOutcome& outcome);
// The numbers of `lgt bench -o FILE` (the caller adds the manifest's common fields).
nlohmann::json to_json(const BenchOutcome& outcome);

}  // namespace lgt::scenarios
