// Motion reproduction (Sec. II-B) on hand-made graphs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/graph/graph_player.h"
#include "core/graph/graph_pruning.h"
#include "core/graph/graph_recorder.h"

namespace sg {
namespace {

// One joint and one FSR with 3 sigma = 1 (rad, N), the paper's 50 ms time scale, Delta = 2,
// samples and dwell bins of 10 ms. So a node is +-2 rad, +-2 N and +-100 ms wide.
GraphMetadata metadata(double period = 0.0, double time_scale = 0.05) {
  GraphMetadata m;
  m.joint_names = {"knee"};
  m.fsr_names = {"foot"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0 / 3.0);
  m.fsr_sigma = Eigen::VectorXd::Constant(1, 1.0 / 3.0);
  m.time_scale = time_scale;
  m.Delta = 2.0;
  m.period = period;
  m.sample_period = 0.01;
  m.dwell_bin_width = 0.01;
  return m;
}

Eigen::VectorXd q(double angle) {
  return Eigen::VectorXd::Constant(1, angle);
}
const Eigen::VectorXd kNoForce = Eigen::VectorXd::Zero(1);

NodeId node(MotionGraph& g, double angle, double time) {
  return g.add_node({q(angle), kNoForce, time}, 0.0, 0, Origin::Offline);
}

EdgeId edge(MotionGraph& g, NodeId from, NodeId to, std::int64_t weight, std::int64_t mode_bin) {
  const EdgeId e = g.add_edge(from, to, Origin::Offline);
  g.edge(e).weight = weight;
  g.edge(e).dwell.add(mode_bin, weight);
  return e;
}

TEST(GraphPlayer, AFailedTransitionFallsBackToTheVirtualTimeRule) {
  // n0 -> n1 is a small step (0.5 rad, 20 ms): inside n0's hypercube and n1's alike. If the
  // robot stays at n0 after the command, n0 is still the nearest node; taking n0 -> n1 again
  // would repeat for ever. Instead the nearest node later than t* (= n1's time) is reached.
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 0.5, 0.02);
  const NodeId n2 = node(g, 1.8, 0.12);
  edge(g, n0, n1, 4, 2);
  edge(g, n1, n2, 4, 2);
  GraphPlayer player(g, {.index = IndexKind::LinearScan});
  player.begin(q(0.0), kNoForce, 0.0);
  player.step(q(0.0), kNoForce, 0.0);
  EXPECT_EQ(player.command().kind, CommandKind::Edge);
  EXPECT_EQ(player.command().target, n1);
  player.step(q(0.0), kNoForce, 0.01);
  // The command is over; the robot did not move: still nearest to n0 (time 0.02 is t*).
  player.step(q(0.0), kNoForce, 0.02);
  EXPECT_EQ(player.command().nearest, n0);
  EXPECT_TRUE(player.command().inside_delta);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_EQ(player.command().target, n2);  // n1's time is not after t*; n2's is
  EXPECT_DOUBLE_EQ(player.virtual_time(), 0.12);
  EXPECT_EQ(player.stats().stalled_edges, 1);
}

TEST(GraphPlayer, InsideDeltaTakesTheHeaviestEdgeLinearlyOverItsMode) {
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 1.0, 0.08);
  const NodeId n2 = node(g, -1.0, 0.08);
  const NodeId n3 = node(g, -2.0, 0.16);
  edge(g, n0, n1, 3, 3);                       // lighter
  const EdgeId heavy = edge(g, n0, n2, 5, 4);  // mode 4 bins = 40 ms
  const EdgeId next = edge(g, n2, n3, 1, 2);   // mode 20 ms
  GraphPlayer player(g, {.index = IndexKind::LinearScan});
  player.begin(q(0.0), kNoForce, 0.0);

