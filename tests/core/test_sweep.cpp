// sensegraph sweep's engine (core/experiment/sweep.h): the cross product, what is shared
// between cells, resuming from the files of an earlier invocation, and the merged results.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/experiment/sweep.h"
#include "robot_fixture.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("sg_sweep_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

StudySettings small_settings() {
  StudySettings s;
  s.robot = test::humanoid();
  return s;
}

// A few periods recorded: a small graph, quickly. Every spec below has this axis too.
const SweepAxis kFewExecutions{"record.executions", {4}};

// Two values of a replay-only parameter and one of a recording parameter, one condition, two
// seeds, 10 s runs.
SweepSpec small_spec() {
  SweepSpec spec;
  spec.axes = {{"player.T_C", {0.05, 0.1}}, {"state.Delta", {2}}, kFewExecutions};
  spec.conditions = {"flat"};
  spec.seeds = {1, 2};
  spec.duration = 10;
  return spec;
}

SweepResults sweep(const SweepSpec& spec, const fs::path& dir, int jobs = 2) {
  EngineOptions o;
  o.jobs = jobs;
  const auto engine = make_job_engine(o);
  return run_sweep(
      {test::asset("assets/robot/humanoid22.urdf"), test::asset("assets/motions/crawl.json")}, spec,
      dir, *engine);
}

std::size_t files_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// Results of the jobs whose ids start with kind + "__" (record, open-loop, graph).
std::size_t results_of(const fs::path& dir, const std::string& kind) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir / "jobs" / "results"))
    n += e.path().filename().string().rfind(kind + "__", 0) == 0 ? 1 : 0;
  return n;
}

TEST(Sweep, RunsTheCrossProductSharingGraphsAndOpenLoopRuns) {
  TempDir dir;
  const SweepResults r = sweep(small_spec(), dir.path);
  ASSERT_EQ(r.cells.size(), 4u);  // 2 T_C x 1 Delta x 1 condition x 2 seeds
  // T_C does not change the recording or the open-loop run: one graph, one open-loop run per
  // seed, one replay per cell.
  EXPECT_EQ(files_in(dir.path / "graphs"), 1u);
  EXPECT_EQ(results_of(dir.path, "record"), 1u);
  EXPECT_EQ(results_of(dir.path, "open-loop"), 2u);
  EXPECT_EQ(results_of(dir.path, "graph"), 4u);
  EXPECT_EQ(r.runs_done, 1 + 2 + 4);
  EXPECT_EQ(r.runs_reused, 0);
  // Cells in order: first axis slowest, then condition, then seed.
  EXPECT_EQ(r.cells[0].values, (std::vector<double>{0.05, 2, 4}));
  EXPECT_EQ(r.cells[1].seed, 2u);
  EXPECT_EQ(r.cells[2].values, (std::vector<double>{0.1, 2, 4}));
  for (const SweepCell& c : r.cells) {
    EXPECT_TRUE(c.open_loop.ok) << c.open_loop.error;
    EXPECT_TRUE(c.graph.ok) << c.graph.error;
    EXPECT_GT(c.open_loop.mean_velocity_cm_s, 1.0);  // the crawl crawls
    EXPECT_GT(c.graph.decisions_per_branch[0] + c.graph.decisions_per_branch[2], 0);
  }
  // The same seed's open-loop run serves both T_C values.
  EXPECT_EQ(r.cells[0].open_loop.mean_velocity_cm_s, r.cells[2].open_loop.mean_velocity_cm_s);
  // A longer T_C changes the replay.
  EXPECT_NE(r.cells[0].graph.mean_velocity_cm_s, r.cells[2].graph.mean_velocity_cm_s);

  const std::string csv = sweep_csv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_EQ(csv.rfind("player.T_C,state.Delta,record.executions,condition,seed,", 0), 0u);
  const nlohmann::json j = sweep_json(r);
  ASSERT_EQ(j.at("summary").size(), 2u);  // per (values, condition), over the seeds
  const nlohmann::json& s0 = j.at("summary")[0];
  EXPECT_EQ(s0.at("open_loop_v_cm_s").at("n"), 2);
  EXPECT_DOUBLE_EQ(s0.at("v_ratio").get<double>(),
                   s0.at("graph_v_cm_s").at("mean").get<double>() /
                       s0.at("open_loop_v_cm_s").at("mean").get<double>());
}

