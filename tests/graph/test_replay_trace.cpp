// Online bookkeeping for Fig. 4: visited offline nodes, online-only nodes and edges.
#include <gtest/gtest.h>

#include "core/graph/graph_file.h"
#include "core/graph/graph_player.h"
#include "core/graph/graph_pruning.h"
#include "core/graph/replay_trace.h"
#include "tests/graph/one_joint_chain.h"

namespace sg {
namespace {

using one_joint::chain;
using one_joint::kNone;
using one_joint::metadata;
using one_joint::q;

TEST(ReplayTrace, StartsAsTheOfflineGraphWithZeroCounters) {
  MotionGraph offline = chain();
  offline.node(1).visits = 7;
  const MotionGraph trace = make_trace_graph(offline);
  ASSERT_EQ(trace.node_count(), 3u);
  ASSERT_EQ(trace.edge_count(), 2u);
  EXPECT_EQ(trace.node(1).visits, 0);
  EXPECT_EQ(trace.edge(0).weight, 0);
  EXPECT_TRUE(trace.edge(0).dwell.empty());
  EXPECT_EQ(trace.node(2).centre, offline.node(2).centre);
}

TEST(ReplayTrace, RecordsVisitedOfflineNodesAndClustersUnknownStates) {
  const MotionGraph offline = chain();
  ReplayTrace trace(offline);
  // Sensed: n0, n1, then 20 rad (no node within Delta: online node n3), 20.5 (still n3's
  // hypercube), then back to n2. Times stay small, so angles decide.
  trace.begin({q(0.0), kNone, 0.0}, 0.0);
  trace.observe({q(3.1), kNone, 0.05}, 0.05);
  trace.observe({q(20.0), kNone, 0.06}, 0.06);
  trace.observe({q(20.5), kNone, 0.07}, 0.07);
  trace.observe({q(6.2), kNone, 0.1}, 0.1);
  EXPECT_EQ(trace.visited_offline_nodes(), (std::vector<NodeId>{0, 1, 2}));
  EXPECT_EQ(trace.online_nodes(), (std::vector<NodeId>{3}));
  const MotionGraph& g = trace.graph();
  EXPECT_EQ(g.node(3).origin, Origin::Online);
  EXPECT_DOUBLE_EQ(g.node(3).angles[0], 20.0);
  // 0->1 was offline knowledge, taken once online; 1->3 and 3->2 are new, online edges.
  EXPECT_EQ(g.edge(0).weight, 1);
  EXPECT_EQ(g.edge(0).origin, Origin::Offline);
  EXPECT_EQ(g.edge(1).weight, 0);  // 1->2 not taken
  const EdgeId to_online = *g.find_edge(1, 3);
  const EdgeId from_online = *g.find_edge(3, 2);
  EXPECT_EQ(g.edge(to_online).origin, Origin::Online);
  EXPECT_EQ(g.edge(from_online).origin, Origin::Online);
  // Dwell on n3: entered at 0.06, left at 0.1 -> 4 bins.
  EXPECT_EQ(g.edge(from_online).dwell.mode_bin(), 4);
  EXPECT_EQ(g.metadata().executions, 1);
}

TEST(ReplayTrace, ThePlayerFeedsItTheSensedStatesWithTheVirtualTime) {
  const MotionGraph offline = chain();
  GraphPlayer player(offline);
  player.begin(q(0.0), kNone, 0.0);
  player.step(q(0.0), kNone, 0.0);
  player.step(q(20.0), kNone, 0.01);  // pushed far off the graph
  ASSERT_NE(player.trace(), nullptr);
  EXPECT_EQ(player.trace()->visited_offline_nodes(), (std::vector<NodeId>{0}));
  ASSERT_EQ(player.trace()->online_nodes(), (std::vector<NodeId>{3}));
  // The online node's time is t* when it was sensed: n1's time, set by the first command.
  EXPECT_DOUBLE_EQ(player.trace()->graph().node(3).time, 0.05);
  GraphPlayer untraced(offline, {.record_trace = false});
  EXPECT_EQ(untraced.trace(), nullptr);
}

TEST(ReplayTrace, ATraceOfAPrunedGraphSavesAndLoadsAgain) {
  // Replay always runs on a pruned graph; its trace then gains a second out-edge on n1 and a
  // second dwell bin on 0->1, which a file marked pruned may not hold.
  const MotionGraph pruned = prune(chain());
  ReplayTrace trace(pruned);
  trace.begin({q(0.0), kNone, 0.0}, 0.0);
  trace.observe({q(3.1), kNone, 0.05}, 0.05);
  trace.observe({q(20.0), kNone, 0.06}, 0.06);
  trace.observe({q(0.0), kNone, 0.0}, 0.07);
  trace.observe({q(3.1), kNone, 0.05}, 0.1);
  EXPECT_FALSE(trace.graph().metadata().pruned);
  const MotionGraph back = graph_from_json(graph_to_json(trace.graph()), "trace.json");
  EXPECT_EQ(back.node_count(), trace.graph().node_count());
  EXPECT_EQ(back.edge_count(), trace.graph().edge_count());
}

}  // namespace
}  // namespace sg
