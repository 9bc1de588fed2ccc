// The Graphviz layout as plain data: every node placed once, inside the bounds, no overlaps,
// and the engine chosen by size.
#include <gtest/gtest.h>

#include <cmath>

#include "figure_fixtures.h"
#include "render/graph_layout.h"

namespace sg {
namespace {

void expect_sound_layout(const MotionGraph& g, const GraphLayout& layout) {
  ASSERT_EQ(layout.nodes.size(), g.node_count());
  for (NodeId id = 0; id < g.node_count(); ++id) {
    const NodePlacement* p = layout.find(id);
    ASSERT_NE(p, nullptr) << "node " << id;
    EXPECT_GT(p->width, 10);
    EXPECT_GE(p->centre.x, layout.bounds.x0);
    EXPECT_LE(p->centre.x, layout.bounds.x1);
    EXPECT_GE(p->centre.y, layout.bounds.y0);
    EXPECT_LE(p->centre.y, layout.bounds.y1);
    for (NodeId other = 0; other < id; ++other) {
      const NodePlacement* q = layout.find(other);
      EXPECT_GE(std::hypot(p->centre.x - q->centre.x, p->centre.y - q->centre.y), 0.99 * p->width)
          << "nodes " << id << " and " << other << " overlap";
    }
  }
}

TEST(GraphLayout, NeatoPlacesEveryNodeWithoutOverlap) {
  const MotionGraph g = test::ring();
  const GraphLayout layout = layout_graph(g);
  EXPECT_EQ(layout.engine, "neato");
  expect_sound_layout(g, layout);
  ASSERT_EQ(layout.edges.size(), g.edge_count());
  for (const EdgeCurve& c : layout.edges) EXPECT_GE(c.bezier.size(), 4u);
}

TEST(GraphLayout, DotAndSfdpWorkWhenAskedFor) {
  const MotionGraph g = test::ring();
  for (LayoutEngine engine : {LayoutEngine::Dot, LayoutEngine::Sfdp}) {
    LayoutOptions options;
    options.engine = engine;
    const GraphLayout layout = layout_graph(g, options);
    EXPECT_EQ(layout.engine, engine_name(engine));
    expect_sound_layout(g, layout);
  }
}

TEST(GraphLayout, LargeGraphsGoToSfdp) {
  LayoutOptions options;
  EXPECT_EQ(choose_engine(300, options), LayoutEngine::Neato);
  EXPECT_EQ(choose_engine(options.sfdp_above_nodes + 1, options), LayoutEngine::Sfdp);
  options.engine = LayoutEngine::Dot;
  EXPECT_EQ(choose_engine(10000, options), LayoutEngine::Dot);
}

TEST(GraphLayout, SameGraphSameLayout) {
  const MotionGraph g = test::ring();
  const GraphLayout a = layout_graph(g), b = layout_graph(g);
  for (NodeId id = 0; id < g.node_count(); ++id) {
    EXPECT_DOUBLE_EQ(a.nodes[id].centre.x, b.nodes[id].centre.x);
    EXPECT_DOUBLE_EQ(a.nodes[id].centre.y, b.nodes[id].centre.y);
  }
}

}  // namespace
}  // namespace sg
