// The player's decision log and tempo (core/graph/decision.h), on hand-made graphs: each branch
// of Sec. II-B with the channel that sets the distance, worked out by hand.
#include <gtest/gtest.h>

#include "core/experiment/decision_log.h"
#include "core/graph/graph_player.h"

namespace sg {
namespace {

// Two joints and two FSRs, 3 sigma = 1 (rad, N); time scale 50 ms; Delta 2; samples and dwell
// bins of 10 ms; a cycle of 1 s. A node is +-2 rad, +-2 N and +-100 ms wide.
GraphMetadata metadata() {
  GraphMetadata m;
  m.joint_names = {"hip", "knee"};
  m.fsr_names = {"hand", "foot"};
  m.encoder_sigma = Eigen::VectorXd::Constant(2, 1.0 / 3.0);
  m.fsr_sigma = Eigen::VectorXd::Constant(2, 1.0 / 3.0);
  m.Delta = 2.0;
  m.period = 1.0;
  m.sample_period = 0.01;
  m.dwell_bin_width = 0.01;
  return m;
}

Eigen::VectorXd v2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}

NodeId node(MotionGraph& g, double hip, double time) {
  return g.add_node({v2(hip, 0.0), v2(0.0, 0.0), time}, 0.0, 0, Origin::Offline);
}

EdgeId edge(MotionGraph& g, NodeId from, NodeId to, std::int64_t mode_bin) {
  const EdgeId e = g.add_edge(from, to, Origin::Offline);
  g.edge(e).weight = 1;
  g.edge(e).dwell.add(mode_bin, 1);
  return e;
}

TEST(Decisions, EachBranchIsLoggedWithTheChannelThatSetTheDistance) {
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 4.0, 0.04);
  const NodeId n2 = node(g, 5.0, 0.5);
  edge(g, n0, n1, 4);  // 40 ms
  GraphPlayer player(g, {.index = IndexKind::LinearScan, .record_decisions = true});
  player.begin(v2(0.0, 0.0), v2(0.0, 0.0), 0.0);

  // 1. On n0 with the knee 1.5 rad off: inside Delta, the edge n0 -> n1; the distance 1.5 is
  //    set by the knee (axis 1).
  player.step(v2(0.0, 1.5), v2(0.0, 0.0), 0.0);
  // 2. At 40 ms the edge is over; the robot is on n1 but the foot presses 3 N: outside Delta
  //    (distance 3, axis 3 = the foot; n0 is 4 away by the hip). No node lies within the time
  //    rule's horizon (0.2 s: two hypercubes' time span) after t* = 0.04, so the next node in
  //    motion time is reached: n2 at 0.5 s.
  for (int k = 1; k <= 4; ++k) player.step(v2(4.0, 0.0), v2(0.0, 3.0), 0.01 * k);
  // 3. At 90 ms the reach is over; the robot is exactly on n2 (t* = 0.5): inside Delta, but
  //    n2 has no out-edge: inside-no-edge, the distance 0 (its axis: the first); the next node
  //    in motion time is n0, at 0 of the next cycle.
  for (int k = 5; k <= 9; ++k) player.step(v2(5.0, 0.0), v2(0.0, 0.0), 0.01 * k);

  const std::vector<Decision>& d = player.decisions();
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].branch, DecisionBranch::Edge);
  EXPECT_EQ(d[0].nearest, n0);
  EXPECT_DOUBLE_EQ(d[0].distance, 1.5);
  EXPECT_EQ(d[0].distance_axis, 1u);
  EXPECT_EQ(d[0].target, n1);
  EXPECT_DOUBLE_EQ(d[0].t_star_before, 0.0);
  EXPECT_DOUBLE_EQ(d[0].t_star_after, 0.04);
  EXPECT_DOUBLE_EQ(d[0].duration, 0.04);

  EXPECT_EQ(d[1].branch, DecisionBranch::OutsideReach);
  EXPECT_NEAR(d[1].clock, 0.04, 1e-12);
  EXPECT_EQ(d[1].nearest, n1);
  EXPECT_DOUBLE_EQ(d[1].distance, 3.0);
  EXPECT_EQ(d[1].distance_axis, 3u);
  EXPECT_EQ(d[1].target, n2);
  EXPECT_DOUBLE_EQ(d[1].t_star_after, 0.5);
  EXPECT_DOUBLE_EQ(d[1].duration, 0.05);

  EXPECT_EQ(d[2].branch, DecisionBranch::InsideNoEdge);
  EXPECT_EQ(d[2].nearest, n2);
  EXPECT_DOUBLE_EQ(d[2].distance, 0.0);
  EXPECT_EQ(d[2].target, n0);
  EXPECT_DOUBLE_EQ(d[2].t_star_before, 0.5);
  EXPECT_DOUBLE_EQ(d[2].t_star_after, 0.0);

  const DecisionCounts& c = player.stats().decisions;
  EXPECT_EQ(c.total(), 3);
  EXPECT_EQ(c.per_branch[static_cast<int>(DecisionBranch::Edge)], 1);
  EXPECT_EQ(c.per_branch[static_cast<int>(DecisionBranch::OutsideReach)], 1);
  EXPECT_EQ(c.per_branch[static_cast<int>(DecisionBranch::InsideNoEdge)], 1);
  EXPECT_EQ(c.per_branch[static_cast<int>(DecisionBranch::Hold)], 0);
  EXPECT_EQ(c.per_axis[1], 1);  // knee
  EXPECT_EQ(c.per_axis[3], 1);  // foot
  EXPECT_EQ(c.per_kind(g.metadata(), ChannelKind::Joint), 2);
  EXPECT_EQ(c.per_kind(g.metadata(), ChannelKind::Force), 1);
  EXPECT_DOUBLE_EQ(c.distance_sum[static_cast<int>(DecisionBranch::OutsideReach)], 3.0);

  // t* went 0 -> 0.04 -> 0.5 -> 1.0 (0 of the next cycle) in 0.1 s of clock.
  EXPECT_NEAR(player.stats().virtual_time_advance, 1.0, 1e-12);
  EXPECT_NEAR(player.stats().elapsed, 0.1, 1e-12);
  EXPECT_NEAR(player.stats().tempo(), 10.0, 1e-9);
}

