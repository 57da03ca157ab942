// What `lgt suite` prints: the plan, a line per finished run (redrawn in place on a
// terminal) with the stderr tail of each failed one, and at the end the overall table.
#pragma once

#include <cstdio>
#include <iosfwd>
#include <string>
#include <vector>

#include "lgt/scenarios/run_suite.h"

namespace lgt::scenarios {

// A SuiteListener that writes progress to `err` (stderr by default).
class SuiteConsole : public SuiteListener {
 public:
  SuiteConsole(const SuiteRunOptions& options, std::string manifest_path, std::FILE* err = stderr);
  bool tty() const { return tty_; }

  void on_plan(const std::vector<RunSpec>& plan, std::size_t kept) override;
  void on_run_end(const SuiteRunEnd& e) override;
  void on_unreadable(const RunSpec& spec, const std::filesystem::path& file) override;

 private:
  const SuiteRunOptions& options_;
  std::string manifest_path_;
  std::FILE* err_;
  bool tty_;
};

// The end of a suite that ran to its end: per predictor the overall metrics and the
// plausibility shares beside the truth's, the wall time, where report and summary are.
// A note on `err` when report.html could not be written.
void print_suite_report(std::ostream& out, std::ostream& err, const SuiteRunOptions& options,
                        const SuiteReport& report);

// A Slurm dry run: where the job script is, how to submit it and how to merge afterwards.
void print_suite_dry_run(std::ostream& out, const SuiteRunOptions& options,
                         const SuiteReport& report);

// A suite stopped by `signal` (e.g. "SIGTERM"): how many runs finished and how to resume.
void print_suite_interrupted(std::ostream& err, const SuiteRunOptions& options,
                             const SuiteReport& report, const std::string& signal);

// "2 runs" / "1 run".
std::string run_count(std::size_t k);

}  // namespace lgt::scenarios
