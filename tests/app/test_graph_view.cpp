// The graph view's pieces that do not draw: pan and zoom, picking a node, keeping a re-laid-out
// graph turned the way it was, the node colours of Figs. 2 and 4, the default panel places.
#include <gtest/gtest.h>

#include <cmath>

#include "app/gui/graph_node_style.h"
#include "app/gui/graph_view_transform.h"
#include "app/gui/layout_alignment.h"
#include "app/gui/panel_layout.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

GraphViewTransform canvas(double w, double h) {
  GraphViewTransform t;
  t.canvas_min = {100, 50};
  t.canvas_size = {w, h};
  return t;
}

TEST(GraphViewTransform, ScreenAndLayoutRoundTripWithYFlipped) {
  GraphViewTransform t = canvas(400, 300);
  t.centre = {10, 20};
  t.zoom = 2;
  const ScreenPoint mid = t.to_screen({10, 20});
  EXPECT_DOUBLE_EQ(mid.x, 300);
  EXPECT_DOUBLE_EQ(mid.y, 200);
  const ScreenPoint up = t.to_screen({10, 30});  // layout y up -> screen y down
  EXPECT_DOUBLE_EQ(up.y, 180);
  const LayoutPoint back = t.to_layout(t.to_screen({-7, 3.5}));
  EXPECT_NEAR(back.x, -7, 1e-12);
  EXPECT_NEAR(back.y, 3.5, 1e-12);
}

TEST(GraphViewTransform, FitShowsTheWholeBoxAndZoomKeepsTheAnchorStill) {
  GraphViewTransform t = canvas(400, 200);
  t.fit({0, 0, 1000, 100}, 0.05);
  const ScreenPoint a = t.to_screen({0, 0}), b = t.to_screen({1000, 100});
  EXPECT_GE(a.x, 100);
  EXPECT_LE(b.x, 500);
  EXPECT_NEAR(b.x - a.x, 400 * 0.9, 1e-9);  // the wide side fills the canvas less the margins
  const ScreenPoint anchor{180, 120};
  const LayoutPoint under = t.to_layout(anchor);
  t.zoom_at(anchor, 3.0);
  const ScreenPoint still = t.to_screen(under);
  EXPECT_NEAR(still.x, anchor.x, 1e-9);
  EXPECT_NEAR(still.y, anchor.y, 1e-9);
  t.pan(10, -5);
  const ScreenPoint moved = t.to_screen(under);
  EXPECT_NEAR(moved.x, anchor.x + 10, 1e-9);
  EXPECT_NEAR(moved.y, anchor.y - 5, 1e-9);
}

GraphLayout three_nodes() {
  GraphLayout l;
  l.nodes = {{0, {0, 0}, 20, 20}, {1, {100, 0}, 20, 20}, {2, {0, 50}, 20, 20}};
  l.bounds = node_bounds(l);
  return l;
}

TEST(GraphViewTransform, ClicksPickTheNodeUnderThePointer) {
  const GraphLayout l = three_nodes();
  GraphViewTransform t = canvas(400, 300);
  t.fit(l.bounds);
  const ScreenPoint c1 = t.to_screen({100, 0});
  ASSERT_NE(node_at(l, t, c1), nullptr);
  EXPECT_EQ(node_at(l, t, c1)->id, 1u);
  EXPECT_EQ(node_at(l, t, {c1.x + 2, c1.y - 2})->id, 1u);
  EXPECT_EQ(node_at(l, t, t.to_screen({50, 25})), nullptr);  // between the nodes
}

