// sensegraph convert: motions between JSON, Webots .motion and CSV, through the executable.
// Its bad input is in test_bad_input_commands.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "keyframes/angle_units.h"
#include "keyframes/motion_interchange.h"
#include "tests/core/robot_fixture.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

using test::TempDir;

struct ConvertRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ConvertRun convert(const TempDir& dir, const std::string& arguments) {
  std::string command = SG_SENSEGRAPH_EXE;
  command += " convert " + arguments + " > ";
  command += dir / "stdout.txt";
  command += " 2> ";
  command += dir / "stderr.txt";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "stdout.txt"),
          slurp(dir / "stderr.txt")};
}

double max_deviation_deg(const Motion& a, const Motion& b, double end) {
  double worst = 0;
  for (int ms = 0; ms <= std::lround(end * 1000); ++ms) {
    const double t = ms / 1000.0;
    worst = std::max(worst, (a.sample(t) - b.sample(t)).cwiseAbs().maxCoeff());
  }
  return radians_to_degrees(worst);
}

TEST(ConvertCommand, TheCrawlThroughWebotsAndBackKeepsItsCurves) {
  const TempDir dir("convert_webots");
  const std::string crawl = test::asset("assets/motions/crawl.json");
  const std::string webots = dir / "crawl.motion", json = dir / "back.json";
  const ConvertRun to_webots = convert(dir, crawl + " " + webots);
  ASSERT_EQ(to_webots.code, 0) << to_webots.err;
  EXPECT_EQ(to_webots.err, "");
  EXPECT_NE(to_webots.out.find("(JSON, 12 keys) -> " + webots + " (Webots motion)"),
            std::string::npos)
      << to_webots.out;
  EXPECT_EQ(slurp(webots).rfind("#WEBOTS_MOTION,V1.0,", 0), 0u);
  const ConvertRun back = convert(dir, webots + " " + json);
  ASSERT_EQ(back.code, 0) << back.err;
  const auto& limits = test::humanoid().joint_limits();
  const Motion original = load_motion(crawl, limits);
  const Motion returned = load_motion(json, limits);
  EXPECT_EQ(returned.name, "crawl");
  EXPECT_FALSE(returned.loop);  // Webots files have no loop flag
  EXPECT_EQ(returned.duration(), original.period);
  EXPECT_LT(max_deviation_deg(original, returned, original.period), 0.1);
}

TEST(ConvertCommand, CsvOutHasARowPerSampleAndCsvInReportsItsDecimation) {
  const TempDir dir("convert_csv");
  const std::string crawl = test::asset("assets/motions/crawl.json");
  const std::string csv = dir / "crawl.csv", json = dir / "from_csv.json";
  ASSERT_EQ(convert(dir, crawl + " " + csv + " --rate 50").code, 0);
  const std::string table = slurp(csv);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + 77 + 1);  // 0..1.52 s, 1.529 s
  const ConvertRun in = convert(dir, csv + " " + json + " --tolerance 0.25");
  ASSERT_EQ(in.code, 0) << in.err;
  EXPECT_NE(in.out.find("of 78 samples as keys, max error "), std::string::npos) << in.out;
  EXPECT_NE(in.out.find("(tolerance 0.25 deg)"), std::string::npos) << in.out;
  const auto& limits = test::humanoid().joint_limits();
  const Motion sampled = load_any_motion(csv, limits, {50, 0}).motion;  // every sample a key
  EXPECT_LE(max_deviation_deg(sampled, load_motion(json, limits), 1.529), 0.25 + 1e-9);
}

TEST(ConvertCommand, JointsWithoutAColumnAreHeldAndWarnedAbout) {
  const TempDir dir("convert_columns");
  const std::string csv = dir / "knees.csv", json = dir / "knees.json";
  std::ofstream(csv) << "time_s,l_knee_pitch,r_knee_pitch\n0,10,10\n1,20,30\n";
  const ConvertRun run = convert(dir, csv + " " + json);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.err.rfind("warning: " + csv + ": nothing sets \"", 0), 0u) << run.err;
  EXPECT_NE(run.err.find(" more; the first key holds them at the robot's zero"), std::string::npos)
      << run.err;
  EXPECT_NE(run.out.find("kept 2 of 2 samples as keys, max error 0 deg"), std::string::npos)
      << run.out;
  const Motion m = load_motion(json, test::humanoid().joint_limits());
  EXPECT_EQ(m.keys.size(), 2u);
  EXPECT_TRUE(m.has_partial_keys());
}

}  // namespace
}  // namespace sg
