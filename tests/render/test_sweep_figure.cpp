// The sweep plot looked at pixel by pixel (lines follow the ratios, a log axis above three
// decades, a NaN breaks its line), and the plot data read from sweep.json.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "figure_fixtures.h"
#include "keyframes/io/input_error.h"
#include "render/png_io.h"
#include "render/sweep_figure.h"

namespace sg {
namespace {

// SG_TEST_IMAGE_DIR=/some/dir keeps the plots to look at.
void keep(const PlotImage& p, const std::string& name) {
  if (const char* dir = std::getenv("SG_TEST_IMAGE_DIR"))
    std::ofstream(std::string(dir) + "/" + name + ".png", std::ios::binary) << p.png;
}

SweepPlotData one_line(std::vector<double> x, std::vector<double> ratios) {
  return {"servo.kp", "N m/rad", {{"flat", std::move(x), std::move(ratios)}}};
}

// The plot rectangle: the x axis is the row with the longest run of black pixels, and its run
// spans the plot from the y axis to the right edge. The legend lies outside it.
struct Frame {
  int left = 0, right = 0, bottom = 0;
};

Frame plot_frame(const Image& im) {
  Frame f;
  int longest = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width;) {
      if (!test::has_colour(im.at(x, y), 0x000000)) {
        ++x;
        continue;
      }
      const int start = x;
      while (x < im.width && test::has_colour(im.at(x, y), 0x000000)) ++x;
      if (x - start > longest) longest = x - start, f = {start, x - 1, y};
    }
  return f;
}

// Per column inside the frame: the mean row of the pixels of exactly rgb, NaN where none.
std::vector<double> mean_row_per_column(const Image& im, const Frame& f, unsigned rgb) {
  std::vector<double> out(im.width, std::nan(""));
  for (int x = f.left + 1; x < f.right; ++x) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < f.bottom; ++y)
      if (test::has_colour(im.at(x, y), rgb)) sum += y, ++n;
    if (n) out[x] = sum / n;
  }
  return out;
}

// Centres of the dot markers: runs of columns holding at least 6 pixels of rgb (a line 2.5
// pixels wide holds 2 or 3 per column, a dot of radius 4.5 up to 9).
std::vector<double> marker_columns(const Image& im, const Frame& f, unsigned rgb) {
  std::vector<double> centres;
  int run_start = -1;
  for (int x = f.left + 1; x <= f.right; ++x) {
    int n = 0;
    for (int y = 0; x < f.right && y < f.bottom; ++y) n += test::has_colour(im.at(x, y), rgb);
    if (n >= 6 && run_start < 0) run_start = x;
    if (n < 6 && run_start >= 0) {
      centres.push_back((run_start + x - 1) / 2.0);
      run_start = -1;
    }
  }
  return centres;
}

TEST(SweepFigure, TheLineRisesWithTheRatio) {
  const PlotImage p = sweep_ratio_plot(one_line({1, 2, 3}, {50, 100, 150}));
  keep(p, "sweep_rising");
  const Image im = decode_png(p.png, "sweep.png");
  EXPECT_EQ(im.width, p.width);
  const Frame f = plot_frame(im);
  EXPECT_GT(f.right - f.left, 500);
  const std::vector<double> rows = mean_row_per_column(im, f, kSweepLineColours[0]);
  int first = -1, last = -1;
  for (int x = 0; x < im.width; ++x)
    if (!std::isnan(rows[x])) last = x, first = first < 0 ? x : first;
  ASSERT_GE(first, 0);
  EXPECT_GT(last - first, 300);              // across the plot
  EXPECT_GT(rows[first], rows[last] + 100);  // 50 % below 150 %: the image's y grows down
  // The middle point, 100 %, sits on the dashed parity line.
  int parity_row = 0, most = 0;
  for (int y = 0; y < f.bottom; ++y) {
    int n = 0;
    for (int x = f.left; x < f.right; ++x) n += test::has_colour(im.at(x, y), kSweepParityColour);
    if (n > most) most = n, parity_row = y;
  }
  EXPECT_GT(most, 200);  // dashed, across the plot
  const std::vector<double> markers = marker_columns(im, f, kSweepLineColours[0]);
  ASSERT_EQ(markers.size(), 3u);
  EXPECT_NEAR(rows[static_cast<int>(markers[1])], parity_row, 2);
  EXPECT_NEAR(markers[1] - markers[0], markers[2] - markers[1], 1.5);  // linear x
}

