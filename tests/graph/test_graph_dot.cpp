// DOT export for Figs. 2 and 4, checked by Graphviz's own parser when it is installed.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/graph/graph_dot.h"

namespace sg {
namespace {

// Period 1 s; nodes at 0, 0.25 and 0.5 s; node 3 is online-only (as in a replay trace).
MotionGraph sample_graph() {
  GraphMetadata m;
  m.motion_name = "crawl \"fast\"";  // quotes must be escaped
  m.joint_names = {"knee"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 0.01);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.period = 1.0;
  MotionGraph g(m);
  const double times[] = {0.0, 0.25, 0.5, 0.75};
  for (int i = 0; i < 4; ++i) {
    g.add_node({Eigen::VectorXd::Constant(1, 0.1 * i), Eigen::VectorXd(0), times[i]}, 0.0, 0,
               i == 3 ? Origin::Online : Origin::Offline);
  }
  g.node(0).visits = 2;
  g.node(3).visits = 1;
  const struct {
    NodeId from, to;
    std::int64_t weight;
    Origin origin;
  } edges[] = {{0, 1, 4, Origin::Offline}, {1, 2, 0, Origin::Offline}, {0, 3, 1, Origin::Online}};
  for (const auto& e : edges) {
    const EdgeId id = g.add_edge(e.from, e.to, e.origin);
    g.edge(id).weight = e.weight;
    if (e.weight > 0) g.edge(id).dwell.add(1, e.weight);
  }
  return g;
}

bool contains(const std::string& text, const std::string& piece) {
  return text.find(piece) != std::string::npos;
}

TEST(GraphDot, ColoursNodesByTimeOnTheHsvHueScale) {
  const MotionGraph g = sample_graph();
  EXPECT_DOUBLE_EQ(node_hue(g, 1), 0.25);
  const std::string dot = graph_to_dot(g);
  EXPECT_TRUE(contains(dot, "1 [label=\"1\", style=filled, fillcolor=\"0.250 1.000 1.000\"]"));
  EXPECT_TRUE(contains(dot, "label=\"crawl \\\"fast\\\"\""));
  // Edge pen width 1 + 3 w / w_max: 4 for the heaviest, 1 for a weight of 0.
  EXPECT_TRUE(contains(dot, "0 -> 1 [penwidth=4.00, label=\"4\"]"));
  EXPECT_TRUE(contains(dot, "1 -> 2 [penwidth=1.00, label=\"0\"]"));
}

TEST(GraphDot, TraceStyleFadesUnvisitedNodesAndDashesOnlineEdges) {
  DotOptions options;
  options.trace_style = true;
  const std::string dot = graph_to_dot(sample_graph(), options);
  EXPECT_TRUE(contains(dot, "0 [label=\"0\", style=filled, fillcolor=\"0.000 1.000 1.000\"]"));
  EXPECT_TRUE(contains(dot, "2 [label=\"2\", style=filled, fillcolor=\"0.500 0.200 1.000\"]"));
  EXPECT_TRUE(contains(dot, "3 [label=\"3\", style=solid, color=\"0.750 1.000 0.900\"]"));
  EXPECT_TRUE(contains(dot, "0 -> 3 [penwidth=1.75, label=\"1\", style=dashed]"));
  EXPECT_FALSE(contains(dot, "1 -> 2"));  // never taken online
}

TEST(GraphDot, GraphvizParsesTheExport) {
  const char* dot_program = "/usr/bin/dot";
  if (!std::filesystem::exists(dot_program)) GTEST_SKIP() << "Graphviz is not installed";
  const auto dir =
      std::filesystem::temp_directory_path() / ("sg_graph_dot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (bool trace : {false, true}) {
    DotOptions options;
    options.trace_style = trace;
    const auto in = dir / "graph.dot";
    const auto out = dir / "graph.svg";
    std::ofstream(in) << graph_to_dot(sample_graph(), options);
    const std::string command = std::string(dot_program) + " -Tsvg '" + in.string() + "' -o '" +
                                out.string() + "' 2>'" + (dir / "err.txt").string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << "dot rejected the export";
    std::ifstream err(dir / "err.txt");
    const std::string warnings((std::istreambuf_iterator<char>(err)), {});
    EXPECT_EQ(warnings, "") << "dot warned";
    EXPECT_GT(std::filesystem::file_size(out), 200u);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sg