  // Issued at 0 with duration 40 ms; each step returns the reference at the end of its
  // 10 ms hold: -1 * 1/4, 2/4, 3/4, 4/4. The robot is stuck at 0 the whole time, yet the
  // command is not restarted: it runs to its end.
  const double expected[] = {-0.25, -0.5, -0.75, -1.0};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(player.step(q(0.0), kNoForce, 0.01 * k)[0], expected[k], 1e-12) << k;
    EXPECT_EQ(player.command().kind, CommandKind::Edge);
    EXPECT_EQ(player.command().edge, heavy);
    EXPECT_EQ(player.command().target, n2);
    EXPECT_DOUBLE_EQ(player.command().issued_at, 0.0);
    EXPECT_DOUBLE_EQ(player.virtual_time(), 0.08);  // t* <- n_b^t at issue
  }
  // At 40 ms the command is over. The robot has reached n2 (angle -1; its time component is
  // t* = 0.08 = n2's): inside Delta, so n2's edge: -1 -> -2 over 20 ms.
  EXPECT_NEAR(player.step(q(-1.0), kNoForce, 0.04)[0], -1.5, 1e-12);
  EXPECT_EQ(player.command().edge, next);
  EXPECT_TRUE(player.command().inside_delta);
  EXPECT_EQ(player.command().nearest, n2);
  EXPECT_DOUBLE_EQ(player.command().issued_at, 0.04);
  EXPECT_DOUBLE_EQ(player.step(q(-1.5), kNoForce, 0.05)[0], -2.0);
  EXPECT_DOUBLE_EQ(player.virtual_time(), 0.16);
  EXPECT_EQ(player.stats().edge_commands, 2);
  EXPECT_EQ(player.stats().transitions, 1);  // the first one has ended
  EXPECT_NEAR(player.stats().mean_transition_time(), 0.04, 1e-12);
}

TEST(GraphPlayer, CommandsGoToTheRecordedTargetsWhenAsked) {
  // Two nodes whose recording commanded 0.3 rad more than the encoders read (a load the servo
  // held with a standing error). With command_recorded_targets, an edge goes from the tail's
  // commanded targets to the head's, and a reach to the target node's; without, to the angles.
  MotionGraph g(metadata());
  const NodeId n0 = g.add_node({q(0.0), kNoForce, 0.0}, 0.0, 0, Origin::Offline, q(0.3));
  const NodeId n1 = g.add_node({q(1.0), kNoForce, 0.08}, 0.0, 0, Origin::Offline, q(1.3));
  const NodeId far = g.add_node({q(-5.0), kNoForce, 0.5}, 0.0, 0, Origin::Offline, q(-4.7));
  edge(g, n0, n1, 2, 2);
  for (const bool recorded : {false, true}) {
    const double offset = recorded ? 0.3 : 0.0;
    PlayerParams params{.index = IndexKind::LinearScan};
    params.command_recorded_targets = recorded;
    GraphPlayer player(g, params);
    player.begin(q(0.0), kNoForce, 0.0);
    player.step(q(0.0), kNoForce, 0.0);
    EXPECT_EQ(player.command().kind, CommandKind::Edge);
    EXPECT_DOUBLE_EQ(player.command().from[0], 0.0 + offset) << recorded;
    EXPECT_DOUBLE_EQ(player.command().to[0], 1.0 + offset) << recorded;
    // Far from both after the edge (t* = 0.08): the only later node is `far`, reached from
    // the sensed angle.
    player.step(q(0.0), kNoForce, 0.01);
    player.step(q(-3.0), kNoForce, 0.02);
    EXPECT_EQ(player.command().kind, CommandKind::Reach);
    EXPECT_EQ(player.command().target, far);
    EXPECT_DOUBLE_EQ(player.command().from[0], -3.0);
    EXPECT_DOUBLE_EQ(player.command().to[0], -5.0 + offset) << recorded;
  }
  // A node without recorded targets (a version 1 file) is commanded to its angles.
  MotionGraph old(metadata());
  node(old, 0.0, 0.0);
  node(old, 1.0, 0.08);
  edge(old, 0, 1, 2, 2);
  PlayerParams params{.index = IndexKind::LinearScan};
  params.command_recorded_targets = true;
  GraphPlayer player(old, params);
  player.begin(q(0.0), kNoForce, 0.0);
  player.step(q(0.0), kNoForce, 0.0);
  EXPECT_DOUBLE_EQ(player.command().to[0], 1.0);
}