TEST(SweepFigure, ValuesSpanningMoreThanThreeDecadesGetALogAxis) {
  {
    const PlotImage p = sweep_ratio_plot(one_line({1, 10, 100, 10000}, {80, 80, 80, 80}));
    keep(p, "sweep_log");
    const Image im = decode_png(p.png, "log.png");
    const std::vector<double> m = marker_columns(im, plot_frame(im), kSweepLineColours[0]);
    ASSERT_EQ(m.size(), 4u);
    EXPECT_NEAR(m[1] - m[0], m[2] - m[1], 1.5);        // a decade each
    EXPECT_NEAR(m[3] - m[2], 2 * (m[2] - m[1]), 1.5);  // two decades
  }
  {
    // Two decades stay linear.
    const Image im =
        decode_png(sweep_ratio_plot(one_line({1, 10, 100}, {80, 80, 80})).png, "linear.png");
    const std::vector<double> m = marker_columns(im, plot_frame(im), kSweepLineColours[0]);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_NEAR((m[2] - m[1]) / (m[1] - m[0]), 10, 0.3);
  }
}

TEST(SweepFigure, ANanRatioIsLeftOutAndBreaksTheLine) {
  const PlotImage p = sweep_ratio_plot(one_line({1, 2, 3, 4, 5}, {50, 60, std::nan(""), 80, 90}));
  keep(p, "sweep_nan");
  const Image im = decode_png(p.png, "nan.png");
  const Frame f = plot_frame(im);
  const std::vector<double> m = marker_columns(im, f, kSweepLineColours[0]);
  ASSERT_EQ(m.size(), 4u);
  const std::vector<double> rows = mean_row_per_column(im, f, kSweepLineColours[0]);
  // Nothing drawn halfway between the markers of x = 2 and x = 4; a line between 1 and 2.
  EXPECT_TRUE(std::isnan(rows[static_cast<int>((m[1] + m[2]) / 2)]));
  EXPECT_FALSE(std::isnan(rows[static_cast<int>((m[0] + m[1]) / 2)]));
}