TEST(Sweep, AnOpenLoopParameterChangesOnlyTheOpenLoopRuns) {
  TempDir dir;
  SweepSpec spec = small_spec();
  spec.axes = {{"open_loop.tempo", {1.0, 1.3}}, kFewExecutions};
  spec.seeds = {1};
  const SweepResults r = sweep(spec, dir.path);
  ASSERT_EQ(r.cells.size(), 2u);
  EXPECT_EQ(files_in(dir.path / "graphs"), 1u);
  EXPECT_EQ(results_of(dir.path, "open-loop"), 2u);
  EXPECT_EQ(results_of(dir.path, "graph"), 1u);  // one replay serves both cells
  EXPECT_EQ(r.cells[0].graph.mean_velocity_cm_s, r.cells[1].graph.mean_velocity_cm_s);
  EXPECT_DOUBLE_EQ(r.cells[1].open_loop.tempo, 1.3);
  EXPECT_GT(r.cells[1].open_loop.forward_progress_m, r.cells[0].open_loop.forward_progress_m);
}

TEST(Sweep, AGraphRecordedUnderTheConditionIsOnePerConditionAndKnowsThatGround) {
  TempDir dir;
  SweepSpec spec = small_spec();
  spec.axes = {{"record.under_condition", {0, 1}}, kFewExecutions};
  spec.conditions = {"flat", "friction=0.1"};
  spec.seeds = {1};
  const SweepResults r = sweep(spec, dir.path);
  ASSERT_EQ(r.cells.size(), 4u);  // 2 settings x 2 conditions x 1 seed
  // One graph recorded on flat ground for both conditions, and one under each condition; the
  // one recorded under flat ground is a graph of its own key (the same recording).
  EXPECT_EQ(files_in(dir.path / "graphs"), 3u);
  EXPECT_EQ(results_of(dir.path, "open-loop"), 2u);  // the open-loop does not record
  EXPECT_EQ(results_of(dir.path, "graph"), 4u);
  // On flat ground both graphs are the same recording, so they replay alike.
  EXPECT_EQ(r.cells[0].condition, "flat");
  EXPECT_EQ(r.cells[2].condition, "flat");
  EXPECT_EQ(r.cells[0].graph.mean_velocity_cm_s, r.cells[2].graph.mean_velocity_cm_s);
  // At 10 % friction the graph that was recorded there replays otherwise.
  EXPECT_EQ(r.cells[1].condition, "friction=0.1");
  EXPECT_NE(r.cells[1].graph.mean_velocity_cm_s, r.cells[3].graph.mean_velocity_cm_s);
}

TEST(Sweep, ARestartRunsOnlyWhatIsMissingAndGivesTheSameResults) {
  TempDir dir;
  SweepSpec spec = small_spec();
  const SweepResults first = sweep(spec, dir.path);
  // As if killed: one replay's result never written, one cut short.
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir.path / "jobs" / "results"))
    if (e.path().filename().string().rfind("graph__", 0) == 0) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  fs::remove(files[0]);
  std::ofstream(files[1], std::ios::trunc) << "{\"format\": ";
  const SweepResults second = sweep(spec, dir.path, 1);  // the job count does not matter
  EXPECT_EQ(second.runs_done, 2);
  EXPECT_EQ(second.runs_reused, 1 + 2 + 2);  // the recording, the open-loop runs, two replays
  EXPECT_EQ(sweep_csv(second), sweep_csv(first));
  // Another duration is another run: only the recording, which has none, is reused.
  spec.duration = 9;
  const SweepResults third = sweep(spec, dir.path);
  EXPECT_EQ(third.runs_reused, 1);
}

TEST(Sweep, RefusesUnknownParametersAndValuesOutsideTheirRange) {
  TempDir dir;
  SweepSpec spec = small_spec();
  spec.axes = {{"servo.kq", {1}}};
  EXPECT_THROW(sweep(spec, dir.path), std::invalid_argument);
  spec.axes = {{"player.pruned", {0.5}}};
  EXPECT_THROW(sweep(spec, dir.path), std::invalid_argument);
  spec.axes = {{"servo.ki", {}}};
  EXPECT_THROW(sweep(spec, dir.path), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir.path));  // checked before anything is written
}

TEST(Sweep, EveryParameterReadsBackWhatItSets) {
  for (const SweepParameter& p : sweep_parameters()) {
    StudySettings s = small_settings();
    const double v = p.whole ? std::max(1.0, p.min) : (p.min > 0 ? 2 * p.min : 0.5);
    p.set(s, v);
    EXPECT_DOUBLE_EQ(p.get(s), v) << p.name;
    EXPECT_EQ(find_sweep_parameter(p.name), &p);
  }
  EXPECT_EQ(find_sweep_parameter("nope"), nullptr);
}

}  // namespace
}  // namespace sg