TEST(GraphPlayer, AnEdgeCommandFollowsItsRecordedShapeWhenAsked) {
  // n0 (0 rad) -> n1 (1 rad) over 40 ms, recorded with the targets 0.16 rad above the straight
  // line at every interior knot. Each step's targets are the command 10 ms further on (they
  // hold for the next sample): fractions 0.25, 0.5, 0.75, 1.
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 1.0, 0.04);
  const NodeId far = node(g, -5.0, 0.5);
  const EdgeId e = edge(g, n0, n1, 2, 4);
  g.edge(e).shape.set(Eigen::MatrixXd::Constant(1, EdgeShape::kSegments - 1, 0.16), 2);
  for (const bool shaped : {false, true}) {
    PlayerParams params{.index = IndexKind::LinearScan};
    params.edge_shape = shaped;
    GraphPlayer player(g, params);
    player.begin(q(0.0), kNoForce, 0.0);
    const double bend = shaped ? 0.16 : 0.0;
    EXPECT_NEAR(player.step(q(0.0), kNoForce, 0.00)[0], 0.25 + bend, 1e-12) << shaped;
    EXPECT_EQ(player.command().kind, CommandKind::Edge);
    EXPECT_NEAR(player.step(q(0.1), kNoForce, 0.01)[0], 0.50 + bend, 1e-12) << shaped;
    EXPECT_NEAR(player.step(q(0.3), kNoForce, 0.02)[0], 0.75 + bend, 1e-12) << shaped;
    // The command ends exactly at the head's targets.
    EXPECT_DOUBLE_EQ(player.step(q(0.6), kNoForce, 0.03)[0], 1.0) << shaped;
    // A reach (here to `far`, the only node after t* = 40 ms) is a straight line either way:
    // from -3 to -5 over T_C = 50 ms, a fifth of the way after the first sample.
    EXPECT_NEAR(player.step(q(-3.0), kNoForce, 0.04)[0], -3.4, 1e-12) << shaped;
    EXPECT_EQ(player.command().kind, CommandKind::Reach);
    EXPECT_EQ(player.command().target, far);
    EXPECT_TRUE(player.command().shape.empty());
  }
}

TEST(GraphPlayer, OutsideDeltaSkipsNearerNodesThatAreNotAfterTheVirtualTime) {
  MotionGraph g(metadata());
  node(g, 0.0, 0.0);
  node(g, 1.0, 0.2);
  const NodeId n2 = node(g, 3.0, 0.4);
  const NodeId n3 = node(g, 5.0, 0.6);
  GraphPlayer player(g, {.index = IndexKind::KdTree});
  // Sensed angle 6 at t* = 0.4 s (time coordinate 8). Distances: n2 max(3, 0) = 3,
  // n3 max(1, 4) = 4, n1 max(5, 4) = 5, n0 max(6, 8) = 8. Nearest is n2 at 3 > Delta, but
  // n2's time is not after t*, so the target is n3, the nearest node with n^t > t*.
  player.begin(q(6.0), kNoForce, 0.0, 0.4);
  const double first = player.step(q(6.0), kNoForce, 0.0)[0];
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_FALSE(player.command().inside_delta);
  EXPECT_EQ(player.command().nearest, n2);
  EXPECT_DOUBLE_EQ(player.command().nearest_distance, 3.0);
  EXPECT_EQ(player.command().target, n3);
  EXPECT_DOUBLE_EQ(player.virtual_time(), 0.6);
  // From the sensed 6 to n3's 5 over T_C = 50 ms: 5 samples of 10 ms.
  EXPECT_NEAR(first, 5.8, 1e-12);
  const double rest[] = {5.6, 5.4, 5.2, 5.0};
  for (int k = 1; k <= 4; ++k) {
    EXPECT_NEAR(player.step(q(6.0), kNoForce, 0.01 * k)[0], rest[k - 1], 1e-12) << k;
  }
  EXPECT_EQ(player.stats().reach_commands, 1);
}

