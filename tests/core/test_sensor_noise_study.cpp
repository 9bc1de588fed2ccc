// sensegraph noise-study's engine (core/experiment/sensor_noise_study.h) on a small spec: every
// level gets its graph and replays, the open-loop baseline is shared, and the spread of
// repeated readings grows with the noise as the stated sigma says.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/experiment/sensor_noise_study.h"
#include "robot_fixture.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

TEST(SensorNoiseStudy, ConditionsGetTheLevelsNoise) {
  EXPECT_EQ(with_sensor_noise("flat", std::nullopt), "flat");
  EXPECT_EQ(with_sensor_noise("flat", 0.0), "sensor_noise=0");
  EXPECT_EQ(with_sensor_noise("slope=20", 0.5), "slope=20,sensor_noise=0.5");
}

TEST(SensorNoiseStudy, SmallStudyRecordsReplaysAndMeasuresEachLevel) {
  const fs::path dir = fs::temp_directory_path() / "sg_sensor_noise_study";
  fs::remove_all(dir);
  SensorNoiseStudySpec spec;
  spec.levels = {std::nullopt, 2.0};
  spec.conditions = {"flat"};
  spec.seeds = {101};
  spec.duration = 9;
  spec.record_executions = 2;
  spec.spread_periods = 2;
  EngineOptions o;
  o.jobs = 2;
  const auto engine = make_job_engine(o);
  const SensorNoiseStudyResults r = run_sensor_noise_study(
      {test::asset("assets/robot/humanoid22.urdf"), test::asset("assets/motions/crawl.json")},
      test::humanoid(), test::crawl_motion(), spec, dir, *engine);
  EXPECT_TRUE(r.failed_jobs.empty());
  EXPECT_EQ(r.jobs_ran, 2 + 1 + 2);  // two recordings, one shared open-loop run, two replays
  ASSERT_EQ(r.levels.size(), 2u);
  const NoiseLevelResult &exact = r.levels[0], &noisy = r.levels[1];
  for (const NoiseLevelResult* l : {&exact, &noisy}) {
    EXPECT_TRUE(l->record_ok) << l->record_error;
    EXPECT_GT(l->nodes, 0u);
    EXPECT_GE(l->nodes, l->pruned_nodes);
    ASSERT_EQ(l->runs.size(), 1u);
    EXPECT_TRUE(std::isfinite(l->runs[0].gain()));
  }
  // One open-loop run serves every level.
  EXPECT_EQ(exact.runs[0].open_loop, noisy.runs[0].open_loop);
  // Noise of twice the stated sigma: readings of one state spread by about 2 sigma on the
  // encoders (the true angles repeat far better), and more same-state pairs fall beyond Delta.
  // What the noise adds to the motion's own spread (independent: variances add).
  const double added =
      std::sqrt(std::pow(noisy.spread.encoder_reading, 2) - std::pow(noisy.spread.encoder_true, 2));
  EXPECT_NEAR(added, 2.0, 0.15);
  EXPECT_DOUBLE_EQ(exact.spread.encoder_reading, exact.spread.encoder_true);
  EXPECT_GT(noisy.spread.beyond_delta_reading, exact.spread.beyond_delta_reading);
  EXPECT_GT(noisy.spread.pairs, 0);
  // More nodes under noise: states that are the same no longer fall within Delta.
  EXPECT_GT(noisy.nodes, exact.nodes);
  const nlohmann::json j = sensor_noise_json(r);
  EXPECT_EQ(j.at("levels").size(), 2u);
  EXPECT_TRUE(j.at("levels")[0].at("sensor_noise").is_null());
  EXPECT_NE(sensor_noise_table(r).find("| S=2 |"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sg
