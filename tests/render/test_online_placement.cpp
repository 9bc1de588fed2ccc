// Fig. 4's placement of online-only states: offline nodes stay put, online ones go next to
// their nearest offline node, and nothing overlaps.
#include <gtest/gtest.h>

#include <cmath>

#include "figure_fixtures.h"
#include "render/online_placement.h"

namespace sg {
namespace {

double distance(const NodePlacement& a, const NodePlacement& b) {
  return std::hypot(a.centre.x - b.centre.x, a.centre.y - b.centre.y);
}

TEST(OnlinePlacement, NearestOfflineNodeIsMeasuredInTheSensorySpace) {
  const MotionGraph offline = test::ring();
  const MotionGraph trace = test::trace_of_ring(offline);
  EXPECT_EQ(nearest_offline_node(trace, 6), 1u);
  EXPECT_EQ(nearest_offline_node(trace, 7), 2u);
  EXPECT_EQ(nearest_offline_node(trace, 3), 3u);  // an offline node is its own nearest
}

TEST(OnlinePlacement, OfflineNodesKeepTheirPlacesAndOnlineOnesSitBesideTheirAnchor) {
  const MotionGraph offline = test::ring();
  const MotionGraph trace = test::trace_of_ring(offline);
  GraphLayout offline_layout;
  for (NodeId i = 0; i < 6; ++i)  // a hexagon, 200 pt across
    offline_layout.nodes.push_back(
        {i, {100 * std::cos(i * M_PI / 3), 100 * std::sin(i * M_PI / 3)}, 27, 27});
  const GraphLayout layout = place_online_nodes(trace, offline_layout, 4);
  ASSERT_EQ(layout.nodes.size(), trace.node_count());
  for (NodeId i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(layout.nodes[i].centre.x, offline_layout.nodes[i].centre.x);
    EXPECT_DOUBLE_EQ(layout.nodes[i].centre.y, offline_layout.nodes[i].centre.y);
  }
  // The first free lattice spot: one spacing (27 + 4) from the anchor.
  EXPECT_NEAR(distance(layout.nodes[6], layout.nodes[1]), 31, 1e-9);
  EXPECT_NEAR(distance(layout.nodes[7], layout.nodes[2]), 31, 1e-9);
  for (std::size_t a = 0; a < layout.nodes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      EXPECT_GE(distance(layout.nodes[a], layout.nodes[b]), 27) << a << " and " << b;
}

TEST(OnlinePlacement, ManyStatesAroundOneNodeStillDoNotOverlap) {
  MotionGraph trace = make_trace_graph(test::ring());
  for (int k = 0; k < 200; ++k)
    trace.add_node(test::state(10 + 2.5 + 0.001 * k, 0, 0.01), 1.0, 0, Origin::Online);
  GraphLayout offline_layout;
  for (NodeId i = 0; i < 6; ++i) offline_layout.nodes.push_back({i, {40.0 * i, 0}, 27, 27});
  const GraphLayout layout = place_online_nodes(trace, offline_layout);
  ASSERT_EQ(layout.nodes.size(), trace.node_count());
  for (std::size_t a = 0; a < layout.nodes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      ASSERT_GE(distance(layout.nodes[a], layout.nodes[b]), 27) << a << " and " << b;
  for (const NodePlacement& p : layout.nodes) {
    EXPECT_GE(p.centre.x - p.width / 2, layout.bounds.x0 - 1e-9);
    EXPECT_LE(p.centre.y + p.height / 2, layout.bounds.y1 + 1e-9);
  }
}

TEST(OnlinePlacement, RefusesALayoutWithoutTheTracesOfflineNodes) {
  const MotionGraph trace = test::trace_of_ring(test::ring());
  GraphLayout partial;
  partial.nodes.push_back({0, {0, 0}, 27, 27});
  EXPECT_THROW(place_online_nodes(trace, partial), std::invalid_argument);
}

}  // namespace
}  // namespace sg