TEST(GraphPlayer, AReachCanLastItsTargetsTimeAheadWhenThatIsShorterThanT_C) {
  // The robustness study's reach_takes_time_ahead: a target 20 ms ahead of t* is reached in
  // 20 ms instead of T_C = 50 ms; one 300 ms ahead still takes T_C.
  MotionGraph g(metadata());
  node(g, 0.0, 0.0);
  const NodeId near = node(g, 5.0, 0.42);
  node(g, 9.0, 0.72);
  PlayerParams params{.index = IndexKind::KdTree};
  params.reach_takes_time_ahead = true;
  GraphPlayer player(g, params);
  player.begin(q(6.0), kNoForce, 0.0, 0.4);
  player.step(q(6.0), kNoForce, 0.0);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_EQ(player.command().target, near);
  EXPECT_NEAR(player.command().duration, 0.02, 1e-12);
  // Then far ahead: from 0.42 the next node is 300 ms on, so the reach takes T_C.
  player.step(q(8.5), kNoForce, 0.02);
  player.step(q(8.5), kNoForce, 0.03);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_DOUBLE_EQ(player.command().duration, 0.05);
}

TEST(GraphPlayer, RestartsTheCycleThroughTheThetaRule) {
  // Period 1 s, so Theta = 0.9 s. Times 0, 0.3, 0.6, 0.95 (coordinates 0, 6, 12, 19 of 20).
  MotionGraph g(metadata(1.0));
  const NodeId n0 = node(g, 0.0, 0.0);
  node(g, 1.0, 0.3);
  node(g, 2.0, 0.6);
  const NodeId n3 = node(g, 3.0, 0.95);
  GraphPlayer player(g);
  EXPECT_DOUBLE_EQ(player.Theta(), 0.9);
  // Sensed 6 at t* = 0.95: nearest n3 at 3 > Delta. No node is later than 0.95; n0 is
  // 0.95 s earlier, more than Theta, so the motion restarts there: t* goes back to 0.
  player.begin(q(6.0), kNoForce, 0.0, 0.95);
  player.step(q(6.0), kNoForce, 0.0);
  EXPECT_EQ(player.command().nearest, n3);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_EQ(player.command().target, n0);
  EXPECT_DOUBLE_EQ(player.virtual_time(), 0.0);
}

TEST(GraphPlayer, AnEdgeBackInTimeIsNotTaken) {
  // n1 (t = 0.05) has a heavy edge back to n0 (t = 0.02) and a light one forward to n2.
  // Following the heavy one would set t* back and let the else-branch reach n1 again: the
  // loop the virtual time prevents. So the forward edge is taken, even though lighter.
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.02);
  const NodeId n1 = node(g, 0.5, 0.05);
  const NodeId n2 = node(g, 1.0, 0.08);
  edge(g, n0, n1, 1, 2);
  edge(g, n1, n0, 9, 2);
  edge(g, n1, n2, 2, 3);
  GraphPlayer player(g, {.index = IndexKind::LinearScan});
  player.begin(q(0.5), kNoForce, 0.0, 0.05);
  player.step(q(0.5), kNoForce, 0.0);
  EXPECT_EQ(player.command().kind, CommandKind::Edge);
  EXPECT_EQ(player.command().target, n2);
  EXPECT_DOUBLE_EQ(player.virtual_time(), 0.08);
}

TEST(GraphPlayer, OnTheCycleANodeJustBehindTheVirtualTimeIsNotLater) {
  // Period 1 s, Theta 0.9 s: the horizon is max(1 - 0.9, 2 Delta * 50 ms) = 0.2 s. At
  // t* = 0 the paper's literal n^t > t* would accept n3 at 0.95 s — 50 ms BEHIND in the
  // cycle — and from there the restart case returns to 0: a loop. On the cycle only nodes
  // up to 0.2 s ahead count, so n1 (0.15 s) is reached although n3 is nearer.
  MotionGraph g(metadata(1.0));
  node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 9.0, 0.15);
  node(g, 14.0, 0.5);
  const NodeId n3 = node(g, 5.5, 0.95);
  GraphPlayer player(g, {.index = IndexKind::LinearScan});
  player.begin(q(5.0), kNoForce, 0.0, 0.0);
  player.step(q(5.0), kNoForce, 0.0);
  EXPECT_EQ(player.command().nearest, n3);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_EQ(player.command().target, n1);
}

