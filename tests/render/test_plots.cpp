// The velocity plots looked at pixel by pixel (bar heights in proportion to the means), and
// results.json read with file:line errors.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <fstream>
#include <map>

#include "figure_fixtures.h"
#include "keyframes/io/input_error.h"
#include "render/plots.h"
#include "render/png_io.h"

namespace sg {
namespace {

VelocityRun run(const std::string& mode, double mean, std::uint64_t seed = 1) {
  VelocityRun r;
  r.mode = mode;
  r.seed = seed;
  r.duration_s = 20;
  r.mean_velocity_cm_s = mean;
  r.sample_period_s = 0.1;
  for (int i = 0; i <= 120; ++i) r.velocity_cm_s.push_back(mean + 0.5 * std::sin(0.3 * i));
  return r;
}

VelocityResults two_conditions() {
  VelocityResults v;
  v.conditions.push_back(
      {"flat", "identical", 1.0, 1.0, {}, {run("open-loop", 2)}, {run("graph", 4)}, {}});
  v.conditions.push_back(
      {"slope=20", "slope", 1.0, 1.0, {}, {run("open-loop", 6)}, {run("graph", 3)}, {}});
  return v;
}

struct Bar {
  int left, right, height;  // columns, pixels
};

// Runs of columns holding pixels of exactly this colour, at least min_width wide (the legend
// swatch is narrower); a bar's height is its tallest column (the paper's diamond covers a few
// pixels of the middle ones).
std::vector<Bar> bars_of_colour(const Image& im, unsigned rgb, int min_width) {
  const std::uint8_t r = (rgb >> 16) & 0xff, g = (rgb >> 8) & 0xff, b = rgb & 0xff;
  std::vector<int> count(im.width, 0);
  for (int x = 0; x < im.width; ++x)
    for (int y = 0; y < im.height; ++y) {
      const auto p = im.at(x, y);
      if (p[0] == r && p[1] == g && p[2] == b) ++count[x];
    }
  std::vector<Bar> bars;
  for (int x = 0; x < im.width;) {
    if (count[x] == 0) {
      ++x;
      continue;
    }
    Bar bar{x, x, 0};
    while (x < im.width && count[x] > 0)
      bar.height = std::max(bar.height, count[x]), bar.right = x++;
    if (bar.right - bar.left + 1 >= min_width) bars.push_back(bar);
  }
  return bars;
}

TEST(Plots, BarHeightsAreInProportionToTheMeans) {
  const PlotImage plot = velocity_bar_chart(two_conditions());
  const Image im = decode_png(plot.png, "bars.png");
  EXPECT_EQ(im.width, plot.width);
  const std::vector<Bar> open = bars_of_colour(im, kOpenLoopColour, 30);
  const std::vector<Bar> graph = bars_of_colour(im, kGraphColour, 30);
  ASSERT_EQ(open.size(), 2u);
  ASSERT_EQ(graph.size(), 2u);
  // Means 2, 4 (first condition) and 6, 3: heights in the same ratios, to a pixel.
  const double unit = open[1].height / 6.0;
  EXPECT_NEAR(open[0].height, 2 * unit, 1.5);
  EXPECT_NEAR(graph[0].height, 4 * unit, 1.5);
  EXPECT_NEAR(graph[1].height, 3 * unit, 1.5);
  EXPECT_GT(unit, 20);  // a usable scale: 6 cm/s is over 120 pixels
  // Each condition's pair of bars: open-loop left of graph, and left of the next pair.
  EXPECT_LT(open[0].right, graph[0].left);
  EXPECT_LT(graph[0].right, open[1].left);
}

TEST(Plots, TheReflexBaselineIsAThirdBarRightOfTheGraphs) {
  VelocityResults v = two_conditions();
  v.conditions[0].reflex = {run("reflex", 5)};
  v.conditions[1].reflex = {run("reflex", 1)};
  const Image im = decode_png(velocity_bar_chart(v).png, "bars.png");
  const std::vector<Bar> open = bars_of_colour(im, kOpenLoopColour, 30);
  const std::vector<Bar> graph = bars_of_colour(im, kGraphColour, 30);
  const std::vector<Bar> reflex = bars_of_colour(im, kReflexColour, 30);
  ASSERT_EQ(open.size(), 2u);
  ASSERT_EQ(graph.size(), 2u);
  ASSERT_EQ(reflex.size(), 2u);
  const double unit = open[1].height / 6.0;
  EXPECT_NEAR(reflex[0].height, 5 * unit, 1.5);
  EXPECT_NEAR(reflex[1].height, 1 * unit, 1.5);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT(open[i].right, graph[i].left);
    EXPECT_LT(graph[i].right, reflex[i].left);
  }
  EXPECT_LT(reflex[0].right, open[1].left);
}

TEST(Plots, BothPlotsAreValidSvg) {
  const VelocityResults v = two_conditions();
  for (const PlotImage& p : {velocity_bar_chart(v), velocity_time_plot(v.conditions[1])}) {
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(p.svg.c_str(), p.svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
    EXPECT_STREQ(doc.RootElement()->Name(), "svg");
    EXPECT_GT(decode_png(p.png, "plot.png").width, 0);
  }
}

TEST(Plots, TimePlotDrawsBothModes) {
  const PlotImage p = velocity_time_plot(two_conditions().conditions[1]);
  const Image im = decode_png(p.png, "series.png");
  // Lines are antialiased and slightly transparent: count pixels of the line's hue.
  auto hue_of = [](unsigned rgb) {
    return test::hsv_of({std::uint8_t(rgb >> 16), std::uint8_t(rgb >> 8), std::uint8_t(rgb), 255})
        .h;
  };
  int open = 0, graph = 0;
  for (int x = 0; x < im.width; ++x)
    for (int y = 0; y < im.height; ++y) {
      const test::Hsv c = test::hsv_of(im.at(x, y));
      if (c.s < 0.4) continue;
      open += test::hue_distance(c.h, hue_of(kOpenLoopColour)) < 0.03;
      graph += test::hue_distance(c.h, hue_of(kGraphColour)) < 0.03;
    }
  EXPECT_GT(open, 500);  // a line across the plot, not only the legend's
  EXPECT_GT(graph, 500);
}

TEST(Plots, RunTimesEndAtTheRunsDuration) {
  const VelocityRun r = run("graph", 1);
  EXPECT_DOUBLE_EQ(r.time_of(r.velocity_cm_s.size() - 1), 20.0);
  EXPECT_NEAR(r.time_of(0), 8.0, 1e-9);  // 121 samples 0.1 s apart end at 20 s
}

TEST(VelocityResults, ReadsWhatSensegraphPaperWrites) {
  const nlohmann::json run_json = {{"mode", "graph"},
                                   {"seed", 2},
                                   {"ok", true},
                                   {"duration_s", 10.0},
                                   {"mean_velocity_cm_s", 3.5},
                                   {"sample_period_s", 0.5},
                                   {"velocity_cm_s", {3.0, 4.0}}};
  const nlohmann::json results = {
      {"conditions",
       {{{"condition", "flat"},
         {"label", "identical conditions"},
         {"paper", {{"open_loop_cm_s", 5.25}, {"graph_cm_s", 7.86}}},
         {"open_loop", nlohmann::json::array()},
         {"graph", {run_json, run_json}}}}},
      {"noise",
       {{"condition", "rough,noise"},
        {"paper", {{"open_loop_cm_s", 1.2}, {"graph_cm_s", 1.9}, {"sd_cm_s", 0.94}}},
        {"open_loop", {run_json}},
        {"graph", nlohmann::json::array()}}}};
  const VelocityResults v = velocity_results_from_json(results, "results.json");
  ASSERT_EQ(v.conditions.size(), 2u);
  EXPECT_EQ(v.conditions[0].label, "identical conditions");
  EXPECT_EQ(v.conditions[0].graph.size(), 2u);
  EXPECT_EQ(v.conditions[0].graph[1].seed, 2u);
  EXPECT_EQ(v.conditions[0].graph[1].velocity_cm_s, (std::vector<double>{3.0, 4.0}));
  EXPECT_EQ(v.conditions[1].label, "rough terrain + servo noise");
  EXPECT_DOUBLE_EQ(*v.conditions[1].paper_sd_cm_s, 0.94);
  const MeanSd s = mean_velocity_of(v.conditions[0].graph);
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_DOUBLE_EQ(s.sd, 0.0);
  EXPECT_TRUE(v.conditions[0].reflex.empty());  // a file of before the reflex baseline
  nlohmann::json with = results;
  with["conditions"][0]["reflex"] = {run_json};
  EXPECT_EQ(velocity_results_from_json(with, "results.json").conditions[0].reflex.size(), 1u);
}

TEST(VelocityResults, BadFilesNameTheLine) {
  const test::TempDir dir("velocity_results");
  std::ofstream(dir / "syntax.json") << "{\n  \"conditions\": [\n    {,}\n  ]\n}\n";
  std::ofstream(dir / "missing.json")
      << "{\n  \"conditions\": [\n    {\"condition\": \"flat\",\n     \"paper\": {}}\n  ]\n}\n";
  try {
    load_velocity_results(dir / "syntax.json");
    FAIL() << "a syntax error was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  try {
    load_velocity_results(dir / "missing.json");
    FAIL() << "a missing field was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir / "missing.json");
    EXPECT_EQ(e.line(), 4);  // "paper" lacks open_loop_cm_s
    EXPECT_NE(e.reason().find("missing"), std::string::npos) << e.reason();
  }
  EXPECT_THROW(load_velocity_results(dir / "absent.json"), InputError);
}

}  // namespace
}  // namespace sg
