// The decision chart looked at pixel by pixel (segments in proportion to the counts, an empty
// bar for a condition without decisions), and the decision counts read from results.json.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "figure_fixtures.h"
#include "keyframes/io/input_error.h"
#include "render/decision_figure.h"
#include "render/png_io.h"

namespace sg {
namespace {

const DecisionShares kRow{"identical conditions", {10, 30, 60, 0}, {20, 70, 10}};

// SG_TEST_IMAGE_DIR=/some/dir keeps the charts to look at.
void keep(const PlotImage& p, const std::string& name) {
  if (const char* dir = std::getenv("SG_TEST_IMAGE_DIR"))
    std::ofstream(std::string(dir) + "/" + name + ".png", std::ios::binary) << p.png;
}

int count_in_row(const Image& im, int y, unsigned rgb) {
  int n = 0;
  for (int x = 0; x < im.width; ++x) n += test::has_colour(im.at(x, y), rgb);
  return n;
}

// The row where rgb covers the most pixels: through its bar, above or below the percent label
// (which sits in the bar's middle rows).
int densest_row(const Image& im, unsigned rgb) {
  int best = 0, best_count = -1;
  for (int y = 0; y < im.height; ++y)
    if (const int n = count_in_row(im, y, rgb); n > best_count) best = y, best_count = n;
  return best;
}

int first_in_row(const Image& im, int y, unsigned rgb) {
  for (int x = 0; x < im.width; ++x)
    if (test::has_colour(im.at(x, y), rgb)) return x;
  return -1;
}

// Rows where rgb covers more than min_pixels: wider than the legend's swatch means a bar.
int rows_wider_than(const Image& im, unsigned rgb, int min_pixels) {
  int rows = 0;
  for (int y = 0; y < im.height; ++y) rows += count_in_row(im, y, rgb) > min_pixels;
  return rows;
}

TEST(DecisionFigure, SegmentsAreInProportionToTheCounts) {
  const PlotImage p = decision_shares_chart({kRow});
  keep(p, "decisions_one_row");
  const Image im = decode_png(p.png, "decisions.png");
  EXPECT_EQ(im.width, p.width);
  EXPECT_EQ(im.height, p.height);

  const int y = densest_row(im, kBranchColours[2]);  // reach
  std::array<int, 4> branch{};
  for (std::size_t i = 0; i < 4; ++i) branch[i] = count_in_row(im, y, kBranchColours[i]);
  const double length = branch[0] + branch[1] + branch[2] + branch[3];
  EXPECT_GT(length, 500);  // a usable scale
  EXPECT_NEAR(branch[2] / length, 0.60, 0.01);
  EXPECT_NEAR(branch[1] / length, 0.30, 0.01);
  EXPECT_NEAR(branch[0] / length, 0.10, 0.01);
  EXPECT_EQ(branch[3], 0);  // no hold decisions: no hold segment, not even a sliver
  // In the branches' order, left to right.
  EXPECT_LT(first_in_row(im, y, kBranchColours[0]), first_in_row(im, y, kBranchColours[1]));
  EXPECT_LT(first_in_row(im, y, kBranchColours[1]), first_in_row(im, y, kBranchColours[2]));

  const int y2 = densest_row(im, kChannelKindColours[1]);  // force
  std::array<int, 3> kind{};
  for (std::size_t i = 0; i < 3; ++i) kind[i] = count_in_row(im, y2, kChannelKindColours[i]);
  const double length2 = kind[0] + kind[1] + kind[2];
  EXPECT_NEAR(kind[1] / length2, 0.70, 0.01);
  EXPECT_NEAR(kind[0] / length2, 0.20, 0.01);
  EXPECT_NEAR(kind[2] / length2, 0.10, 0.01);
  EXPECT_NEAR(length2, length, 1);  // both bars are 100 % of the same width
  EXPECT_GT(y2, y);                 // the channel bar under the branch bar
  for (unsigned c : kChannelKindColours) EXPECT_EQ(count_in_row(im, y, c), 0);
}

TEST(DecisionFigure, AConditionWithoutDecisionsGetsAnEmptyBar) {
  const DecisionShares none{"older file", {}, {}};
  const Image both = decode_png(decision_shares_chart({kRow, none}).png, "both.png");
  keep(decision_shares_chart({kRow, none}), "decisions_empty_row");
  // One reach segment (a bar 24 pixels tall), not two.
  const int one_bar = rows_wider_than(both, kBranchColours[2], 40);
  EXPECT_GT(one_bar, 15);
  EXPECT_LT(one_bar, 40);
  const Image alone = decode_png(decision_shares_chart({none}).png, "none.png");
  for (unsigned c : kBranchColours) EXPECT_EQ(rows_wider_than(alone, c, 40), 0);
  for (unsigned c : kChannelKindColours) EXPECT_EQ(rows_wider_than(alone, c, 40), 0);
  EXPECT_GT(both.height, alone.height);  // a block per condition
}

TEST(DecisionFigure, TheSvgIsValid) {
  const PlotImage p = decision_shares_chart({kRow, {"rough terrain + servo noise", {}, {}}});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(p.svg.c_str(), p.svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
}

nlohmann::json graph_run(bool ok, nlohmann::json counts) {
  nlohmann::json run = {{"mode", "graph"}, {"ok", ok}};
  run["graph"] = {{"offline_nodes", 10}};
  if (!counts.is_null()) run["graph"]["decisions"] = std::move(counts);
  return run;
}

nlohmann::json decisions(int edge, int inside, int reach, int hold, int joint, int force,
                         int time) {
  return {{"per_branch",
           {{"edge", edge}, {"inside-no-edge", inside}, {"reach", reach}, {"hold", hold}}},
          {"mean_distance_per_branch", {{"edge", 0.5}}},
          {"per_channel_kind", {{"joint", joint}, {"force", force}, {"time", time}}}};
}

TEST(DecisionShares, SumsTheOkGraphRunsOfEachCondition) {
  const nlohmann::json results = {
      {"conditions",
       {{{"condition", "flat"},
         {"label", "identical conditions"},
         {"graph",
          {graph_run(true, decisions(5, 1, 3, 1, 7, 2, 1)),
           graph_run(true, decisions(1, 0, 2, 0, 1, 1, 1)),
           graph_run(false, decisions(100, 100, 100, 100, 100, 100, 100)),     // failed: left out
           {{"mode", "graph"}, {"ok", true}}}}},                               // no "graph" at all
        {{"condition", "slope=20"}, {"graph", {graph_run(true, nullptr)}}}}},  // older file
      {"noise",
       {{"condition", "rough,noise"},
        {"graph", {graph_run(true, decisions(0, 0, 4, 0, 4, 0, 0))}}}}};
  const std::vector<DecisionShares> rows = decision_shares_from_results(results);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].label, "identical conditions");
  EXPECT_EQ(rows[0].branch, (std::array<double, 4>{6, 1, 5, 1}));
  EXPECT_EQ(rows[0].channel_kind, (std::array<double, 3>{8, 3, 2}));
  EXPECT_EQ(rows[1].label, "slope=20");  // no label: the condition
  EXPECT_EQ(rows[1].branch, (std::array<double, 4>{}));
  EXPECT_EQ(rows[1].channel_kind, (std::array<double, 3>{}));
  EXPECT_EQ(rows[2].label, "rough terrain + servo noise");
  EXPECT_EQ(rows[2].branch, (std::array<double, 4>{0, 0, 4, 0}));
}

TEST(DecisionShares, RejectsCountsThatAreNotCounts) {
  nlohmann::json d = decisions(1, 1, 1, 1, 1, 1, 1);
  d["per_branch"]["reach"] = "many";
  const nlohmann::json results = {
      {"conditions", {{{"condition", "flat"}, {"graph", {graph_run(true, d)}}}}}};
  try {
    decision_shares_from_results(results, "mine.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mine.json");
    EXPECT_NE(e.reason().find("reach"), std::string::npos) << e.reason();
  }
  EXPECT_THROW(decision_shares_from_results(nlohmann::json{{"conditions", 3}}), InputError);
}

}  // namespace
}  // namespace sg