TEST(Decisions, TheTimeChannelSetsTheDistanceWhenTheRobotIsLate) {
  // The robot sits exactly in n0's posture, but t* is 150 ms past n0: the time coordinate is
  // 3 units away, more than any sensor.
  MotionGraph g(metadata());
  node(g, 0.0, 0.0);
  node(g, 4.0, 0.5);
  GraphPlayer player(g, {.index = IndexKind::KdTree, .record_decisions = true});
  player.begin(v2(0.0, 0.0), v2(0.0, 0.0), 0.0, 0.15);
  player.step(v2(0.0, 0.0), v2(0.0, 0.0), 0.0);
  ASSERT_EQ(player.decisions().size(), 1u);
  EXPECT_EQ(player.decisions()[0].distance_axis, 4u);
  EXPECT_EQ(state_channel(g.metadata(), 4).kind, ChannelKind::Time);
  EXPECT_NEAR(player.decisions()[0].distance, 3.0, 1e-9);
}

TEST(Decisions, AReplayThatFollowsItsEdgesKeepsTheRecordedTempo) {
  // Nodes every 100 ms round a 1 s cycle, each edge's dwell mode 100 ms: a robot that tracks
  // perfectly advances t* by exactly the clock. With dwell modes of 200 ms the same graph is
  // replayed at half tempo.
  for (const std::int64_t bins : {10, 20}) {
    MotionGraph g(metadata());
    for (int i = 0; i < 10; ++i) node(g, 0.4 * i, 0.1 * i);
    for (int i = 0; i < 10; ++i) edge(g, i, (i + 1) % 10, bins);
    GraphPlayer player(g, {.index = IndexKind::LinearScan});
    Eigen::VectorXd angles = v2(0.0, 0.0);
    player.begin(angles, v2(0.0, 0.0), 0.0);
    for (int k = 0; k < 400; ++k) {
      // The robot reaches each command's target at its end (encoders read the targets).
      angles = player.step(angles, v2(0.0, 0.0), 0.01 * k);
    }
    EXPECT_EQ(player.stats().reach_commands, 0) << bins;
    EXPECT_NEAR(player.stats().tempo(), 10.0 / static_cast<double>(bins), 0.03) << bins;
  }
}

TEST(Decisions, TheCsvHasOneRowPerDecisionNamedByChannel) {
  const GraphMetadata m = metadata();
  std::vector<Decision> d(2);
  d[0] = {0.0, DecisionBranch::Edge, 3, 1.25, 1, NodeId{4}, 0.0, 0.04, 0.04};
  d[1] = {0.04, DecisionBranch::Hold, 4, 2.5, 2, std::nullopt, 0.96, 0.96, 0.05};
  const std::string csv = decisions_csv(d, m);
  EXPECT_EQ(csv,
            "clock_s,branch,nearest,distance,channel_kind,channel,target,t_star_before_s,"
            "t_star_after_s,t_star_advance_s,duration_s\n"
            "0.000,edge,3,1.2500,joint,knee,4,0.0000,0.0400,0.0400,0.0400\n"
            "0.040,hold,4,2.5000,force,hand,,0.9600,0.9600,0.0000,0.0500\n");
  EXPECT_THROW(state_channel(m, 5), std::out_of_range);
}

}  // namespace
}  // namespace sg
