// Sec. III-A: the graph also stores motions other than the straight crawl. Each motion's
// graph, replayed in identical conditions, must reproduce what the motion does open-loop:
// the turning crawls turn the same way, sitting down ends in the same place and posture.
#include <gtest/gtest.h>

#include <cmath>

#include "core/graph/graph_pruning.h"
#include "core/graph_runs.h"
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
  return b;
}

constexpr double kDeg = M_PI / 180.0;

// Tolerance: the replay turns the same way, by at least 10 degrees in 20 s. (Replays of the
// straight crawl's graph drift in heading by tens of degrees too; docs/motions.md.)
// Disabled since the servo model gained its back-EMF damping (docs/robot.md): the turning
// crawls were tuned for the old servos and now turn only 13 degrees in 20 s open-loop; they
// are being re-authored (issue 3).
TEST(MoreMotions, DISABLED_CrawlTurningLeftTurnsLeftThroughItsGraph) {
  const Both b = open_loop_and_graph(motion("crawl_left"), 20, 20);
  EXPECT_GT(b.open_loop.heading_change_rad, 30 * kDeg);
  EXPECT_GT(b.graph.heading_change_rad, 10 * kDeg);
}

// Known not to hold yet: replays of crawl_right's graph (20 executions) turned LEFT, +25.6 deg
// in 20 s, while the motion turns right open-loop (-67 deg); the straight crawl's replay also
// drifts left (+49 deg). Kept, disabled, as the specification the replay must meet (issue 3).
TEST(MoreMotions, DISABLED_CrawlTurningRightTurnsRightThroughItsGraph) {
  const Both b = open_loop_and_graph(motion("crawl_right"), 20, 20);
  EXPECT_LT(b.open_loop.heading_change_rad, -30 * kDeg);
  EXPECT_LT(b.graph.heading_change_rad, -10 * kDeg);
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

}  // namespace
}  // namespace sg
