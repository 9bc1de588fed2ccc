// Job specs and results (core/experiment/job_spec.h, job_run.h): the file round trip, bad specs
// named by their line, results that come back bit for bit, and results of other specs refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/experiment/job_run.h"
#include "core/experiment/job_spec.h"
#include "keyframes/io/input_error.h"
#include "robot_fixture.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

JobSpec replay_spec() {
  JobSpec j;
  j.id = "graph__slope_20__seed101";
  j.kind = JobKind::Replay;
  j.robot = "/shared/robot/humanoid22.urdf";
  j.graph = "/shared/work/graphs/graph.json";
  j.condition = "slope=20";
  j.seed = 101;
  j.duration = 240;
  j.parameters = {{"player.T_C", 0.05}, {"state.force_sigma_scale", 2}};
  j.trace = "/shared/work/traces/slope_20.json";
  return j;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the spec";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_rejected(const std::string& text, int line, const std::string& reason) {
  try {
    job_spec_from_json(text, "job.json");
    ADD_FAILURE() << "accepted a spec that should fail with: " << reason;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "job.json");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(JobSpec, RoundTripsThroughItsFileAndHasOneFieldPerLine) {
  const JobSpec spec = replay_spec();
  const std::string text = job_spec_text(spec);
  EXPECT_EQ(job_spec_from_json(text, "job.json"), spec);
  EXPECT_EQ(text.substr(0, 46), "{\n \"format\": \"sensegraph-job\",\n \"version\": 1,\n");
  EXPECT_NE(text.find("\n \"kind\": \"replay\",\n"), std::string::npos) << text;
  // A record job has no duration; an open-loop one may carry t_T.
  JobSpec rec = spec;
  rec.kind = JobKind::Record;
  rec.motion = "/shared/motions/crawl.json";
  rec.trace.clear();
  EXPECT_EQ(job_spec_text(rec).find("duration"), std::string::npos);
  JobSpec open = rec;
  open.kind = JobKind::OpenLoop;
  open.graph.clear();
  open.transition_time = 0.047;
  EXPECT_EQ(job_spec_from_json(job_spec_text(open), "j.json"), open);
}

TEST(JobSpec, BadSpecsAreRefusedAtTheirLine) {
  const std::string good = job_spec_text(replay_spec());
  // Lines: 1 {, 2 format, 3 version, 4 id, 5 kind, 6 robot, 7 graph, 8 condition, 9 seed,
  // 10 duration, 11 parameters {, 12-13 the parameters, 14 }, 15 velocity_series, 16 trace.
  expect_rejected(replaced(good, "sensegraph-job", "sensegraph-graph"), 2,
                  "not a sensegraph job file");
  expect_rejected(replaced(good, "\"version\": 1", "\"version\": 2"), 3, "newer");
  expect_rejected(replaced(good, "graph__slope_20__seed101", "a/b"), 4, "must be a file name");
  expect_rejected(replaced(good, "\"replay\"", "\"replays\""), 5,
                  "\"kind\" must be \"record\", \"open-loop\", \"replay\" or \"reflex\"");
  expect_rejected(replaced(good, "\"slope=20\"", "\"slope=200\""), 8, "slope");
  expect_rejected(replaced(good, "\"seed\": 101", "\"seed\": -1"), 9, "seed");
  expect_rejected(replaced(good, "\"duration\": 240.0", "\"duration\": 0"), 10, "> 0");
  expect_rejected(replaced(good, "\"player.T_C\"", "\"player.TC\""), 12,
                  "unknown parameter \"player.TC\"");
  expect_rejected(replaced(good, "\"state.force_sigma_scale\": 2.0", "\"player.pruned\": 0.5"), 13,
                  "whole number");
  expect_rejected(replaced(good, "\"player.T_C\": 0.05", "\"player.T_C\": 100"), 12, "in [");
  expect_rejected(replaced(good, "\"velocity_series\"", "\"velocity_seris\""), 15,
                  "unknown field \"velocity_seris\"");
  expect_rejected(replaced(good, " \"graph\": \"/shared/work/graphs/graph.json\",\n", ""), 1,
                  "\"graph\" is missing");
  expect_rejected(replaced(good, "\"condition\": \"slope=20\"", "\"condition\": 3"), 8,
                  "must be a string");
}

JobSpec reflex_spec() {
  JobSpec j;
  j.id = "reflex__slope_20__seed101";
  j.kind = JobKind::Reflex;
  j.robot = test::asset("assets/robot/humanoid22.urdf");
  j.motion = test::asset("assets/motions/crawl.json");
  j.condition = "slope=20";
  j.seed = 101;
  j.duration = 2;
  j.parameters = {{"reflex.roll_kp", -0.5}, {"reflex.pitch_kp", 1}, {"reflex.roll_kd", 0.02}};
  return j;
}

TEST(JobSpec, AReflexJobRoundTripsWithItsGainsAndHasNoServoNoise) {
  const JobSpec spec = reflex_spec();
  const std::string text = job_spec_text(spec);
  EXPECT_EQ(job_spec_from_json(text, "job.json"), spec);
  EXPECT_NE(text.find("\n \"kind\": \"reflex\",\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"graph\""), std::string::npos) << text;  // it needs none
  // Lines: 1 {, 2 format, 3 version, 4 id, 5 kind, 6 robot, 7 motion, 8 condition, 9 seed,
  // 10 duration, 11 parameters {, 12-14 reflex.pitch_kp, roll_kd, roll_kp (by name).
  expect_rejected(replaced(text, "\"slope=20\"", "\"rough,noise\""), 8,
                  "the reflex baseline has no servo-noise version");
  expect_rejected(replaced(text, "\"reflex.roll_kp\": -0.5", "\"reflex.roll_kp\": 1000"), 14,
                  "in [");
  const std::size_t motion_line = text.find(" \"motion\"");
  ASSERT_NE(motion_line, std::string::npos);
  std::string no_motion = text;
  no_motion.erase(motion_line, text.find('\n', motion_line) + 1 - motion_line);
  expect_rejected(no_motion, 1, "\"motion\" is missing");
}

TEST(JobResult, AReflexJobRunsWithItsGainsAndSaysSo) {
  const JobResult r = run_job(reflex_spec());
  ASSERT_TRUE(r.run.ok) << r.run.error;
  EXPECT_EQ(r.run.mode, "reflex");
  EXPECT_EQ(r.run.condition, "slope=20");
  JobSpec open = reflex_spec();
  open.kind = JobKind::OpenLoop;
  open.parameters.clear();
  // The gains are in the loop: another setting, another run.
  EXPECT_NE(run_job(open).run.com_end, r.run.com_end);
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("sg_job_spec_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

TEST(JobResult, AResultComesBackBitForBitAndOnlyForItsOwnSpec) {
  TempDir dir;
  JobSpec rec;
  rec.id = "record";
  rec.kind = JobKind::Record;
  rec.robot = test::asset("assets/robot/humanoid22.urdf");
  rec.motion = test::asset("assets/motions/crawl.json");
  rec.graph = (dir.path / "graph.json").string();
  rec.parameters = {{"record.executions", 2}};
  const JobResult recorded = run_job(rec);
  ASSERT_TRUE(recorded.ok) << recorded.error;
  EXPECT_GT(recorded.nodes, 5u);
  EXPECT_TRUE(fs::exists(rec.graph));

  JobSpec replay = replay_spec();
  replay.robot = rec.robot;
  replay.graph = rec.graph;
  replay.duration = 10;  // v(t) from 8 s on
  replay.trace = (dir.path / "trace.json").string();
  const JobResult r = run_job(replay);
  EXPECT_TRUE(fs::exists(replay.trace));
  ASSERT_TRUE(r.run.ok) << r.run.error;
  const fs::path file = dir.path / "result.json";
  write_job_result(r, file);
  const std::optional<JobResult> back = read_job_result(file, replay);
  ASSERT_TRUE(back);
  // Every number, the series and the decisions as written.
  EXPECT_EQ(back->run.to_json(true).dump(), r.run.to_json(true).dump());
  EXPECT_EQ(back->run.velocity_cm_s, r.run.velocity_cm_s);
  EXPECT_EQ(back->run.com_end, r.run.com_end);
  EXPECT_EQ(back->run.graph.decisions_per_branch, r.run.graph.decisions_per_branch);
  EXPECT_GT(back->run.velocity_cm_s.size(), 0u);
  // Another spec's result, or a file cut short, is no result of this job.
  JobSpec other = replay;
  other.seed = 102;
  EXPECT_FALSE(read_job_result(file, other));
  std::ofstream(file, std::ios::trunc) << job_result_text(r).substr(0, 100);
  EXPECT_FALSE(read_job_result(file, replay));
  EXPECT_FALSE(read_job_result(dir.path / "none.json", replay));
}

}  // namespace
}  // namespace sg
