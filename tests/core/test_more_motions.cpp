// Sec. III-A: the graph also stores motions other than the straight crawl. Each motion's
// graph, replayed in identical conditions, must reproduce what the motion does open-loop:
// the turning crawls turn the same way, sitting down ends in the same place and posture,
// turning over ends on the back in the same posture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/experiment/graph_runs.h"
#include "core/graph/graph_pruning.h"
#include "keyframes/motion_file.h"
#include "robot_fixture.h"

namespace sg {
namespace {

Motion motion(const std::string& name) {
  return test::motion_asset(name);
}

struct Both {
  RunResult open_loop, graph;
};

constexpr double kDeg = M_PI / 180.0;

Both open_loop_and_graph(const Motion& m, int executions, double duration) {
  RecordOptions record;
  record.executions = executions;
  RecordResult rec = record_graph(test::humanoid(), m, Condition{}, SimConfig{}, record);
  EXPECT_TRUE(rec.ok) << rec.error;
  const MotionGraph pruned = prune(*rec.graph);
  RunOptions run;
  run.duration = duration;
  Both b;
  b.open_loop = run_open_loop(test::humanoid(), m, Condition{}, SimConfig{}, run);
  b.graph = replay_graph(test::humanoid(), pruned, Condition{}, SimConfig{}, run).run;
  EXPECT_TRUE(b.open_loop.ok && b.graph.ok);
  // The numbers docs/motions.md quotes, printed so that they can be checked against it.
  std::printf(
      "%s: graph %zu nodes, %zu edges (pruned %zu); heading open-loop %+.1f deg, "
      "graph %+.1f deg; final torso elevation %.1f / %.1f deg, front z %+.3f / %+.3f; COM "
      "%.3f m apart, joints at most %.1f deg apart\n",
      m.name.c_str(), rec.graph->node_count(), rec.graph->edge_count(), pruned.edge_count(),
      b.open_loop.heading_change_rad / kDeg, b.graph.heading_change_rad / kDeg,
      b.open_loop.final_torso_elevation_rad / kDeg, b.graph.final_torso_elevation_rad / kDeg,
      b.open_loop.final_torso_front_z, b.graph.final_torso_front_z,
      (b.graph.com_end - b.open_loop.com_end).norm(),
      (b.graph.final_posture - b.open_loop.final_posture).cwiseAbs().maxCoeff() / kDeg);
  return b;
}

// Tolerance: open-loop, the turning crawls turn 84 and -99 degrees in 20 s (hip_yaw_sweep
// = +-13, docs/motions.md); seeds 1-3 give 81 to 102 either way, so 30 is a clear margin. The
// replays turn further, +208 and -247 degrees (shortcuts speed the gait up, as on the straight
// crawl), but the straight crawl's own replay drifts +27 degrees in 20 s: the replay is asked
// to turn the same way by 60 degrees, beyond that drift, not to match the open-loop angle.
TEST(MoreMotions, CrawlTurningLeftTurnsLeftThroughItsGraph) {
  const Both b = open_loop_and_graph(motion("crawl_left"), 20, 20);
  EXPECT_GT(b.open_loop.heading_change_rad, 30 * kDeg);
  EXPECT_LT(b.open_loop.fall_time_s, 0.0);
  EXPECT_GT(b.open_loop.forward_progress_m, 0.5);  // crawls on an arc, does not spin in place
  EXPECT_GT(b.graph.heading_change_rad, 60 * kDeg);
  EXPECT_LT(b.graph.fall_time_s, 0.0);
}

TEST(MoreMotions, CrawlTurningRightTurnsRightThroughItsGraph) {
  const Both b = open_loop_and_graph(motion("crawl_right"), 20, 20);
  EXPECT_LT(b.open_loop.heading_change_rad, -30 * kDeg);
  EXPECT_LT(b.open_loop.fall_time_s, 0.0);
  EXPECT_GT(b.open_loop.forward_progress_m, 0.5);
  EXPECT_LT(b.graph.heading_change_rad, -60 * kDeg);
  EXPECT_LT(b.graph.fall_time_s, 0.0);
}

// The series kept with the trajectory: one roll and one unwrapped heading per COM sample, the
// heading ending at the run's turn; an upright crawl's roll stays small.
TEST(MoreMotions, TheTrajectoryKeepsTheTorsosRollAndItsTurnSoFar) {
  RunOptions run;
  run.duration = 6;
  run.keep_trajectory = true;
  const RunResult r =
      run_open_loop(test::humanoid(), motion("crawl_left"), Condition{}, SimConfig{}, run);
  ASSERT_TRUE(r.ok);
  ASSERT_GT(r.com_trajectory.size(), 100u);
  EXPECT_EQ(r.torso_roll_rad.size(), r.com_trajectory.size());
  ASSERT_EQ(r.torso_heading_rad.size(), r.com_trajectory.size());
  EXPECT_DOUBLE_EQ(r.torso_heading_rad.back(), r.heading_change_rad);
  EXPECT_GT(r.torso_heading_rad.back(), 10 * kDeg);  // it turns left
  for (double roll : r.torso_roll_rad) EXPECT_LT(std::abs(roll), 30 * kDeg);
}

// Tolerance: final torso elevation within 10 degrees, COM within 2 cm of the open-loop run.
TEST(MoreMotions, SittingDownEndsInTheSamePostureThroughItsGraph) {
  const Motion m = motion("sit_down");
  EXPECT_FALSE(m.loop);
  const Both b = open_loop_and_graph(m, 10, 8);
  EXPECT_NEAR(b.graph.final_torso_elevation_rad, b.open_loop.final_torso_elevation_rad, 10 * kDeg);
  EXPECT_LT((b.graph.com_end - b.open_loop.com_end).norm(), 0.02);
  EXPECT_LT(b.open_loop.com_end.z(), 0.09);  // down on the floor, not standing (COM ~20 cm)
}

// The robot starts prone on hands and knees (torso front axis pointing down, front z = -0.95)
// and rolls over its left side onto its back (front z +0.975 open-loop, docs/motions.md).
// Tolerance: both runs end chest up, front z > 0.9 (the chest within 26 degrees of straight
// up), the replay within 0.05 of the open-loop front z, 10 degrees of its torso elevation and
// heading and 5 degrees in every joint. Its COM only within 10 cm: the roll carries the COM
// 32 cm sideways, and the replay, slower through the graph's nodes, rolls past 60 degrees
// 0.47 s later than the open-loop run and lands 5 cm from it (3.8 cm in x, 3.3 cm in y).
TEST(MoreMotions, TurningOverEndsOnItsBackThroughItsGraph) {
  const Motion m = motion("turn_over");
  EXPECT_FALSE(m.loop);
  const Both b = open_loop_and_graph(m, 10, 8);
  EXPECT_GT(b.open_loop.final_torso_front_z, 0.9);
  EXPECT_GT(b.graph.final_torso_front_z, 0.9);
  EXPECT_NEAR(b.graph.final_torso_front_z, b.open_loop.final_torso_front_z, 0.05);
  EXPECT_NEAR(b.graph.final_torso_elevation_rad, b.open_loop.final_torso_elevation_rad, 10 * kDeg);
  EXPECT_NEAR(b.graph.heading_change_rad, b.open_loop.heading_change_rad, 10 * kDeg);
  EXPECT_LT((b.graph.final_posture - b.open_loop.final_posture).cwiseAbs().maxCoeff(), 5 * kDeg);
  EXPECT_GE(b.graph.fall_time_s, 0.0);  // it did roll over, through the side
  EXPECT_NEAR(b.graph.fall_time_s, b.open_loop.fall_time_s, 1.0);
  EXPECT_LT((b.graph.com_end - b.open_loop.com_end).norm(), 0.10);
}

}  // namespace
}  // namespace sg
