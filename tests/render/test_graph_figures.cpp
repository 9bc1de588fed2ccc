// Figs. 2 and 4 looked at pixel by pixel: the colour at each node's centre is the hue of its
// motion time, online-only states are empty with an outline in their hue, visited offline
// nodes are more saturated than unvisited ones; and the SVG and DOT are valid for Graphviz's
// own tools and an XML parser.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <fstream>

#include "figure_fixtures.h"
#include "render/graph_figures.h"
#include "render/png_io.h"
#include "render/time_hue.h"

namespace sg {
namespace {

using test::hsv_of;
using test::hue_distance;

struct Drawn {
  GraphFigure figure;
  Image image;
};

Drawn fig2() {
  const MotionGraph g = test::ring();
  GraphFigure f = draw_graph_figure(g, layout_graph(g));
  Image im = decode_png(f.png, "fig2.png");
  return {std::move(f), std::move(im)};
}

Drawn fig4() {
  const MotionGraph offline = test::ring();
  GraphFigure f =
      draw_trace_figure(test::trace_of_ring(offline), layout_graph(offline), "Fig. 4(a): test");
  Image im = decode_png(f.png, "fig4.png");
  return {std::move(f), std::move(im)};
}

// Inside the node's disc but clear of its id, which is drawn across the centre: 55 % of the
// radius below it.
std::array<std::uint8_t, 4> fill_sample(const Drawn& d, NodeId id) {
  const NodePlacement& p = *d.figure.layout.find(id);
  const GraphFigure::Pixel c = d.figure.to_pixel(p.centre);
  const double r = 0.5 * p.width * d.figure.pixels_per_point();
  return test::pixel(d.image, c.x, c.y + 0.55 * r);
}

TEST(GraphFigures, Fig2NodeCentresHaveTheHueOfTheirTime) {
  const Drawn d = fig2();
  const MotionGraph g = test::ring();
  const TimeHue hue(g);
  EXPECT_EQ(d.image.width, d.figure.width_px);
  for (const Node& n : g.nodes()) {
    const test::Hsv c = hsv_of(fill_sample(d, n.id));
    EXPECT_LT(hue_distance(c.h, hue.hue(n)), 0.02) << "node " << n.id << " hue " << c.h;
    EXPECT_GT(c.s, 0.9) << "node " << n.id;
    EXPECT_GT(c.v, 0.9) << "node " << n.id;
  }
}

TEST(GraphFigures, Fig2HasTheLegendAndStaysWithinTheSizeLimit) {
  const MotionGraph g = test::ring();
  FigureStyle small;
  small.max_width_px = 400;
  small.max_height_px = 400;
  const GraphFigure f = draw_graph_figure(g, layout_graph(g), small);
  EXPECT_LE(f.width_px, 400);
  EXPECT_LE(f.height_px, 400);
  // The hue legend: its swatches are labelled with times, the heading names the motion.
  EXPECT_NE(f.svg.find("ring"), std::string::npos);
  EXPECT_NE(f.svg.find("period 1.20 s"), std::string::npos);
  EXPECT_NE(f.svg.find(">0.05<"), std::string::npos);  // the first of 12 swatches over 1.2 s
}

TEST(GraphFigures, Fig4OnlineStatesAreEmptyWithAnOutlineInTheirHue) {
  const Drawn d = fig4();
  const MotionGraph trace = test::trace_of_ring(test::ring());
  const TimeHue hue(trace);
  for (NodeId id : {NodeId{6}, NodeId{7}}) {
    const auto inside = fill_sample(d, id);
    EXPECT_GT(inside[0], 245) << "node " << id << " is filled";
    EXPECT_GT(inside[1], 245);
    EXPECT_GT(inside[2], 245);
    // Somewhere on the circle the outline shows the node's hue.
    const NodePlacement& p = *d.figure.layout.find(id);
    const GraphFigure::Pixel c = d.figure.to_pixel(p.centre);
    const double r = 0.5 * p.width * d.figure.pixels_per_point();
    int outline_hits = 0;
    for (int k = 0; k < 16; ++k) {
      const double a = k * M_PI / 8;
      const test::Hsv o =
          hsv_of(test::pixel(d.image, c.x + r * std::cos(a), c.y + r * std::sin(a)));
      if (o.s > 0.6 && hue_distance(o.h, hue.hue(trace.node(id))) < 0.03) ++outline_hits;
    }
    EXPECT_GE(outline_hits, 8) << "node " << id;
  }
}

TEST(GraphFigures, Fig4VisitedOfflineNodesAreVividUnvisitedFaded) {
  const Drawn d = fig4();
  const MotionGraph trace = test::trace_of_ring(test::ring());
  const TimeHue hue(trace);
  for (NodeId visited = 0; visited < 4; ++visited) {
    const test::Hsv v = hsv_of(fill_sample(d, visited));
    EXPECT_GT(v.s, 0.9) << "node " << visited;
    EXPECT_LT(hue_distance(v.h, hue.hue(trace.node(visited))), 0.02);
    for (NodeId unvisited : {NodeId{4}, NodeId{5}}) {
      const test::Hsv u = hsv_of(fill_sample(d, unvisited));
      EXPECT_GT(v.s, u.s + 0.5) << visited << " vs " << unvisited;
      EXPECT_LT(hue_distance(u.h, hue.hue(trace.node(unvisited))), 0.03);
    }
  }
}

TEST(GraphFigures, Fig4KeepsTheOfflineLayout) {
  const MotionGraph offline = test::ring();
  const GraphLayout layout = layout_graph(offline);
  const Drawn d2 = fig2(), d4 = fig4();
  // The drawing may be shifted as a whole (the online states widen it); the offline nodes
  // keep their places relative to node 0.
  const LayoutPoint o2 = d2.figure.layout.find(0)->centre, o4 = d4.figure.layout.find(0)->centre;
  for (NodeId id = 1; id < offline.node_count(); ++id) {
    const LayoutPoint p2 = d2.figure.layout.find(id)->centre,
                      p4 = d4.figure.layout.find(id)->centre;
    EXPECT_NEAR(p2.x - o2.x, p4.x - o4.x, 0.01) << "node " << id;
    EXPECT_NEAR(p2.y - o2.y, p4.y - o4.y, 0.01) << "node " << id;
    EXPECT_NEAR(p2.x - o2.x, layout.nodes[id].centre.x - layout.nodes[0].centre.x, 0.01);
  }
}

TEST(GraphFigures, SvgIsWellFormedXml) {
  for (const Drawn& d : {fig2(), fig4()}) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(d.figure.svg.c_str(), d.figure.svg.size()), tinyxml2::XML_SUCCESS)
        << doc.ErrorStr();
    ASSERT_NE(doc.RootElement(), nullptr);
    EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  }
}