TEST(LayoutAlignment, TurnsAMirroredAndShiftedLayoutBackOntoThePreviousOne) {
  const GraphLayout previous = three_nodes();
  GraphLayout next = previous;
  for (NodePlacement& n : next.nodes) {  // mirrored in x, turned 90 degrees, moved
    const double x = -n.centre.x, y = n.centre.y;
    n.centre = {-y + 500, x - 300};
  }
  next.nodes.push_back({3, {0, 0}, 20, 20});  // a node the previous layout did not have
  align_layout(next, previous);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(next.nodes[i].centre.x, previous.nodes[i].centre.x, 1e-9);
    EXPECT_NEAR(next.nodes[i].centre.y, previous.nodes[i].centre.y, 1e-9);
  }
  EXPECT_LE(next.bounds.x0, next.nodes[3].centre.x - 10);
  // Distances are kept: the fit is rigid.
  const double d = std::hypot(next.nodes[3].centre.x - next.nodes[0].centre.x,
                              next.nodes[3].centre.y - next.nodes[0].centre.y);
  EXPECT_NEAR(d, std::hypot(500 - 0.0, -300 - 0.0), 1e-9);
}

TEST(LayoutAlignment, WithNoSharedNodesNothingMoves) {
  GraphLayout a = three_nodes(), b;
  b.nodes = {{7, {3, 4}, 20, 20}};
  const GraphLayout before = a;
  align_layout(a, b);
  EXPECT_DOUBLE_EQ(a.nodes[1].centre.x, before.nodes[1].centre.x);
}

TEST(GraphNodeStyle, ColoursFollowTheFigures) {
  Node n;
  const NodeStyle recorded = node_style(n, 0.33, false);
  EXPECT_EQ(recorded.state, NodeState::Recorded);
  EXPECT_TRUE(recorded.filled);
  n.visits = 3;
  const NodeStyle visited = node_style(n, 0.33, true);
  n.visits = 0;
  const NodeStyle unvisited = node_style(n, 0.33, true);
  n.origin = Origin::Online;
  const NodeStyle online = node_style(n, 0.33, true);
  EXPECT_EQ(visited.state, NodeState::Visited);
  EXPECT_EQ(unvisited.state, NodeState::Unvisited);
  EXPECT_EQ(online.state, NodeState::OnlineOnly);
  EXPECT_FALSE(online.filled);
  // Same hue, vivid against faded.
  auto hsv = [](Rgb c) {
    return test::hsv_of({static_cast<std::uint8_t>(c.r * 255), static_cast<std::uint8_t>(c.g * 255),
                         static_cast<std::uint8_t>(c.b * 255), 255});
  };
  EXPECT_NEAR(hsv(visited.fill).h, 0.33, 0.01);
  EXPECT_NEAR(hsv(unvisited.fill).h, 0.33, 0.01);
  EXPECT_GT(hsv(visited.fill).s, 0.9);
  EXPECT_LT(hsv(unvisited.fill).s, 0.3);
}

TEST(PanelLayout, PanelsTileTheDisplayAndTheViewChoiceGivesTheTopRowToOne) {
  const float W = 1280, H = 800, menu = 19;
  const PanelRect v = default_panel_rect(Panel::Viewport, ViewMode::Both, W, H, menu);
  const PanelRect g = default_panel_rect(Panel::Graph, ViewMode::Both, W, H, menu);
  EXPECT_FLOAT_EQ(v.y, menu);
  EXPECT_FLOAT_EQ(v.x + v.w, g.x);  // side by side
  const PanelRect pose = default_panel_rect(Panel::Pose, ViewMode::Both, W, H, menu);
  EXPECT_FLOAT_EQ(pose.x + pose.w, W);
  const PanelRect t = default_panel_rect(Panel::Transport, ViewMode::Both, W, H, menu);
  EXPECT_FLOAT_EQ(t.y + t.h, H);
  EXPECT_EQ(default_panel_rect(Panel::Graph, ViewMode::Viewport, W, H, menu).w, 0);
  EXPECT_EQ(default_panel_rect(Panel::Viewport, ViewMode::Graph, W, H, menu).w, 0);
  EXPECT_FLOAT_EQ(default_panel_rect(Panel::Viewport, ViewMode::Viewport, W, H, menu).w, g.x + g.w);
}

}  // namespace
}  // namespace sg
