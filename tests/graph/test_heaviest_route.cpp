// The route of heaviest transitions (core/graph/heaviest_route.h) on graphs made by hand:
// where it goes, how it ends (a cycle, a dead end, the length limit), ties, and its playback.
#include <gtest/gtest.h>

#include "core/graph/heaviest_route.h"

namespace sg {
namespace {

// n nodes at times 0, 0.1, ... (period 1 s), angle i on the one joint; edges added by hand.
MotionGraph nodes(int n) {
  GraphMetadata m;
  m.motion_name = "hand-made";
  m.joint_names = {"j"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.period = 1.0;
  MotionGraph g(m);
  for (int i = 0; i < n; ++i)
    g.add_node({Eigen::VectorXd::Constant(1, 10.0 * i), Eigen::VectorXd(0), 0.1 * i}, 0, 0,
               Origin::Offline);
  return g;
}

EdgeId edge(MotionGraph& g, NodeId from, NodeId to, std::int64_t weight, double dwell_s = 0) {
  const EdgeId e = g.add_edge(from, to, Origin::Offline);
  g.edge(e).weight = weight;
  if (dwell_s > 0) g.edge(e).dwell.record(dwell_s);
  return e;
}

TEST(HeaviestRoute, FollowsTheHeaviestEdgeUntilANodeRepeats) {
  MotionGraph g = nodes(5);
  edge(g, 0, 1, 5);
  edge(g, 0, 2, 9);  // heavier: taken
  const EdgeId a = edge(g, 2, 3, 4);
  edge(g, 2, 4, 1);
  const EdgeId back = edge(g, 3, 0, 7);  // back to the start: a cycle
  edge(g, 1, 3, 8);
  const HeaviestRoute r = heaviest_route(g, 0, 100);
  EXPECT_EQ(r.nodes, (std::vector<NodeId>{0, 2, 3}));
  EXPECT_EQ(r.edges, (std::vector<EdgeId>{1, a}));
  EXPECT_EQ(r.end, HeaviestRoute::End::Repeats);
  ASSERT_TRUE(r.closing_edge);
  EXPECT_EQ(*r.closing_edge, back);
  EXPECT_EQ(r.all_edges(), (std::vector<EdgeId>{1, a, back}));
}

TEST(HeaviestRoute, ACycleThatDoesNotReturnToTheStartEndsWhereItWouldRepeat) {
  MotionGraph g = nodes(4);
  edge(g, 0, 1, 1);
  edge(g, 1, 2, 1);
  edge(g, 2, 3, 1);
  const EdgeId loop = edge(g, 3, 1, 1);  // 1 -> 2 -> 3 -> 1: the route enters it at 1
  const HeaviestRoute r = heaviest_route(g, 0, 100);
  EXPECT_EQ(r.nodes, (std::vector<NodeId>{0, 1, 2, 3}));
  EXPECT_EQ(r.closing_edge, loop);
}

TEST(HeaviestRoute, TiesGoToTheEdgeMadeFirstAndUntakenEdgesAreNeverFollowed) {
  MotionGraph g = nodes(4);
  edge(g, 0, 3, 6);
  edge(g, 0, 1, 6);  // the same weight, made later: not taken
  edge(g, 3, 2, 0);  // never taken: a dead end at 3
  const HeaviestRoute r = heaviest_route(g, 0, 100);
  EXPECT_EQ(r.nodes, (std::vector<NodeId>{0, 3}));
  EXPECT_EQ(r.end, HeaviestRoute::End::NoOutEdge);
  EXPECT_FALSE(r.closing_edge);
}

TEST(HeaviestRoute, StopsAtTheLengthLimitAndRefusesANodeNotInTheGraph) {
  MotionGraph g = nodes(5);
  for (NodeId i = 0; i < 4; ++i) edge(g, i, i + 1, 2);
  const HeaviestRoute r = heaviest_route(g, 0, 2);
  EXPECT_EQ(r.nodes, (std::vector<NodeId>{0, 1, 2}));
  EXPECT_EQ(r.end, HeaviestRoute::End::LengthLimit);
  EXPECT_EQ(heaviest_route(g, 4, 10).nodes, (std::vector<NodeId>{4}));  // no out-edge
  EXPECT_THROW(heaviest_route(g, 5, 10), std::out_of_range);
}

TEST(HeaviestRoute, PlaybackTakesEachEdgesDwellModeAndInterpolatesTheAngles) {
  MotionGraph g = nodes(3);
  edge(g, 0, 1, 3, 0.2);  // 200 ms on node 0 before going to 1
  edge(g, 1, 2, 3);       // no dwell: the time between the nodes, 0.1 s
  edge(g, 2, 0, 3);       // no dwell, back around the 1 s period: 0.8 s
  const HeaviestRoute r = heaviest_route(g, 0, 10);
  ASSERT_EQ(r.all_edges().size(), 3u);
  EXPECT_NEAR(transition_seconds(g, 0), 0.2, 1e-9);
  EXPECT_NEAR(transition_seconds(g, 1), 0.1, 1e-9);
  EXPECT_NEAR(transition_seconds(g, 2), 0.8, 1e-9);
  EXPECT_NEAR(route_seconds(g, r), 1.1, 1e-9);

  const RoutePoint start = route_point(g, r, 0);
  EXPECT_EQ(start.tail, 0u);
  EXPECT_EQ(start.current, 0u);
  const RoutePoint mid = route_point(g, r, 0.15);  // three quarters of 0 -> 1
  EXPECT_EQ(mid.step, 0u);
  EXPECT_NEAR(mid.fraction, 0.75, 1e-9);
  EXPECT_NEAR(route_angles(g, mid)[0], 7.5, 1e-9);  // 0 -> 10
  const RoutePoint second = route_point(g, r, 0.25);
  EXPECT_EQ(second.step, 1u);
  EXPECT_EQ(second.current, 1u);
  EXPECT_NEAR(route_angles(g, second)[0], 15, 1e-9);  // half of 10 -> 20
  const RoutePoint end = route_point(g, r, 5);
  EXPECT_TRUE(end.finished);
  EXPECT_EQ(end.current, 0u);  // the closing edge brought it back
  EXPECT_NEAR(route_angles(g, end)[0], 0, 1e-9);
}

TEST(HeaviestRoute, AOneNodeRouteStaysOnItsNode) {
  MotionGraph g = nodes(2);
  const HeaviestRoute r = heaviest_route(g, 1, 10);
  const RoutePoint p = route_point(g, r, 0.3);
  EXPECT_TRUE(p.finished);
  EXPECT_EQ(p.current, 1u);
  EXPECT_NEAR(route_angles(g, p)[0], 10, 1e-9);
  EXPECT_EQ(route_seconds(g, r), 0);
}

}  // namespace
}  // namespace sg