TEST(GraphFigures, GraphvizAndXmllintAcceptTheFiles) {
  const test::TempDir dir("graph_figures");
  const Drawn d = fig4();
  std::ofstream(dir / "fig4.dot") << d.figure.dot;
  std::ofstream(dir / "fig4.svg") << d.figure.svg;
  const std::string canon =
      "dot -Tcanon '" + (dir / "fig4.dot") + "' > '" + (dir / "canon.dot") + "' 2>&1";
  EXPECT_EQ(std::system(canon.c_str()), 0) << "dot rejected the figure's DOT";
  if (std::system("command -v xmllint > /dev/null 2>&1") == 0) {
    const std::string lint = "xmllint --noout '" + (dir / "fig4.svg") + "'";
    EXPECT_EQ(std::system(lint.c_str()), 0) << "xmllint rejected the SVG";
  }
}

TEST(GraphFigures, ATraceOfAnotherGraphIsRefused) {
  const MotionGraph offline = test::ring();
  MotionGraph other(test::ring_metadata());
  other.add_node(test::state(0, 0, 0), 0, 0, Origin::Offline);
  GraphLayout only_one;
  only_one.nodes.push_back({0, {0, 0}, 27, 27});
  EXPECT_THROW(draw_trace_figure(test::trace_of_ring(offline), only_one, "x"),
               std::invalid_argument);
}

}  // namespace
}  // namespace sg
