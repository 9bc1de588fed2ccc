// The paper's protocol as jobs on an engine (core/experiment/paper_protocol.h, job_engine.h):
// the same numbers whatever the engine, the job count or a restart; failures reported with
// their logs while the rest goes on.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/experiment/job_engine.h"
#include "core/experiment/paper_protocol.h"
#include "core/experiment/paper_report.h"
#include "core/experiment/parallel_runs.h"
#include "paper_results_compare.h"
#include "robot_fixture.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("sg_paper_jobs_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

// 3 executions, 9 s runs, one seed, one noise run each way: every stage, quickly.
PaperProtocol tiny() {
  return {3, 2.0, 9.0, 1, 1, true};
}

PaperInputs inputs(const fs::path& work) {
  return {test::asset("assets/robot/humanoid22.urdf"), test::asset("assets/motions/crawl.json"),
          work};
}

using test::comparable_paper_results;

PaperResults run_local(const fs::path& work, int jobs) {
  EngineOptions o;
  o.jobs = jobs;
  const auto engine = make_job_engine(o);
  return run_paper_protocol(inputs(work), tiny(), *engine, jobs);
}

TEST(PaperJobs, SameNumbersWhateverTheJobCount) {
  TempDir dir;
  const PaperResults one = run_local(dir.path / "one", 1);
  ASSERT_TRUE(one.record_ok) << one.record_error;
  EXPECT_TRUE(one.failures.empty());
  EXPECT_EQ(one.jobs_ran, 1 + 5 * 2 + 1 + 5 + 5 + 1);  // record, runs (+ reflex), baselines
  // "All jobs" (the default of --jobs), never fewer than 3: other than 1 on a 2-core machine.
  const PaperResults all = run_local(dir.path / "all", std::max(3, available_threads()));
  EXPECT_EQ(comparable_paper_results(one), comparable_paper_results(all));
  ASSERT_EQ(one.conditions.size(), 5u);
  EXPECT_GT(one.conditions[0].open_loop[0].mean_velocity_cm_s, 0.5);  // the crawl crawls
  EXPECT_EQ(one.traces.size(), 5u);
  for (const auto& t : one.traces) EXPECT_TRUE(t);
  EXPECT_NE(one.conditions[0].open_loop_at_graph_tempo[0].tempo, 1.0);  // measured, not assumed
  EXPECT_EQ(one.conditions[0].open_loop_at_graph_tempo[0].tempo, one.graph_tempo);
  // The reflex baseline: one run per condition and seed, on the condition runs' seed.
  for (const ConditionRuns& c : one.conditions) {
    ASSERT_EQ(c.reflex.size(), 1u);
    EXPECT_EQ(c.reflex[0].mode, "reflex");
    EXPECT_EQ(c.reflex[0].seed, 101u);
    EXPECT_EQ(c.reflex[0].condition, c.condition);
    EXPECT_TRUE(c.reflex[0].ok) << c.reflex[0].error;
  }
  EXPECT_TRUE(one.noise.reflex.empty());
  const std::string md = paper_results_markdown(one);
  EXPECT_NE(md.find("| identical conditions (`flat`) |"), std::string::npos);
  EXPECT_NE(md.find("| 5.25 | 7.86 | 150 % |"), std::string::npos);  // the paper's numbers
  EXPECT_NE(md.find("engine local"), std::string::npos);
}

TEST(PaperJobs, ARestartRunsOnlyTheJobsWithoutAResultAndGivesTheSameNumbers) {
  TempDir dir;
  const PaperResults first = run_local(dir.path, 2);
  ASSERT_TRUE(first.record_ok);
  // As if killed: one replay's result never written, one open-loop's cut short.
  fs::remove(dir.path / "results" / "graph__slope_20__seed101.json");
  std::ofstream(dir.path / "results" / "open-loop__rough__seed101.json", std::ios::trunc)
      << "{\"format\": \"sensegraph-job-re";
  const PaperResults second = run_local(dir.path, 1);
  EXPECT_EQ(second.jobs_ran, 2);
  EXPECT_EQ(second.jobs_reused, first.jobs_ran - 2);
  EXPECT_EQ(comparable_paper_results(first), comparable_paper_results(second));
}

TEST(PaperJobs, AJobThatCannotRunIsReportedWithItsLogAndTheRestGoOn) {
  TempDir dir;
  EngineOptions o;
  o.jobs = 2;
  const auto engine = make_job_engine(o);
  JobSpec good;
  good.id = "good";
  good.kind = JobKind::OpenLoop;
  good.robot = test::asset("assets/robot/humanoid22.urdf");
  good.motion = test::asset("assets/motions/crawl.json");
  good.duration = 1;
  JobSpec bad = good;
  bad.id = "bad";
  bad.motion = (dir.path / "missing.json").string();
  const StagesOutcome out =
      run_job_stages(*engine, {JobStage{"runs", {bad, good}}}, JobLayout{dir.path});
  ASSERT_EQ(out.results.size(), 1u);
  EXPECT_FALSE(out.results[0][0]);
  ASSERT_TRUE(out.results[0][1]);
  EXPECT_TRUE(out.results[0][1]->run.ok);
  ASSERT_EQ(out.failures.size(), 1u);
  EXPECT_EQ(out.failures[0].id, "bad");
  EXPECT_NE(out.failures[0].last_lines.find("missing.json: cannot open file"), std::string::npos)
      << out.failures[0].last_lines;
  // Two jobs of one id, or an id that is no file name, are refused before anything runs.
  EXPECT_THROW(run_job_stages(*engine, {JobStage{"runs", {good, good}}}, JobLayout{dir.path}),
               std::invalid_argument);
  JobSpec slash = good;
  slash.id = "a/b";
  EXPECT_THROW(run_job_stages(*engine, {JobStage{"runs", {slash}}}, JobLayout{dir.path}),
               std::invalid_argument);
}

}  // namespace
}  // namespace sg
