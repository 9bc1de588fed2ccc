// Edges as Graphviz's splines (render/edge_splines.h): the "pos" attribute parsed, and edges
// routed by neato around the nodes of a layout, hand-made or Graphviz's own.
#include <gtest/gtest.h>

#include <cmath>

#include "figure_fixtures.h"
#include "render/edge_splines.h"
#include "render/graph_layout.h"

namespace sg {
namespace {

double distance(LayoutPoint a, LayoutPoint b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// The cubic Bezier piece k of a curve at parameter u.
LayoutPoint bezier_at(const std::vector<LayoutPoint>& c, std::size_t k, double u) {
  const LayoutPoint* p = &c[3 * k];
  const double a = (1 - u) * (1 - u) * (1 - u), b = 3 * u * (1 - u) * (1 - u),
               d = 3 * u * u * (1 - u), e = u * u * u;
  return {a * p[0].x + b * p[1].x + d * p[2].x + e * p[3].x,
          a * p[0].y + b * p[1].y + d * p[2].y + e * p[3].y};
}

TEST(EdgePos, ParsesArrowPointsAndControlPoints) {
  const auto pos = parse_edge_pos("e,73.8,86.7 s,1,2 52.2,86.5 55.9,86.7 59.8,86.9 63.6,86.9");
  ASSERT_TRUE(pos);
  EXPECT_TRUE(pos->has_end);
  EXPECT_DOUBLE_EQ(pos->end.x, 73.8);
  EXPECT_DOUBLE_EQ(pos->end.y, 86.7);
  EXPECT_TRUE(pos->has_start);
  EXPECT_DOUBLE_EQ(pos->start.y, 2);
  ASSERT_EQ(pos->bezier.size(), 4u);
  EXPECT_DOUBLE_EQ(pos->bezier[3].x, 63.6);
  // Only the first piece of a split edge; no arrow points at all is fine.
  const auto split = parse_edge_pos("0,0 1,1 2,2 3,3 4,4 5,5 6,6;9,9 8,8 7,7 6,6");
  ASSERT_TRUE(split);
  EXPECT_EQ(split->bezier.size(), 7u);
  EXPECT_FALSE(split->has_end);
}

TEST(EdgePos, RejectsMalformedText) {
  EXPECT_FALSE(parse_edge_pos(""));
  EXPECT_FALSE(parse_edge_pos("1,2 3,4 5,6"));           // too few points
  EXPECT_FALSE(parse_edge_pos("1,2 3,4 5,6 7,8 9,10"));  // not 1 + 3k
  EXPECT_FALSE(parse_edge_pos("1,2 3,x 5,6 7,8"));       // not a number
  EXPECT_FALSE(parse_edge_pos("e,1 1,2 3,4 5,6 7,8"));   // a point of one coordinate
}

// Three nodes in a row: the edge from the first to the last must bend around the middle one.
TEST(EdgeSplines, AnEdgeBlockedByANodeIsRoutedAroundIt) {
  MotionGraph g = test::ring();
  GraphLayout layout;
  for (NodeId id = 0; id < g.node_count(); ++id)
    layout.nodes.push_back({id, {100.0 * static_cast<double>(id), 0}, 27, 27});
  layout.bounds = {-14, -14, 514, 14};
  const SplineRouting r = route_edge_splines(g, layout, 30);
  ASSERT_EQ(r.problem, "");
  ASSERT_EQ(layout.edges.size(), g.edge_count());
  EXPECT_EQ(r.routed, g.edge_count());
  // 5 -> 0 passes the four nodes between them: its curve leaves the row by more than a node's
  // radius somewhere, and never crosses a node in between.
  const EdgeCurve& back = layout.edges[5];
  ASSERT_GE(back.bezier.size(), 4u);
  double furthest = 0;
  for (std::size_t k = 0; 3 * k + 3 < back.bezier.size(); ++k)
    for (double u = 0; u <= 1; u += 0.05) {
      const LayoutPoint p = bezier_at(back.bezier, k, u);
      furthest = std::max(furthest, std::abs(p.y));
      for (NodeId between = 1; between <= 4; ++between)
        EXPECT_GT(distance(p, layout.nodes[between].centre), 10) << "through node " << between;
    }
  EXPECT_GT(furthest, 14);
}

TEST(EdgeSplines, LaidOutEdgesStartAtTheTailAndEndAtTheHead) {
  MotionGraph g = test::ring();
  g.add_edge(0, 3, Origin::Offline);
  g.add_edge(1, 0, Origin::Offline);  // 0 <-> 1: routed once, the reverse follows it back
  LayoutOptions options;
  options.route_splines = true;
  const GraphLayout layout = layout_graph(g, options);
  EXPECT_EQ(layout.spline_note, "8 of 8 edges routed");
  ASSERT_EQ(layout.edges.size(), g.edge_count());
  for (EdgeId i = 0; i < g.edge_count(); ++i) {
    const EdgeCurve& c = layout.edges[i];
    const NodePlacement& tail = layout.nodes[g.edge(i).from];
    const NodePlacement& head = layout.nodes[g.edge(i).to];
    EXPECT_EQ(c.from, tail.id);
    EXPECT_EQ(c.to, head.id);
    ASSERT_GE(c.bezier.size(), 4u) << "edge " << i;
    EXPECT_EQ((c.bezier.size() - 1) % 3, 0u);
    // Near the circles: on their boundary, give or take the octagon and the arrowhead.
    EXPECT_NEAR(distance(c.bezier.front(), tail.centre), tail.width / 2, 4) << "edge " << i;
    const LayoutPoint end = c.has_arrow_tip ? c.arrow_tip : c.bezier.back();
    EXPECT_NEAR(distance(end, head.centre), head.width / 2, 4) << "edge " << i;
  }
  // The reverse of a pair runs along its partner, backwards.
  const EdgeCurve& there = layout.edges[0];  // 0 -> 1
  const EdgeCurve& back = layout.edges[7];   // 1 -> 0
  EXPECT_TRUE(there.has_arrow_tip);
  EXPECT_NEAR(distance(back.bezier.back(), there.bezier.front()), 0, 1e-9);
}

TEST(EdgeSplines, ACancelledRoutingStopsTheRouterAndLeavesTheEdgesStraight) {
  const MotionGraph g = test::ring();
  GraphLayout layout = layout_graph(g);
  const SplineRouting r = route_edge_splines(g, layout, 30, [] { return true; });
  EXPECT_EQ(r.problem, "cancelled");
  EXPECT_EQ(r.routed, 0u);
  ASSERT_EQ(layout.edges.size(), g.edge_count());
  for (const EdgeCurve& c : layout.edges) EXPECT_TRUE(c.bezier.empty());
}

}  // namespace
}  // namespace sg