TEST(SweepFigure, NineLinesGetNineColoursAndAValidSvg) {
  SweepPlotData d{"player.T_C", "s", {}};
  for (int i = 0; i < 9; ++i)
    d.lines.push_back(
        {"condition " + std::to_string(i), {0.1, 0.2}, {20.0 + 20 * i, 30.0 + 20 * i}});
  const PlotImage p = sweep_ratio_plot(d);
  keep(p, "sweep_many");
  const Image im = decode_png(p.png, "many.png");
  const Frame f = plot_frame(im);
  for (unsigned c : kSweepLineColours)
    EXPECT_EQ(marker_columns(im, f, c).size(), 2u) << std::hex << c;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(p.svg.c_str(), p.svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
}

// Separate vertical runs of pixels of exactly rgb in column x, above the x axis.
int runs_in_column(const Image& im, const Frame& f, int x, unsigned rgb) {
  int runs = 0;
  bool inside = false;
  for (int y = 0; y < f.bottom; ++y) {
    const bool here = test::has_colour(im.at(x, y), rgb);
    runs += here && !inside;
    inside = here;
  }
  return runs;
}

TEST(SweepFigure, LongLabelsWrapAndTheTenthLineIsTheFirstsColourDashed) {
  SweepPlotData d{"servo.ki", "N m/(rad s)", {}};
  const char* conditions[] = {"flat", "friction=0.1", "mass=0.5", "slope=20", "rough"};
  for (int i = 0; i < 10; ++i) {
    const std::string label = std::string(conditions[i / 2]) +
                              ", player.T_C=" + (i % 2 ? "0.2" : "0.1") +
                              ", state.force_sigma_scale=0.5" + ", record.executions=100";
    d.lines.push_back({label, {0, 0.5, 1, 2}, {60.0 + 8 * i, 70.0 + 8 * i, 85.0, 90.0 + 4 * i}});
  }
  const PlotImage p = sweep_ratio_plot(d);
  keep(p, "sweep_long_labels");
  const Image im = decode_png(p.png, "long.png");
  const Frame f = plot_frame(im);
  EXPECT_GT(f.right - f.left, 600);  // the wrapped legend leaves the plot most of the width
  // Between x = 0 and 0.5 line 0 (60 -> 70 %) and line 9 (132 -> 142 %) run apart in the same
  // colour: both in most columns, only line 0 where line 9's dashes leave a gap.
  const std::vector<double> m = marker_columns(im, f, kSweepLineColours[0]);
  ASSERT_EQ(m.size(), 4u);
  int both = 0, one = 0;
  for (int x = static_cast<int>(m[0]) + 8; x < static_cast<int>(m[1]) - 8; ++x) {
    const int runs = runs_in_column(im, f, x, kSweepLineColours[0]);
    both += runs == 2;
    one += runs == 1;
  }
  EXPECT_GT(both, 50);
  EXPECT_GT(one, 10);
}

// A sweep.json as sweep_json writes it, cut to what the reader needs: two axes, two
// conditions, the summary in the sweep's order (first axis slowest, then the condition).
nlohmann::json two_axis_sweep() {
  nlohmann::json summary = nlohmann::json::array();
  double ratio = 0.5;
  for (double kp : {10.0, 20.0})
    for (double tc : {0.1, 0.2})
      for (const char* c : {"flat", "slope=20"}) {
        summary.push_back({{"values", {kp, tc}}, {"condition", c}, {"v_ratio", ratio}});
        ratio += 0.1;
      }
  summary[3]["v_ratio"] = nullptr;  // kp 10, T_C 0.2, slope: open-loop stood still
  return {{"format", "sensegraph-sweep"},
          {"version", 1},
          {"axes",
           {{{"name", "servo.kp"}, {"values", {10.0, 20.0}}},
            {{"name", "player.T_C"}, {"values", {0.1, 0.2}}}}},
          {"conditions", {"flat", "slope=20"}},
          {"summary", summary}};
}

TEST(SweepPlotData, OnePlotPerAxisWithALinePerConditionAndOtherValues) {
  const std::vector<SweepPlotData> plots = sweep_plots_from_json(two_axis_sweep());
  ASSERT_EQ(plots.size(), 2u);
  const SweepPlotData& kp = plots[0];
  EXPECT_EQ(kp.parameter, "servo.kp");
  EXPECT_EQ(kp.unit, "N m/rad");  // from sweep_parameters()
  ASSERT_EQ(kp.lines.size(), 4u);
  EXPECT_EQ(kp.lines[0].label, "flat, player.T_C=0.1");
  EXPECT_EQ(kp.lines[1].label, "flat, player.T_C=0.2");
  EXPECT_EQ(kp.lines[2].label, "slope=20, player.T_C=0.1");
  EXPECT_EQ(kp.lines[0].x, (std::vector<double>{10, 20}));
  // Summary order kp, T_C, condition: ratios 0.5 0.6 0.7 (null) 0.9 1.0 1.1 1.2.
  EXPECT_NEAR(kp.lines[0].ratio_percent[0], 50, 1e-9);
  EXPECT_NEAR(kp.lines[0].ratio_percent[1], 90, 1e-9);
  EXPECT_NEAR(kp.lines[2].ratio_percent[1], 100, 1e-9);
  EXPECT_TRUE(std::isnan(kp.lines[3].ratio_percent[0]));
  EXPECT_NEAR(kp.lines[3].ratio_percent[1], 120, 1e-9);

  const SweepPlotData& tc = plots[1];
  EXPECT_EQ(tc.parameter, "player.T_C");
  EXPECT_EQ(tc.unit, "s");
  ASSERT_EQ(tc.lines.size(), 4u);
  EXPECT_EQ(tc.lines[1].label, "flat, servo.kp=20");
  EXPECT_EQ(tc.lines[1].x, (std::vector<double>{0.1, 0.2}));
  EXPECT_NEAR(tc.lines[1].ratio_percent[0], 90, 1e-9);
  EXPECT_NEAR(tc.lines[1].ratio_percent[1], 110, 1e-9);
  EXPECT_TRUE(std::isnan(tc.lines[2].ratio_percent[1]));  // slope, kp 10, T_C 0.2
}

TEST(SweepPlotData, MissingEntriesAreNanAndNoAxesGiveNoPlots) {
  nlohmann::json sweep = two_axis_sweep();
  sweep["summary"].erase(sweep["summary"].begin() + 7, sweep["summary"].end());  // cut short
  const std::vector<SweepPlotData> plots = sweep_plots_from_json(sweep);
  EXPECT_TRUE(std::isnan(plots[0].lines[3].ratio_percent[1]));
  EXPECT_NEAR(plots[0].lines[1].ratio_percent[1], 110, 1e-9);

  nlohmann::json flat = two_axis_sweep();
  flat["axes"] = nlohmann::json::array();
  flat["summary"] = {{{"values", nlohmann::json::array()}, {"condition", "flat"}, {"v_ratio", 1}}};
  EXPECT_TRUE(sweep_plots_from_json(flat).empty());
}

TEST(SweepPlotData, SeverityCurvesPlotTheRatioAgainstTheOpenLoopsOwnLoss) {
  // Open-loop 10 cm/s on flat, 8 at friction 0.5 (20 % loss), 5 at 0.1 (50 %); 9 on a 10 deg
  // slope (10 %); "rough" counts as roughness 1; a combined condition is left out.
  nlohmann::json summary = nlohmann::json::array();
  const auto entry = [&](const char* c, double open_loop, double ratio) {
    summary.push_back({{"values", nlohmann::json::array()},
                       {"condition", c},
                       {"open_loop_v_cm_s", {{"mean", open_loop}}},
                       {"v_ratio", ratio}});
  };
  entry("flat", 10, 1.3);
  entry("friction=0.1", 5, 0.7);
  entry("friction=0.5", 8, 1.5);
  entry("slope=10", 9, 0.9);
  entry("rough", 1, 0.8);
  entry("friction=0.5,slope=10", 4, 2.0);
  const nlohmann::json sweep = {
      {"format", "sensegraph-sweep"},
      {"version", 1},
      {"axes", nlohmann::json::array()},
      {"conditions",
       {"flat", "friction=0.1", "friction=0.5", "slope=10", "rough", "friction=0.5,slope=10"}},
      {"summary", summary}};
  const std::vector<SweepPlotData> plots = severity_plots_from_json(sweep);
  ASSERT_EQ(plots.size(), 1u);
  ASSERT_EQ(plots[0].lines.size(), 3u);  // friction, roughness, slope
  const SweepLine& friction = plots[0].lines[0];
  EXPECT_EQ(friction.label, "friction");
  ASSERT_EQ(friction.x.size(), 3u);
  EXPECT_NEAR(friction.x[0], 0, 1e-9);
  EXPECT_NEAR(friction.x[1], 20, 1e-9);
  EXPECT_NEAR(friction.x[2], 50, 1e-9);
  EXPECT_NEAR(friction.ratio_percent[0], 130, 1e-9);  // flat's point starts every line
  EXPECT_NEAR(friction.ratio_percent[1], 150, 1e-9);
  EXPECT_NEAR(friction.ratio_percent[2], 70, 1e-9);
  EXPECT_EQ(plots[0].lines[1].label, "roughness");
  EXPECT_NEAR(plots[0].lines[1].x[1], 90, 1e-9);
  EXPECT_EQ(plots[0].lines[2].label, "slope");
  // A sweep with axes has parameter plots instead.
  EXPECT_TRUE(severity_plots_from_json(two_axis_sweep()).empty());
}

TEST(SweepPlotData, RejectsASummaryThatDoesNotMatchTheAxes) {
  nlohmann::json sweep = two_axis_sweep();
  sweep["summary"][2]["values"][1] = 0.15;
  try {
    sweep_plots_from_json(sweep, "mine.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mine.json");
    EXPECT_NE(e.reason().find("0.15 is not one of the values of axis \"player.T_C\""),
              std::string::npos)
        << e.reason();
  }
  sweep = two_axis_sweep();
  sweep["summary"][0]["condition"] = "mud";
  EXPECT_THROW(sweep_plots_from_json(sweep), InputError);
  sweep = two_axis_sweep();
  sweep["format"] = "sensegraph-graph";
  EXPECT_THROW(sweep_plots_from_json(sweep), InputError);
}

}  // namespace
}  // namespace sg
