// `sensegraph sweep` end to end, run as a program, for its figures: one ratio plot per swept
// parameter, written after sweep.json, drawn from its numbers. A tiny sweep (a 4-period graph,
// 9 s runs, one seed) takes a few seconds.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "figure_fixtures.h"
#include "render/plots.h"
#include "render/png_io.h"
#include "render/sweep_figure.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SweepCommand, WritesARatioPlotPerParameterAfterSweepJson) {
  const test::TempDir dir("sweep_command");
  // Built with += : GCC 12 reports a false -Wrestrict on long chains of operator+.
  std::string command = "'";
  command += SG_SENSEGRAPH;
  command += "' sweep --param player.T_C=0.05,0.1 --param record.executions=4 --conditions flat";
  command += " --seeds 1 --duration 9 --jobs 2 --out '" + dir / "out";
  command += "' > '" + dir / "stdout.txt";
  command += "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read(dir / "stdout.txt");
  const fs::path out = dir.path() / "out";
  const std::string listed = read(dir / "stdout.txt");
  for (const char* name : {"sweep_player.T_C.png", "sweep_player.T_C.svg",
                           "sweep_record.executions.png", "sweep_record.executions.svg"}) {
    EXPECT_NE(listed.find(name), std::string::npos) << name << " not listed";
    ASSERT_TRUE(fs::exists(out / name)) << name;
    EXPECT_GE(fs::last_write_time(out / name), fs::last_write_time(out / "sweep.json")) << name;
  }
  // The T_C plot has the one line (flat) through both values: its colour across the plot.
  const Image im = decode_png(read(out / "sweep_player.T_C.png"), "sweep_player.T_C.png");
  int first = im.width, last = -1;
  for (int x = 0; x < im.width * 3 / 4; ++x)  // the legend is in the last quarter
    for (int y = 0; y < im.height; ++y)
      if (test::has_colour(im.at(x, y), kSweepLineColours[0])) first = std::min(first, x), last = x;
  EXPECT_GT(last - first, 400);
  // And it is drawn from sweep.json's two cells, which both have a ratio.
  const nlohmann::json j = nlohmann::json::parse(read(out / "sweep.json"));
  ASSERT_EQ(j.at("summary").size(), 2u);
  for (const nlohmann::json& s : j.at("summary")) EXPECT_TRUE(s.at("v_ratio").is_number());
}

// `sensegraph tune-noise --quick` (what CI runs of the genetic algorithm), smaller still: 3
// individuals, 2 generations, 9 s runs. Its report, its JSON and both figures, drawn.
TEST(TuneNoiseCommand, QuickWritesTheReportAndBothFigures) {
  const test::TempDir dir("tune_noise_command");
  std::string command = "'";
  command += SG_SENSEGRAPH;
  command += "' tune-noise --quick --population 3 --generations 2 --duration 9 --jobs 2 --out '";
  command += dir / "out";
  command += "' > '" + dir / "stdout.txt";
  command += "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read(dir / "stdout.txt");
  const fs::path out = dir.path() / "out";
  const nlohmann::json j = nlohmann::json::parse(read(out / "tune_noise.json"));
  ASSERT_EQ(j.at("generations").size(), 2u);
  EXPECT_TRUE(j.at("best").at("fitness_m").is_number());
  EXPECT_TRUE(j.at("paper").at("fitness_m").is_number());
  EXPECT_DOUBLE_EQ(j.at("paper").at("genes").at("alpha").get<double>(), 0.035);
  EXPECT_GT(j.at("execution").at("full_search_core_hours").get<double>(), 0);
  EXPECT_NE(read(out / "tune_noise.md").find("| v_gamma (cm/s) | [0, 15] |"), std::string::npos);
  // The fitness plot has the best's line (the graph colour) across the plot, and the paper's.
  const Image fitness = decode_png(read(out / "tune_noise_fitness.png"), "tune_noise_fitness.png");
  int first = fitness.width, last = -1;
  for (int x = 0; x < fitness.width * 3 / 4; ++x)
    for (int y = 0; y < fitness.height; ++y)
      if (test::has_colour(fitness.at(x, y), kGraphColour)) first = std::min(first, x), last = x;
  EXPECT_GT(last - first, 400);
  // The sensitivity plot has a line per gene: the six first line colours.
  const Image along =
      decode_png(read(out / "tune_noise_sensitivity.png"), "tune_noise_sensitivity.png");
  for (std::size_t k = 0; k < 6; ++k) {
    bool seen = false;
    for (int x = 0; x < along.width * 3 / 4 && !seen; ++x)
      for (int y = 0; y < along.height && !seen; ++y)
        seen = test::has_colour(along.at(x, y), kSweepLineColours[k]);
    EXPECT_TRUE(seen) << "gene " << k;
  }
}

}  // namespace
}  // namespace sg
