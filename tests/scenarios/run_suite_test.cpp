// scenarios::run_suite with the real lgt binary: what the listener hears, what the suite
// folder holds, and what a resume keeps.
#include "lgt/scenarios/run_suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "lgt/maps/error.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;

struct Recorder : SuiteListener {
  std::size_t planned = 0, kept = 0, ends = 0, failures = 0;
  std::string failure_text;
  void on_plan(const std::vector<RunSpec>& plan, std::size_t k) override {
    planned = plan.size();
    kept = k;
  }
  void on_run_end(const SuiteRunEnd& e) override {
    ++ends;
    EXPECT_EQ(e.total, planned);
    EXPECT_EQ(e.done, kept + ends);
    if (!e.why.empty()) {
      ++failures;
      failure_text = e.why + " " + e.stderr_path + "\n" + e.stderr_tail;
    }
  }
};

SuiteRunOptions options_for(const std::string& manifest, const fs::path& dir) {
  ManifestOptions mo;
  mo.bundled_dir = std::string(LGT_SOURCE_DIR) + "/scenarios";
  mo.known_predictors = {"lgt", "lane", "cv"};
  SuiteRunOptions o;
  o.manifest = load_manifest(manifest, mo);
  o.manifest_path = manifest;
  o.dir = dir;
  o.jobs = 2;
  o.executable = LGT_BINARY;
  o.git_revision = "";  // the runs record the binary's own: no revision check
  return o;
}

TEST(RunSuite, AFailedRunIsReportedWithItsStderrAndTheGoodOneSummarised) {
  const fs::path dir = fs::temp_directory_path() / ("lgt_run_suite_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SuiteRunOptions o =
      options_for(std::string(LGT_SOURCE_DIR) + "/tests/scenarios/data/failing_suite.json", dir);
  Recorder rec;
  const SuiteReport r = run_suite(o, &rec);
  EXPECT_EQ(rec.planned, 2u);
  EXPECT_EQ(rec.ends, 2u);
  EXPECT_EQ(rec.failures, 1u);
  EXPECT_NE(rec.failure_text.find("exit code 2"), std::string::npos) << rec.failure_text;
  EXPECT_NE(rec.failure_text.find("  | "), std::string::npos) << rec.failure_text;
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.failed, 1u);
  EXPECT_EQ(r.finished, 1u);
  EXPECT_EQ(r.summary["failed_runs"].size(), 1u);
  for (const char* f : {"summary.json", "summary.md", "timing.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }

  // A resume keeps the good run (same settings and revision) and runs the failed one again.
  o.resume = true;
  Recorder again;
  const SuiteReport r2 = run_suite(o, &again);
  EXPECT_EQ(again.kept, 1u);
  EXPECT_EQ(again.ends, 1u);
  EXPECT_EQ(r2.failed, 1u);
  EXPECT_EQ(r2.summary.dump(), r.summary.dump()) << "the summary is deterministic";

  // A resume of a folder that holds no suite is bad input.
  o.dir = dir / "nothing_here";
  EXPECT_THROW(run_suite(o), InputError);
  fs::remove_all(dir);
}

TEST(ShareCpus, LocalRunsShareTheThreadsAndSlurmTasksKeepTheirOwn) {
  SuiteRunOptions o;
  share_cpus(o, 0, 8);  // none asked for: one run per CPU thread
  EXPECT_EQ(o.jobs, 8);
  EXPECT_EQ(o.threads_per_run, 1);
  share_cpus(o, 3, 8);
  EXPECT_EQ(o.jobs, 3);
  EXPECT_EQ(o.threads_per_run, 2);
  share_cpus(o, 16, 8);  // more runs than threads: one thread each
  EXPECT_EQ(o.threads_per_run, 1);
  share_cpus(o, 0, 0);  // the count unknown: one run
  EXPECT_EQ(o.jobs, 1);
  EXPECT_EQ(o.threads_per_run, 1);
  o.slurm.emplace();
  o.slurm->cpus_per_task = 4;
  share_cpus(o, 0, 8);  // the array unlimited, each task its CPUs
  EXPECT_EQ(o.jobs, 0);
  EXPECT_EQ(o.threads_per_run, 4);
}

TEST(NewSuiteDir, NamesTheSuiteAndNeverReusesAFolder) {
  const fs::path root = fs::temp_directory_path() / ("lgt_suite_dir_" + std::to_string(::getpid()));
  fs::remove_all(root);
  EXPECT_EQ(new_suite_dir(root, "smoke", "20261217-160000"), root / "suite-smoke-20261217-160000");
  fs::create_directories(root / "suite-smoke-20261217-160000");
  fs::create_directories(root / "suite-smoke-20261217-160000-2");
  EXPECT_EQ(new_suite_dir(root, "smoke", "20261217-160000"),
            root / "suite-smoke-20261217-160000-3");
  fs::remove_all(root);
}

}  // namespace
}  // namespace lgt::scenarios
