// The Slurm backend's array job script, run by bash as Slurm would run one task of it
// (SLURM_ARRAY_TASK_ID set), without a cluster: what each task runs, with which arguments
// and environment, where its output and exit status go, and that a SIGTERM to the job's
// shell (scancel --batch) reaches the task's program. The real cluster: slurm_backend.py.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "lgt/core/error.h"
#include "lgt/scenarios/slurm.h"

namespace sc = lgt::scenarios;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ScriptDir {
  fs::path dir = fs::temp_directory_path() / ("lgt_slurm_script_" + std::to_string(::getpid()));
  ScriptDir() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~ScriptDir() { fs::remove_all(dir); }
};

// Starts `bash script` as array task `task`; returns its pid.
pid_t start_task(const std::string& script, int task) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("SLURM_ARRAY_TASK_ID", std::to_string(task).c_str(), 1);
    execl("/bin/bash", "bash", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST(SlurmScript, HeaderHasTheArrayItsLimitAndTheOptions) {
  sc::SlurmOptions o;
  o.work_dir = "/shared/suite/slurm";
  o.job_name = "lgt-suite-ci";
  o.partition = "short";
  o.time_limit = "0:30:00";
  o.memory = "2G";
  o.cpus_per_task = 2;
  o.extra_args = {"--qos=high"};
  const std::vector<sc::Job> jobs(3, sc::Job{{"run", "x"}, "", ""});
  const std::string s = sc::slurm_array_script("/opt/lgt/bin/lgt", jobs, 2, {}, o);
  for (const char* line :
       {"#SBATCH --job-name=lgt-suite-ci\n", "#SBATCH --array=0-2%2\n",
        "#SBATCH --output=/shared/suite/slurm/task-%a.log\n", "#SBATCH --cpus-per-task=2\n",
        "#SBATCH --time=0:30:00\n", "#SBATCH --mem=2G\n", "#SBATCH --partition=short\n",
        "#SBATCH --qos=high\n"}) {
    EXPECT_NE(s.find(line), std::string::npos) << line << " missing in\n" << s;
  }
  EXPECT_NE(sc::slurm_array_script("lgt", jobs, 0, {}, o).find("#SBATCH --array=0-2\n"),
            std::string::npos)
      << "no limit: no %N";
  EXPECT_THROW(sc::slurm_array_script("lgt", {}, 1, {}, o), lgt::Error);
}

TEST(SlurmScript, ATaskRunsItsJobWithQuotedArgumentsAndWritesItsExitStatus) {
  ScriptDir t;
  sc::SlurmOptions o;
  o.work_dir = t.dir.string();
  const fs::path out0 = t.dir / "out0.txt", out1 = t.dir / "out1.txt", err1 = t.dir / "err1.txt";
  // Task 1's argument has quotes, a space, $ and a glob: it must arrive as one word.
  const std::vector<sc::Job> jobs = {
      {{"-c", "echo zero; exit 0"}, out0.string(), ""},
      {{"-c", "printf '%s|' \"$1\" \"$LGT_TEST_VALUE\"; echo oops >&2; exit 3", "sh",
        "it's \"a b\" $HOME *"},
       out1.string(),
       err1.string()}};
  {
    std::ofstream(sc::slurm_script_path(o))
        << sc::slurm_array_script("/bin/sh", jobs, 1, {"LGT_TEST_VALUE=x y'z"}, o);
  }
  EXPECT_EQ(wait_exit(start_task(sc::slurm_script_path(o), 1)), 3);
  EXPECT_EQ(read(out1), "it's \"a b\" $HOME *|x y'z|");
  EXPECT_EQ(read(err1), "oops\n");
  std::istringstream exit1(read(sc::slurm_task_exit(o, 1)));
  int code = -1;
  double start = 0, end = 0;
  exit1 >> code >> start >> end;
  EXPECT_EQ(code, 3);
  EXPECT_GT(start, 1e9);
  EXPECT_GE(end, start);
  EXPECT_FALSE(fs::exists(sc::slurm_task_exit(o, 0))) << "task 0 has not run";
  EXPECT_EQ(wait_exit(start_task(sc::slurm_script_path(o), 0)), 0);
  EXPECT_EQ(read(out0), "zero\n");
  EXPECT_EQ(read(sc::slurm_task_exit(o, 0)).substr(0, 2), "0 ");
  EXPECT_EQ(wait_exit(start_task(sc::slurm_script_path(o), 5)), 2) << "no such task";
}

TEST(SlurmScript, SigtermToTheJobShellReachesTheTaskWhichStillReportsItsExit) {
  ScriptDir t;
  sc::SlurmOptions o;
  o.work_dir = t.dir.string();
  const fs::path ready = t.dir / "ready";
  // The task's program exits 143 on SIGTERM after writing a line, as lgt run does.
  const std::vector<sc::Job> jobs = {{{"-c", "trap 'echo stopped; exit 143' TERM; touch " +
                                                 ready.string() + "; while :; do sleep 0.05; done"},
                                      (t.dir / "out.txt").string(),
                                      ""}};
  { std::ofstream(sc::slurm_script_path(o)) << sc::slurm_array_script("/bin/sh", jobs, 1, {}, o); }
  const pid_t shell = start_task(sc::slurm_script_path(o), 0);
  for (int i = 0; i < 200 && !fs::exists(ready); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(fs::exists(ready));
  ::kill(shell, SIGTERM);  // what scancel --batch --signal=TERM does
  EXPECT_EQ(wait_exit(shell), 143);
  EXPECT_EQ(read(t.dir / "out.txt"), "stopped\n");
  EXPECT_EQ(read(sc::slurm_task_exit(o, 0)).substr(0, 4), "143 ");
}

TEST(SlurmScript, ShellQuoteKeepsEveryCharacter) {
  EXPECT_EQ(sc::shell_quote("plain"), "'plain'");
  EXPECT_EQ(sc::shell_quote("it's"), "'it'\\''s'");
  EXPECT_EQ(sc::shell_quote(""), "''");
}
