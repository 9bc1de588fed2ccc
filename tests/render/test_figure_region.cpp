// Which part of the graph Fig. 3 shows, on a graph whose routes are worked out by hand:
//
//   0 -> 1 -> 2 -> 3          the main route, heaviest edges (weight 5)
//        1 -> 4 -> 1          a short loop (weight 1)
//   0 -> 3                    a shortcut (weight 2)
//   3 -> 0                    back to the start (weight 1)
//   5                         unreachable
#include <gtest/gtest.h>

#include "figure_fixtures.h"
#include "render/figure_region.h"

namespace sg {
namespace {

MotionGraph routes() {
  MotionGraph g(test::ring_metadata());
  for (int i = 0; i < 6; ++i) g.add_node(test::state(10.0 * i, 0, 0.1 * i), 0, 0, Origin::Offline);
  for (auto [from, to, w] :
       {std::tuple{0, 1, 5}, {1, 2, 5}, {2, 3, 5}, {1, 4, 1}, {4, 1, 1}, {0, 3, 2}, {3, 0, 1}}) {
    const EdgeId e = g.add_edge(from, to, Origin::Offline);
    g.edge(e).weight = w;
    g.edge(e).dwell.add(1, w);
  }
  return g;
}

std::vector<std::pair<NodeId, NodeId>> ends(const MotionGraph& g, const GraphRegion& r) {
  std::vector<std::pair<NodeId, NodeId>> out;
  for (EdgeId e : r.edges) out.emplace_back(g.edge(e).from, g.edge(e).to);
  return out;
}

TEST(FigureRegion, HeaviestWalkFollowsTheHeaviestEdgesUntilItWouldRepeat) {
  const MotionGraph g = routes();
  const GraphRegion walk = heaviest_walk(g, 0, 10);
  EXPECT_EQ(walk.nodes, (std::vector<NodeId>{0, 1, 2, 3}));  // 3 -> 0 would repeat 0
  // Every edge among the walked nodes, the shortcut and the way back included.
  EXPECT_EQ(ends(g, walk),
            (std::vector<std::pair<NodeId, NodeId>>{{0, 1}, {1, 2}, {2, 3}, {0, 3}, {3, 0}}));
  EXPECT_EQ(heaviest_walk(g, 0, 1).nodes, (std::vector<NodeId>{0, 1}));
  EXPECT_EQ(heaviest_walk(g, 5, 3).nodes, (std::vector<NodeId>{5}));
  EXPECT_THROW(heaviest_walk(g, 9, 3), std::out_of_range);
}

TEST(FigureRegion, TransitionRegionKeepsRoutesWithinTheDetour) {
  const MotionGraph g = routes();
  // Shortest 0 -> 3 is the shortcut (1 edge). Detour 2 admits 0-1-2-3 and 0-3-0-3 (3 edges)
  // but not the loop through 4 (0-1-4-1-2-3, 5 edges). Nodes by distance from 0, then id.
  const GraphRegion r = transition_region(g, 0, 3, 2);
  EXPECT_EQ(r.nodes, (std::vector<NodeId>{0, 1, 3, 2}));
  EXPECT_EQ(ends(g, r),
            (std::vector<std::pair<NodeId, NodeId>>{{0, 1}, {1, 2}, {2, 3}, {0, 3}, {3, 0}}));
  EXPECT_EQ(transition_region(g, 0, 3, 0).nodes, (std::vector<NodeId>{0, 3}));
  // From 1 to 3 (shortest 1-2-3) the loop 1-4-1 and the loop 3-0-3 each cost two edges more.
  const GraphRegion loop = transition_region(g, 1, 3, 2);
  EXPECT_EQ(loop.nodes, (std::vector<NodeId>{1, 2, 4, 3, 0}));
  EXPECT_EQ(transition_region(g, 1, 3, 1).nodes, (std::vector<NodeId>{1, 2, 3}));
  EXPECT_TRUE(transition_region(g, 0, 5).nodes.empty());
  EXPECT_EQ(transition_region(g, 0, 3, 2, 2).nodes.size(), 2u);
}

}  // namespace
}  // namespace sg