TEST(GraphPlayer, BeyondTheHorizonTheNextNodeInTimeIsReached) {
  // A gap in the recorded times longer than the 0.2 s horizon: from t* = 0.1 no node is
  // "later", so the motion goes on to the node that comes next in time (0.6), not the nearer
  // one at 0.0.
  MotionGraph g(metadata(1.0));
  node(g, 5.0, 0.0);
  const NodeId n1 = node(g, 20.0, 0.6);
  GraphPlayer player(g, {.index = IndexKind::LinearScan});
  player.begin(q(5.0), kNoForce, 0.0, 0.1);
  player.step(q(5.0), kNoForce, 0.0);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_EQ(player.command().target, n1);
}

TEST(GraphPlayer, HoldsWhenNoNodeSatisfiesTheTimeRule) {
  // The same nodes in a motion that does not repeat: Theta is infinite, nothing is after
  // t* = 0.95, so the targets stay where they were (the sensed 6 at begin) for T_C.
  MotionGraph g(metadata(0.0));
  node(g, 0.0, 0.0);
  node(g, 3.0, 0.95);
  GraphPlayer player(g);
  EXPECT_TRUE(std::isinf(player.Theta()));
  int hook_calls = 0;
  player.set_target_hook([&](Eigen::VectorXd&) { ++hook_calls; });
  player.begin(q(6.0), kNoForce, 0.0, 0.95);
  EXPECT_DOUBLE_EQ(player.step(q(5.5), kNoForce, 0.0)[0], 6.0);
  EXPECT_EQ(player.command().kind, CommandKind::Hold);
  EXPECT_FALSE(player.command().target);
  EXPECT_DOUBLE_EQ(player.virtual_time(), 0.95);
  EXPECT_DOUBLE_EQ(player.command().duration, 0.05);
  EXPECT_EQ(player.stats().hold_commands, 1);
  EXPECT_EQ(hook_calls, 0);  // holding still is not a motor command to perturb
}

TEST(GraphPlayer, ANodeWithoutOutEdgesIsLeftByTheTimeRule) {
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 1.0, 0.1);
  GraphPlayer player(g);
  player.begin(q(0.0), kNoForce, 0.0);
  // Inside Delta of n0 (distance 0), which has no edge: the else branch picks n1 (0.1 > t*).
  player.step(q(0.0), kNoForce, 0.0);
  EXPECT_TRUE(player.command().inside_delta);
  EXPECT_EQ(player.command().nearest, n0);
  EXPECT_EQ(player.command().kind, CommandKind::Reach);
  EXPECT_EQ(player.command().target, n1);
  EXPECT_DOUBLE_EQ(player.command().duration, 0.05);
}

TEST(GraphPlayer, MeasuresTimeAroundTheCycleWhenMatchingNodes) {
  // 10 ms before the end of a 1 s cycle the state is 10 ms from n0 (time 0) around the cycle
  // -- 0.2 time units, inside Delta -- while n1, at the same time as the state but 2.5 rad
  // away, is outside. Measured straight, n0 would be 19.8 units away and n1 the nearest.
  MotionGraph g(metadata(1.0));
  const NodeId n0 = node(g, 0.5, 0.0);
  const NodeId n1 = node(g, 3.0, 0.99);
  const NodeId n2 = node(g, 1.0, 0.05);
  edge(g, n0, n2, 1, 3);
  GraphPlayer player(g);
  player.begin(q(0.5), kNoForce, 0.0, 0.99);
  player.step(q(0.5), kNoForce, 0.0);
  EXPECT_EQ(player.command().nearest, n0);
  EXPECT_NEAR(player.command().nearest_distance, 0.2, 1e-9);
  EXPECT_EQ(player.command().kind, CommandKind::Edge);
  EXPECT_NE(player.command().nearest, n1);
}

