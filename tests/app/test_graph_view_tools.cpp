// The graph view's search (node_search.h) and edge filter (edge_filter.h) on graphs made by
// hand: which nodes a query finds, which edges a filter keeps.
#include <gtest/gtest.h>

#include "app/gui/edge_filter.h"
#include "app/gui/node_search.h"

namespace sg {
namespace {

// Nodes at the given times (period 1.5 s), one joint.
MotionGraph at_times(const std::vector<double>& times) {
  GraphMetadata m;
  m.motion_name = "hand-made";
  m.joint_names = {"j"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.period = 1.5;
  MotionGraph g(m);
  for (std::size_t i = 0; i < times.size(); ++i)
    g.add_node(
        {Eigen::VectorXd::Constant(1, 10.0 * static_cast<double>(i)), Eigen::VectorXd(0), times[i]},
        0, 0, Origin::Offline);
  return g;
}

using Ids = std::vector<NodeId>;

TEST(NodeSearch, AWholeNumberIsANodeId) {
  const MotionGraph g = at_times({0, 0.2, 0.4});
  EXPECT_EQ(search_nodes(g, "2").nodes, Ids{2});
  EXPECT_EQ(search_nodes(g, " #1 ").nodes, Ids{1});
  EXPECT_EQ(search_nodes(g, "1").message, "node 1");
  const NodeSearch none = search_nodes(g, "3");
  EXPECT_TRUE(none.nodes.empty());
  EXPECT_EQ(none.message, "no node 3: the graph has nodes 0-2");
}

TEST(NodeSearch, ATimeFindsTheNodesNearestToIt) {
  // Nodes 1 and 3 share a time (made at one sample); 4 is near the period's end.
  const MotionGraph g = at_times({0.1, 0.8, 0.3, 0.8, 1.45});
  EXPECT_EQ(search_nodes(g, "t=0.8").nodes, (Ids{1, 3}));
  EXPECT_EQ(search_nodes(g, "0.8s").nodes, (Ids{1, 3}));
  EXPECT_EQ(search_nodes(g, "T = 0.75").nodes, (Ids{1, 3}));
  EXPECT_EQ(search_nodes(g, "300ms").nodes, Ids{2});
  EXPECT_EQ(search_nodes(g, "0.31").nodes, Ids{2});  // a decimal point: a time, not an id
  EXPECT_EQ(search_nodes(g, "t=2").nodes, Ids{2});   // t = 2 s, not node 2: 0.5 s in the cycle
  // Around the period: 0.02 s is 0.07 s from 1.45 s and 0.08 s from 0.1 s.
  EXPECT_EQ(search_nodes(g, "0.02s").nodes, Ids{4});
  EXPECT_EQ(search_nodes(g, "t=1.6").nodes, Ids{0});  // 0.1 s in the next cycle
  EXPECT_EQ(search_nodes(g, "0.8s").message, "2 nodes at t = 0.800 s");
  EXPECT_EQ(search_nodes(g, "t=0.28").message, "node 2, t = 0.300 s");
}

TEST(NodeSearch, AnythingElseSaysWhatItTakes) {
  const MotionGraph g = at_times({0, 0.2});
  for (const char* bad : {"abc", "t=", "1.2.3", "-1", "12x", "s"}) {
    const NodeSearch r = search_nodes(g, bad);
    EXPECT_TRUE(r.nodes.empty()) << bad;
    EXPECT_NE(r.message.find("try 12, t=0.8 or 0.8s"), std::string::npos) << bad;
  }
  EXPECT_TRUE(search_nodes(g, "  ").nodes.empty());
  EXPECT_EQ(search_nodes(g, "  ").message, "");
  EXPECT_EQ(search_nodes(at_times({}), "0.5s").message, "the graph has no nodes");
}

// 0 -> 1 (weight 8), 0 -> 2 (2), 1 -> 2 (1), 2 -> 0 (0).
MotionGraph weighted() {
  MotionGraph g = at_times({0, 0.5, 1.0});
  const std::pair<NodeId, NodeId> ends[] = {{0, 1}, {0, 2}, {1, 2}, {2, 0}};
  const std::int64_t weights[] = {8, 2, 1, 0};
  for (int i = 0; i < 4; ++i)
    g.edge(g.add_edge(ends[i].first, ends[i].second, Origin::Offline)).weight = weights[i];
  return g;
}

TEST(EdgeFilter, AMinimumWeightHidesLighterEdges) {
  const MotionGraph g = weighted();
  EXPECT_EQ(shown_edges(g, {}), (std::vector<bool>{true, true, true, true}));
  EXPECT_EQ(shown_edges(g, {EdgeFilter::By::Weight, 1}),
            (std::vector<bool>{true, true, true, false}));
  EXPECT_EQ(shown_edges(g, {EdgeFilter::By::Weight, 2}),
            (std::vector<bool>{true, true, false, false}));
  EXPECT_EQ(shown_edges(g, {EdgeFilter::By::Weight, 9}),
            (std::vector<bool>{false, false, false, false}));
}

TEST(EdgeFilter, AMinimumShareIsOfTheTailsOutgoingWeight) {
  const MotionGraph g = weighted();
  // Node 0's edges carry 80 % and 20 %; node 1's one edge 100 % however light; node 2's edge
  // was never taken (0 of 0): hidden by any share.
  EXPECT_EQ(shown_edges(g, {EdgeFilter::By::Share, 0.2}),
            (std::vector<bool>{true, true, true, false}));
  EXPECT_EQ(shown_edges(g, {EdgeFilter::By::Share, 0.5}),
            (std::vector<bool>{true, false, true, false}));
  EXPECT_EQ(shown_edges(g, {EdgeFilter::By::Share, 1.0}),
            (std::vector<bool>{false, false, true, false}));
}

}  // namespace
}  // namespace sg
