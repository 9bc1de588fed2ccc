// Pruning (Sec. II-B): one out-edge per node, the heaviest, with its histogram's mode.
#include <gtest/gtest.h>

#include "core/graph/graph_pruning.h"

namespace sg {
namespace {

GraphMetadata metadata() {
  GraphMetadata m;
  m.joint_names = {"knee"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 0.01);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.sample_period = 0.002;
  m.dwell_bin_width = 0.002;
  return m;
}

EdgeId edge(MotionGraph& g, NodeId from, NodeId to, std::map<std::int64_t, std::int64_t> bins) {
  const EdgeId e = g.add_edge(from, to, Origin::Offline);
  for (const auto& [bin, count] : bins) {
    g.edge(e).dwell.add(bin, count);
    g.edge(e).weight += count;
  }
  return e;
}

TEST(Prune, KeepsTheHeaviestEdgeOfEachNodeWithItsMode) {
  // A cycle of 50 ms, so that 4 -> 0 (0.04 s -> 0.00 s) closes it going forward.
  GraphMetadata m = metadata();
  m.period = 0.05;
  MotionGraph g(m);
  for (int i = 0; i < 5; ++i) {
    const NodeId n =
        g.add_node({Eigen::VectorXd::Constant(1, 0.1 * i), Eigen::VectorXd(0), 0.01 * i}, 0.0, 0,
                   Origin::Offline);
    g.node(n).visits = 10 + i;
  }
  // Node 0: weights 3, 5, 5 -> the first 5 (edge 0->2, created before 0->3); its mode is
  // bin 4 (3 of 5), so the pruned histogram is {4: 5}.
  edge(g, 0, 1, {{2, 1}, {5, 2}});
  edge(g, 0, 2, {{1, 1}, {2, 1}, {4, 3}});
  edge(g, 0, 3, {{6, 5}});
  // Node 1: a single edge, bins tie 2 vs 2 -> the shorter dwell, bin 3.
  edge(g, 1, 2, {{3, 2}, {8, 2}});
  // Node 2: an edge never taken (weight 0) and one taken once.
  g.add_edge(2, 4, Origin::Offline);
  edge(g, 2, 3, {{7, 1}});
  // Node 4: an edge taken twice back to node 0.
  edge(g, 4, 0, {{9, 2}});

  const MotionGraph p = prune(g);
  EXPECT_TRUE(p.metadata().pruned);
  EXPECT_FALSE(g.metadata().pruned);
  ASSERT_EQ(p.node_count(), 5u);
  EXPECT_EQ(p.node(3).visits, 13);
  EXPECT_EQ(p.node(2).centre, g.node(2).centre);
  ASSERT_EQ(p.edge_count(), 4u);  // nodes 0, 1, 2, 4 keep one; node 3 has none
  const struct {
    NodeId from, to;
    std::int64_t weight, bin;
  } expected[] = {{0, 2, 5, 4}, {1, 2, 4, 3}, {2, 3, 1, 7}, {4, 0, 2, 9}};
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_EQ(p.edge(e).from, expected[e].from) << e;
    EXPECT_EQ(p.edge(e).to, expected[e].to) << e;
    EXPECT_EQ(p.edge(e).weight, expected[e].weight) << e;
    EXPECT_EQ(p.edge(e).dwell.bins(),
              (std::map<std::int64_t, std::int64_t>{{expected[e].bin, expected[e].weight}}))
        << e;
  }
  for (NodeId n = 0; n < 5; ++n) EXPECT_LE(p.out_edges(n).size(), 1u);
  // Pruning a pruned graph changes nothing.
  const MotionGraph twice = prune(p);
  ASSERT_EQ(twice.edge_count(), p.edge_count());
  for (EdgeId e = 0; e < p.edge_count(); ++e) EXPECT_EQ(twice.edge(e).dwell, p.edge(e).dwell);
}

TEST(Prune, PrefersALighterEdgeForwardInTimeToAHeavierOneBack) {
  // Not periodic: node 1 (t = 0.02 s) has a heavy edge back to node 0 (t = 0.00 s) and a
  // lighter one forward to node 2 (t = 0.04 s). The player would refuse the edge back (the
  // virtual-time rule), so pruning keeps the forward one; node 2's only edge goes back and
  // is dropped.
  MotionGraph g(metadata());
  for (int i = 0; i < 3; ++i)
    g.add_node({Eigen::VectorXd::Constant(1, 0.1 * i), Eigen::VectorXd(0), 0.02 * i}, 0.0, 0,
               Origin::Offline);
  edge(g, 0, 1, {{2, 1}});
  edge(g, 1, 0, {{3, 9}});
  edge(g, 1, 2, {{4, 2}});
  edge(g, 2, 1, {{5, 4}});
  const MotionGraph p = prune(g);
  ASSERT_EQ(p.edge_count(), 2u);
  EXPECT_EQ(p.edge(0).from, 0u);
  EXPECT_EQ(p.edge(0).to, 1u);
  EXPECT_EQ(p.edge(1).from, 1u);
  EXPECT_EQ(p.edge(1).to, 2u);
  EXPECT_EQ(p.edge(1).weight, 2);
}

}  // namespace
}  // namespace sg