TEST(GraphPlayer, TheHookPerturbsTheFinalTargetOfEachNewCommand) {
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 1.0, 0.08);
  edge(g, n0, n1, 1, 2);  // 20 ms
  GraphPlayer player(g);
  int calls = 0;
  player.set_target_hook([&](Eigen::VectorXd& target) {
    ++calls;
    target[0] += 0.1;
  });
  player.begin(q(0.0), kNoForce, 0.0);
  EXPECT_NEAR(player.step(q(0.0), kNoForce, 0.0)[0], 0.55, 1e-12);  // half way to 1.1
  EXPECT_NEAR(player.step(q(0.0), kNoForce, 0.01)[0], 1.1, 1e-12);
  EXPECT_DOUBLE_EQ(player.command().from[0], 0.0);  // the start posture is not perturbed
  EXPECT_EQ(calls, 1);
}

TEST(GraphPlayer, MeanTransitionTimeIsTheMeanIssueToIssueSpan) {
  // Edge of 30 ms, then a Reach of T_C = 50 ms: after both have ended, (30 + 50) / 2 = 40 ms.
  MotionGraph g(metadata());
  const NodeId n0 = node(g, 0.0, 0.0);
  const NodeId n1 = node(g, 1.0, 0.05);
  node(g, 1.5, 0.1);
  edge(g, n0, n1, 1, 3);
  GraphPlayer player(g);
  player.begin(q(0.0), kNoForce, 0.0);
  int k = 0;
  for (; k < 3; ++k) player.step(q(0.0), kNoForce, 0.01 * k);
  // At 30 ms the robot is at n1 (no out-edge): Reach to n2, 50 ms.
  for (; k < 8; ++k) player.step(q(1.0), kNoForce, 0.01 * k);
  EXPECT_EQ(player.stats().transitions, 1);
  player.step(q(1.5), kNoForce, 0.08);  // the Reach ends here
  EXPECT_EQ(player.stats().edge_commands, 1);
  EXPECT_EQ(player.stats().reach_commands, 1);
  EXPECT_EQ(player.stats().transitions, 2);
  EXPECT_NEAR(player.stats().mean_transition_time(), 0.04, 1e-12);
}

TEST(GraphPlayer, RejectsMisuse) {
  MotionGraph empty(metadata());
  EXPECT_THROW(GraphPlayer{empty}, std::invalid_argument);
  MotionGraph g(metadata());
  node(g, 0.0, 0.0);
  GraphPlayer player(g);
  EXPECT_THROW(player.step(q(0.0), kNoForce, 0.0), std::logic_error);
  EXPECT_THROW(player.begin(Eigen::VectorXd::Zero(2), kNoForce, 0.0), std::invalid_argument);
}

TEST(GraphPlayer, APerfectlyTrackingRobotReplaysTheRecordedCycleEdgeByEdge) {
  // Record 5 cycles of a 1 s sine (amplitude 3 rad) sampled every 10 ms, prune, then replay
  // with a robot whose encoders read exactly the targets it was sent. Every decision then
  // finds the robot exactly on the target node (angles equal, time component = t* = the
  // node's time), so every command is an Edge command, and t* keeps wrapping round.
  MotionGraph g(metadata(1.0));
  GraphRecorder rec(g);
  auto sense = [](double t) {
    return SensoryState{q(3.0 * std::sin(2.0 * M_PI * t)), kNoForce, t};
  };
  rec.begin_execution(sense(0.0), 0.0);
  for (int k = 1; k <= 500; ++k) rec.observe(sense(0.01 * k), 0.01 * k);
  const MotionGraph pruned = prune(g);
  GraphPlayer player(pruned);
  Eigen::VectorXd angles = q(0.0);
  player.begin(angles, kNoForce, 0.0);
  int wraps = 0;
  double previous_t = 0.0;
  for (int k = 0; k < 1000; ++k) {
    angles = player.step(angles, kNoForce, 0.01 * k);
    if (player.virtual_time() < previous_t) ++wraps;
    previous_t = player.virtual_time();
  }
  EXPECT_GT(player.stats().edge_commands, 20);
  EXPECT_EQ(player.stats().reach_commands, 0);
  EXPECT_EQ(player.stats().hold_commands, 0);
  EXPECT_GE(wraps, 5);  // 10 s of replay of a 1 s cycle (shortcuts may make it faster)
}

}  // namespace
}  // namespace sg
