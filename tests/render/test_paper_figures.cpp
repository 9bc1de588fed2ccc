// write_paper_figures: every figure written (and nothing when an input is wrong), Fig. 3's SVG
// pointing at its posture pictures, and the stand-in posture sketches.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/robot/robot_loader.h"
#include "figure_fixtures.h"
#include "render/paper_figures.h"
#include "render/png_io.h"
#include "render/posture_sketch.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

VelocityResults results() {
  VelocityRun r;
  r.mode = "open-loop";
  r.duration_s = 10;
  r.mean_velocity_cm_s = 2;
  r.sample_period_s = 0.5;
  r.velocity_cm_s = {2, 2.5, 1.5};
  VelocityRun g = r;
  g.mode = "graph";
  g.mean_velocity_cm_s = 3;
  VelocityResults v;
  v.conditions.push_back({"flat", "identical conditions", 5.25, 7.86, {}, {r}, {g}, {}});
  v.conditions.push_back({"rough,noise", "rough + noise", 1.2, 1.9, 0.94, {r}, {g}, {}});
  return v;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PaperFigures, WritesEveryFigureAsPngAndSvg) {
  const test::TempDir dir("paper_figures");
  const MotionGraph g = test::ring();
  const MotionGraph trace = test::trace_of_ring(g);
  const VelocityResults v = results();
  const std::vector<DecisionShares> decisions = {{"flat", {5, 1, 3, 1}, {8, 1, 1}}};
  const std::vector<std::string> written = write_paper_figures(
      dir.path().string(), g, {{"friction=0.1", &trace}}, &v, &decisions, {},
      joint_angle_postures(g.metadata().joint_names, posture_folder(dir.path().string())));
  std::vector<std::string> names;
  for (const std::string& w : written) names.push_back(fs::path(w).filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{
                       "fig2_graph.png", "fig2_graph.svg", "fig3_postures.png", "fig3_postures.svg",
                       "fig4_friction_0.1.png", "fig4_friction_0.1.svg", "velocity_bars.png",
                       "velocity_bars.svg", "velocity_flat.png", "velocity_flat.svg",
                       "velocity_rough_noise.png", "velocity_rough_noise.svg", "decisions.png",
                       "decisions.svg"}));
  for (const std::string& w : written) {
    if (w.ends_with(".png")) {
      EXPECT_GT(decode_png(read(w), w).width, 100) << w;
    } else {
      EXPECT_NE(read(w).find("</svg>"), std::string::npos) << w;
    }
  }
  // Fig. 3 follows the heaviest edges from node 0 for 8 steps: the whole ring, a picture each,
  // referenced relative to the folder so that it can be moved.
  const std::string fig3 = read(dir.path() / "fig3_postures.svg");
  for (int id = 0; id < 6; ++id) {
    const std::string picture = "postures/posture_" + std::to_string(id) + ".png";
    EXPECT_NE(fig3.find("\"" + picture + "\""), std::string::npos) << picture;
    EXPECT_TRUE(fs::exists(dir.path() / picture));
  }
  EXPECT_NE(read(dir.path() / "fig4_friction_0.1.svg").find("Fig. 4(b)"), std::string::npos);
}

TEST(PaperFigures, AMismatchedTraceWritesNothing) {
  const test::TempDir dir("paper_figures_bad");
  const MotionGraph g = test::ring();
  MotionGraph smaller(test::ring_metadata());
  smaller.add_node(test::state(0, 0, 0), 0, 0, Origin::Offline);
  const MotionGraph foreign = make_trace_graph(smaller);
  EXPECT_THROW(
      write_paper_figures(dir.path().string(), g, {{"flat", &foreign}}, nullptr, nullptr, {}, {}),
      std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  EXPECT_THROW(check_trace_matches(g, foreign), std::invalid_argument);
  EXPECT_NO_THROW(check_trace_matches(g, test::trace_of_ring(g)));
}

TEST(PaperFigures, Fig3ChoicesAreChecked) {
  const MotionGraph g = test::ring();
  EXPECT_EQ(fig3_region(g, {std::pair{NodeId{1}, NodeId{3}}, 0, 0}).nodes,
            (std::vector<NodeId>{1, 2, 3}));
  EXPECT_THROW(fig3_region(g, {std::pair{NodeId{1}, NodeId{30}}, 0, 0}), std::invalid_argument);
  EXPECT_THROW(fig3_region(g, {{}, 6, 3}), std::invalid_argument);
  EXPECT_THROW(fig3_region(g, {{}, 0, 0}), std::invalid_argument);
  EXPECT_EQ(figure_file_stem("rough,noise"), "rough_noise");
}

TEST(PostureSketch, StickFiguresForTheRobotsJointsBarsOtherwise) {
  const test::TempDir dir("posture_sketch");
  const RobotModel robot = load_robot(builtin_robot_path());
  GraphMetadata m = test::ring_metadata();
  m.joint_names = robot.joint_names();
  m.encoder_sigma = Eigen::VectorXd::Constant(robot.joints.size(), 0.1);
  MotionGraph g(m);
  g.add_node({Eigen::VectorXd::Constant(robot.joints.size(), 0.3), Eigen::VectorXd(0), 0.1}, 0, 0,
             Origin::Offline);
  const std::string stick = posture_sketches(g, robot, dir.path().string())(g.node(0));
  const Image im = read_png(stick);
  EXPECT_EQ(im.width, kPostureSketchPixels);
  int blue = 0, red = 0;  // left limbs blue, right limbs red
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const auto p = im.at(x, y);
      blue += p[2] > 150 && p[0] < 100;
      red += p[0] > 150 && p[2] < 100;
    }
  EXPECT_GT(blue, 50);
  EXPECT_GT(red, 50);

  const MotionGraph other = test::ring();  // joints the robot does not have: bars
  const std::string bars = posture_sketches(other, robot, dir.path().string())(other.node(2));
  EXPECT_EQ(fs::path(bars).filename(), "posture_2.png");
  EXPECT_EQ(read_png(bars).height, kPostureSketchPixels);
  EXPECT_THROW(stick_figure_postures(robot, {"no_such_joint"}, {}, dir.path().string()),
               std::invalid_argument);
}

}  // namespace
}  // namespace sg
