// The built-in crawl: it loads against the built-in robot, and played open-loop on flat ground
// it crawls forward on hands and knees — torso off the floor, upright in roll.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/experiment/open_loop_run.h"
#include "keyframes/motion_file.h"
#include "robot_fixture.h"

namespace sg {
namespace {

const Motion& crawl() {
  return test::crawl_motion();
}

TEST(Crawl, IsAPeriodicMotionOfTheBuiltInRobot) {
  EXPECT_TRUE(crawl().loop);
  EXPECT_GT(crawl().period, 0.5);
  EXPECT_EQ(crawl().joints.size(), 22u);
}

TEST(Crawl, ShortOpenLoopRunMovesForwardOnHandsAndKnees) {
  RunOptions options;
  options.duration = 12;
  const RunResult r = run_open_loop(test::humanoid(), crawl(), Condition{}, SimConfig{}, options);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.forward_progress_m, 0.3);  // > 2.5 cm/s over 12 s
  EXPECT_GT(r.mean_velocity_cm_s, 3.0);
  EXPECT_TRUE(r.velocity_measured);
  EXPECT_EQ(r.summary().find("n/a"), std::string::npos) << r.summary();
  EXPECT_LT(std::abs(r.com_end.y() - r.com_start.y()),
            0.5 * r.forward_progress_m);       // mostly straight
  EXPECT_LT(r.fall_time_s, 0.0);               // never rolled over
  EXPECT_GT(r.mean_com_height_m, 0.08);        // not sliding on its belly
  EXPECT_LT(r.mean_torso_elevation_rad, 0.6);  // prone, not sitting up
}

TEST(Crawl, ARunShorterThanTwoWindowsHasNoMeanVelocity) {
  // v(t) starts at 2T = 8 s: a 3 s run says so instead of showing 0.00 cm/s.
  RunOptions options;
  options.duration = 3;
  const RunResult r = run_open_loop(test::humanoid(), crawl(), Condition{}, SimConfig{}, options);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.velocity_measured);
  EXPECT_NE(r.summary().find("mean velocity n/a"), std::string::npos) << r.summary();
  EXPECT_EQ(r.to_json(false)["velocity_measured"], false);
}

TEST(Crawl, SameSeedSameResult) {
  RunOptions options;
  options.duration = 3;
  const RunResult a =
      run_open_loop(test::humanoid(), crawl(), Condition::parse("rough"), SimConfig{}, options);
  const RunResult b =
      run_open_loop(test::humanoid(), crawl(), Condition::parse("rough"), SimConfig{}, options);
  EXPECT_EQ(a.com_end, b.com_end);
}

}  // namespace
}  // namespace sg
