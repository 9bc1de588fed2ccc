// The engines that hand an experiment's jobs to an existing scheduler, for real: GNU parallel
// on this machine, and Slurm on a one-node cluster started here (tests/slurm/one_node_cluster.sh,
// as root). `paper` on each must give the results.json `--engine local` gives, apart from how it
// ran (engine, wall times); a killed Slurm task is reported, and a restart finishes the rest
// with the same results.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/experiment/job_engine.h"
#include "core/experiment/paper_protocol.h"
#include "core/experiment/paper_report.h"
#include "core/experiment/subprocess.h"
#include "tests/core/paper_results_compare.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

std::string asset(const std::string& relative) {
  return std::string(SG_SOURCE_DIR) + "/" + relative;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("sg_engines_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

PaperProtocol tiny() {
  return {3, 2.0, 9.0, 1, 1, true};
}

PaperInputs inputs(const fs::path& work) {
  return {asset("assets/robot/humanoid22.urdf"), asset("assets/motions/crawl.json"), work};
}

using test::comparable_paper_results;

PaperResults run_on(const std::string& engine_name, const fs::path& work) {
  EngineOptions o;
  o.name = engine_name;
  o.jobs = 2;
  o.executable = SG_SENSEGRAPH_EXE;
  const auto engine = make_job_engine(o);
  return run_paper_protocol(inputs(work), tiny(), *engine, o.jobs);
}

// The local engine's results, computed once for the tests that compare with them.
const std::string& local_results() {
  static const std::string results = [] {
    const fs::path work =
        fs::temp_directory_path() / ("sg_engines_local_" + std::to_string(getpid()));
    fs::remove_all(work);
    const PaperResults r = run_on("local", work);
    EXPECT_TRUE(r.record_ok && r.failures.empty());
    fs::remove_all(work);
    return comparable_paper_results(r);
  }();
  return results;
}

bool on_path(const std::string& program) {
  return run_command({"sh", "-c", "command -v " + program}).exit_code == 0;
}

TEST(JobEngines, GnuParallelGivesTheLocalEnginesResults) {
  if (!on_path("parallel"))
    GTEST_SKIP() << "GNU parallel is not installed (apt-get install parallel)";
  TempDir dir;
  const PaperResults r = run_on("parallel", dir.path);
  ASSERT_TRUE(r.record_ok) << r.record_error;
  EXPECT_TRUE(r.failures.empty());
  EXPECT_EQ(r.engine, "parallel");
  EXPECT_EQ(comparable_paper_results(r), local_results());
  // One log per job, and parallel's own job log.
  EXPECT_TRUE(fs::exists(dir.path / "logs" / "graph__flat__seed101.log"));
  EXPECT_TRUE(fs::exists(dir.path / "engine" / "runs.joblog"));
}

TEST(JobEngines, ADryRunPrintsTheSubmissionsAndRunsNothing) {
  TempDir dir;
  for (const char* name : {"slurm", "parallel"}) {
    EngineOptions o;
    o.name = name;
    o.executable = SG_SENSEGRAPH_EXE;
    o.dry_run = true;
    const auto engine = make_job_engine(o);
    testing::internal::CaptureStdout();
    const PaperResults r =
        run_paper_protocol(inputs(dir.path / name), tiny(), *engine, 1, {}, true);
    const std::string printed = testing::internal::GetCapturedStdout();
    EXPECT_TRUE(r.dry_run);
    EXPECT_EQ(r.jobs_ran, 1 + 16);  // the recording and the runs (5 of them reflex); the baselines
                                    // need numbers
    EXPECT_TRUE(fs::is_empty(dir.path / name / "results"));
    EXPECT_NE(
        printed.find(name == std::string("slurm") ? "sbatch --parsable" : "parallel --will-cite"),
        std::string::npos)
        << printed;
    EXPECT_NE(printed.find("stage runs"), std::string::npos) << printed;
  }
}

// A one-node Slurm cluster for the tests below, stopped by its pids at the end.
class SlurmCluster : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (geteuid() != 0) {
      skip_reason_ = "a Slurm cluster needs root (munged, slurmd)";
      return;
    }
    for (const char* b : {"sbatch", "slurmctld", "slurmd", "munged"})
      if (!on_path(b)) {
        skip_reason_ = std::string(b) + " is not installed (apt-get install slurm-wlm munge)";
        return;
      }
    dir_ = fs::temp_directory_path() / ("sg_slurm_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    const CommandResult r =
        run_command({asset("tests/slurm/one_node_cluster.sh"), "start", dir_.string()});
    if (r.exit_code != 0) {
      start_error_ = r.output;
      return;
    }
    setenv("SLURM_CONF", (dir_ / "slurm.conf").c_str(), 1);
    started_ = true;
  }
  static void TearDownTestSuite() {
    if (!dir_.empty())
      run_command({asset("tests/slurm/one_node_cluster.sh"), "stop", dir_.string()});
    fs::remove_all(dir_);
  }
  void SetUp() override {
    if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
    ASSERT_TRUE(started_) << "the one-node cluster did not start:\n" << start_error_;
  }
  static inline fs::path dir_;
  static inline std::string skip_reason_, start_error_;
  static inline bool started_ = false;
};

TEST_F(SlurmCluster, PaperOnSlurmGivesTheLocalEnginesResults) {
  TempDir dir;
  const PaperResults r = run_on("slurm", dir.path);
  ASSERT_TRUE(r.record_ok) << r.record_error;
  EXPECT_TRUE(r.failures.empty()) << r.failures.front().id << ": " << r.failures.front().last_lines;
  EXPECT_EQ(comparable_paper_results(r), local_results());
  // The arrays' scripts, and one log per task.
  EXPECT_TRUE(fs::exists(dir.path / "engine" / "runs.sbatch"));
  EXPECT_TRUE(fs::exists(dir.path / "logs" / "open-loop__rough__seed101.log"));
}

TEST_F(SlurmCluster, AKilledTaskIsReportedAndARestartFinishesTheRestWithTheSameResults) {
  TempDir dir;
  // Cancel one task of the runs' array as soon as it is queued (it waits for the recording),
  // from another thread while the protocol runs.
  std::atomic<bool> done{false};
  std::thread killer([&] {
    for (int i = 0; i < 600 && !done; ++i) {
      const CommandResult q =
          run_command({"squeue", "-h", "-r", "-n", "sensegraph-runs", "-o", "%i"});
      if (q.exit_code == 0 && !q.output.empty()) {
        const std::string first = q.output.substr(0, q.output.find('\n'));
        const std::string array = first.substr(0, first.find('_'));
        run_command({"scancel", array + "_3"});
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  const PaperResults first = run_on("slurm", dir.path);
  done = true;
  killer.join();
  ASSERT_TRUE(first.record_ok) << first.record_error;
  ASSERT_EQ(first.failures.size(), 1u);
  // Task 3 of the runs' stage is its fourth job: the graph replay at 10 % friction.
  EXPECT_EQ(first.failures[0].id, "graph__friction_0.1__seed101");
  EXPECT_NE(comparable_paper_results(first), local_results());  // that run counts as failed
  const PaperResults second = run_on("slurm", dir.path);
  EXPECT_TRUE(second.failures.empty());
  EXPECT_EQ(second.jobs_ran, 1);
  EXPECT_EQ(comparable_paper_results(second), local_results());
}

}  // namespace
}  // namespace sg
