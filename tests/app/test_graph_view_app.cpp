// The graph view's tools in the running app (headless, OSMesa), checked by their pixels: edges
// drawn as Graphviz's curves, the weight filter hiding edges, the route's highlight, a route
// played in the viewport, the search, and a node's posture in its tooltip.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "render/edge_splines.h"
#include "render/image.h"
#include "tests/app/headless_app.h"

namespace sg {
namespace {

struct App : test::HeadlessApp {
  App() : HeadlessApp(1280, 800) {}
  Image pixels() { return platform.context().read_pixels(); }
  // Frames until the layout thread has given the graph shown its layout (and its splines).
  void settle() {
    frame();
    ASSERT_TRUE(app.wait_layout(60));
    frame();
    frame();
  }
};

// Pixels inside rect (frame coordinates) that pass the test.
std::size_t count(const Image& img, const PanelRect& r,
                  const std::function<bool(std::array<std::uint8_t, 4>)>& wanted) {
  std::size_t n = 0;
  for (int y = static_cast<int>(r.y); y < static_cast<int>(r.y + r.h); ++y)
    for (int x = static_cast<int>(r.x); x < static_cast<int>(r.x + r.w); ++x)
      if (x >= 0 && y >= 0 && x < img.width && y < img.height && wanted(img.at(x, y))) ++n;
  return n;
}

// An edge's grey: dark and unsaturated (nodes are coloured, the paper is near white).
bool edge_grey(std::array<std::uint8_t, 4> p) {
  const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  return hi < 225 && hi - lo < 20;
}

bool near_colour(std::array<std::uint8_t, 4> p, int r, int g, int b, int tolerance = 40) {
  return std::abs(p[0] - r) < tolerance && std::abs(p[1] - g) < tolerance &&
         std::abs(p[2] - b) < tolerance;
}

// A graph of n nodes of one joint, node i at time i / n of a 1 s period.
std::shared_ptr<MotionGraph> one_joint_graph(std::size_t n) {
  GraphMetadata m;
  m.motion_name = "hand-made";
  m.joint_names = {"a"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.period = 1;
  auto g = std::make_shared<MotionGraph>(m);
  for (std::size_t i = 0; i < n; ++i)
    g->add_node({Eigen::VectorXd::Constant(1, static_cast<double>(i)), Eigen::VectorXd(0),
                 static_cast<double>(i) / static_cast<double>(n)},
                0.0, 0, Origin::Offline);
  return g;
}

// A ring of n nodes, i -> i + 1 (weight 10) and i -> i + 2 (weight 1).
std::shared_ptr<const MotionGraph> weighted_ring(std::size_t n) {
  auto g = one_joint_graph(n);
  for (std::size_t i = 0; i < n; ++i) {
    g->edge(g->add_edge(i, (i + 1) % n, Origin::Offline)).weight = 10;
    g->edge(g->add_edge(i, (i + 2) % n, Origin::Offline)).weight = 1;
  }
  return g;
}

TEST(GraphViewApp, AnEdgeRoutedAroundANodeIsDrawnAsACurveOffTheStraightLine) {
  App a;
  auto g = one_joint_graph(3);
  g->edge(g->add_edge(0, 2, Origin::Offline)).weight = 5;  // node 1 is in the way
  a.app.experiment.set_graph(g, "row");
  a.settle();
  // Three nodes in a row, 100 points apart, and the edge routed around the middle one.
  auto layout = std::make_shared<GraphLayout>();
  for (NodeId id = 0; id < 3; ++id)
    layout->nodes.push_back({id, {100.0 * static_cast<double>(id), 0}, 27, 27});
  layout->bounds = {-14, -60, 214, 60};
  ASSERT_EQ(route_edge_splines(*g, *layout, 30).problem, "");
  a.app.graph_view.layout = layout;
  a.app.graph_view.fit_now = true;
  a.frame();
  a.frame();
  const Image img = a.pixels();
  const GraphViewTransform& view = a.app.graph_view.view;
  // The curve's furthest point from the row, where the curve is drawn...
  const EdgeCurve& c = layout->edges[0];
  LayoutPoint apex = c.bezier[0];
  for (const LayoutPoint& p : c.bezier)
    if (std::abs(p.y) > std::abs(apex.y)) apex = p;
  ASSERT_GT(std::abs(apex.y), 14);  // the control polygon leaves the row
  // On the curve: the middle of the piece furthest from the row.
  LayoutPoint on = c.bezier[0];
  for (std::size_t k = 0; 3 * k + 3 < c.bezier.size(); ++k) {
    const LayoutPoint* p = &c.bezier[3 * k];
    const LayoutPoint m{0.125 * p[0].x + 0.375 * p[1].x + 0.375 * p[2].x + 0.125 * p[3].x,
                        0.125 * p[0].y + 0.375 * p[1].y + 0.375 * p[2].y + 0.125 * p[3].y};
    if (std::abs(m.y) > std::abs(on.y)) on = m;
  }
  const ScreenPoint s = view.to_screen(on);
  const PanelRect around{static_cast<float>(s.x) - 3, static_cast<float>(s.y) - 3, 7, 7};
  EXPECT_GT(count(img, around, edge_grey), 0u) << "no edge pixels at the curve";
  // ...and none on the straight line from node 0 to node 2, halfway between nodes 0 and 1.
  const ScreenPoint straight = view.to_screen({50, 0});
  const PanelRect line{static_cast<float>(straight.x) - 3, static_cast<float>(straight.y) - 3, 7,
                       7};
  EXPECT_EQ(count(img, line, edge_grey), 0u) << "an edge on the straight line";
}

TEST(GraphViewApp, TheWeightFilterHidesLightEdgesAndRedrawsOnlyWhenItChanges) {
  App a;
  a.app.experiment.set_graph(weighted_ring(24), "ring");
  a.settle();
  const PanelRect canvas = a.app.frame_info.graph;
  const std::size_t all = count(a.pixels(), canvas, edge_grey);
  EXPECT_EQ(a.app.frame_info.graph_edges_shown, 48u);
  a.app.graph_view.filter = {EdgeFilter::By::Weight, 2};  // the skips (weight 1) go
  a.frame();
  EXPECT_TRUE(a.app.frame_info.graph_canvas_drawn);
  EXPECT_EQ(a.app.frame_info.graph_edges_shown, 24u);
  const std::size_t filtered = count(a.pixels(), canvas, edge_grey);
  EXPECT_LT(filtered, all * 8 / 10) << all << " edge pixels before, " << filtered << " after";
  a.frame();
  EXPECT_FALSE(a.app.frame_info.graph_canvas_drawn);       // nothing changed: the layer again
  a.app.graph_view.filter = {EdgeFilter::By::Share, 0.5};  // the same edges, by share
  a.frame();
  EXPECT_EQ(a.app.frame_info.graph_edges_shown, 24u);
}

TEST(GraphViewApp, TheRouteIsHighlightedFromTheSelectedNode) {
  App a;
  a.app.experiment.set_graph(weighted_ring(12), "ring");
  a.settle();
  const PanelRect canvas = a.app.frame_info.graph;
  auto orange = [](std::array<std::uint8_t, 4> p) { return near_colour(p, 255, 120, 0); };
  const std::size_t before = count(a.pixels(), canvas, orange);  // the orange nodes' own
  a.app.select_node(3);
  a.app.graph_view.route.shown = true;
  a.frame();
  EXPECT_FALSE(a.app.frame_info.graph_canvas_drawn);  // drawn over the layer
  // 3 -> 4 -> ... -> 2, the heavy ring edges, then back to 3.
  ASSERT_EQ(a.app.frame_info.route_nodes.size(), 12u);
  EXPECT_EQ(a.app.frame_info.route_nodes[0], 3u);
  EXPECT_EQ(a.app.frame_info.route_nodes[1], 4u);
  EXPECT_GT(count(a.pixels(), canvas, orange), before + 500);
}

TEST(GraphViewApp, SearchSelectsCentresAndHighlightsTheNode) {
  App a;
  a.app.experiment.set_graph(weighted_ring(20), "ring");
  a.settle();
  a.app.search_graph("t=0.52");  // node 10 is at 0.5 s, 11 at 0.55 s
  a.frame();
  ASSERT_TRUE(a.app.graph_view.selected);
  EXPECT_EQ(*a.app.graph_view.selected, 10u);
  EXPECT_EQ(a.app.frame_info.search_found, std::vector<NodeId>{10});
  const PanelRect c = a.app.frame_info.graph;
  const DrawnNode* found = nullptr;
  for (const DrawnNode& n : a.app.frame_info.nodes)
    if (n.id == 10) found = &n;
  ASSERT_NE(found, nullptr);
  EXPECT_NEAR(found->x, c.x + c.w / 2, 1.5);  // centred
  EXPECT_NEAR(found->y, c.y + c.h / 2, 1.5);
  // The magenta ring around it (the node itself is green: 0.5 s of a 1 s period).
  auto magenta = [](std::array<std::uint8_t, 4> p) { return near_colour(p, 205, 0, 205); };
  const float reach = found->radius + 12;
  EXPECT_GT(count(a.pixels(), {found->x - reach, found->y - reach, 2 * reach, 2 * reach}, magenta),
            30u);
  EXPECT_THROW(a.app.search_graph("99"), std::invalid_argument);
  EXPECT_EQ(a.app.graph_view.search.message, "no node 99: the graph has nodes 0-19");
}

TEST(GraphViewApp, PlayingARouteMovesTheViewportAndTheTooltipShowsThePosture) {
  App a;
  a.app.start_record(2);
  ASSERT_TRUE(a.app.experiment.wait_idle(300));
  a.settle();
  const DisplayedGraph shown = a.app.experiment.displayed_graph();
  ASSERT_TRUE(shown.graph);
  ASSERT_GT(shown.graph->node_count(), 10u);

  // The posture of node 5 in its tooltip, rendered within a few frames.
  a.app.hover_node(5);
  for (int i = 0; i < 4 && !a.app.frame_info.tooltip_thumbnail; ++i) a.frame();
  ASSERT_TRUE(a.app.frame_info.tooltip_node);
  EXPECT_EQ(*a.app.frame_info.tooltip_node, 5u);
  ASSERT_TRUE(a.app.frame_info.tooltip_thumbnail);
  a.frame();
  auto coloured = [](std::array<std::uint8_t, 4> p) {
    return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60;
  };
  EXPECT_GT(count(a.pixels(), a.app.frame_info.tooltip, coloured), 300u);  // the robot's limbs
  a.app.hover_node(std::nullopt);

  a.app.select_node(0);
  a.app.play_route();
  a.frame();
  const PanelRect view = a.app.frame_info.viewport;
  ASSERT_GT(view.w, 0);
  EXPECT_TRUE(a.app.frame_info.route_playing);
  ASSERT_TRUE(a.app.frame_info.route_current);
  const Image first = a.pixels();
  std::size_t changed = 0;
  std::optional<NodeId> later_node;
  for (int i = 0; i < 30; ++i) a.frame();  // half a second of 1/60 s frames
  const Image later = a.pixels();
  later_node = a.app.frame_info.route_current;
  for (int y = static_cast<int>(view.y); y < static_cast<int>(view.y + view.h); ++y)
    for (int x = static_cast<int>(view.x); x < static_cast<int>(view.x + view.w); ++x)
      if (first.at(x, y) != later.at(x, y)) ++changed;
  EXPECT_GT(changed, 500u) << "the viewport did not move";
  ASSERT_TRUE(later_node);
  EXPECT_NE(*later_node, 0u);  // the marked node moved along the route
  a.app.stop_route();
  a.frame();
  EXPECT_FALSE(a.app.frame_info.route_playing);
}

}  // namespace
}  // namespace sg
