// The paper protocol's report on hand-made results: the table rows, and what it says about t_T
// when the flat replays measured it and when they could not (the paper's 45 ms stands in).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/experiment/paper_report.h"
#include "core/experiment/sign_test.h"

namespace sg {
namespace {

RunResult run(double v, double t_T = 0, double tempo = 1) {
  RunResult r;
  r.mean_velocity_cm_s = v;
  r.velocity_measured = true;
  r.graph.mean_transition_time_s = t_T;
  r.tempo = tempo;
  return r;
}

// A graph replay's run with its decisions: 10 edge, 30 inside-no-edge, 60 reach, 0 hold; the
// distance set by joints 20 times, forces 70, time 10.
RunResult replay(double v, double t_T, double tempo) {
  RunResult r = run(v, t_T, tempo);
  r.graph.present = true;
  r.graph.decisions_per_branch = {10, 30, 60, 0};
  r.graph.decisions_per_channel_kind = {20, 70, 10};
  return r;
}

PaperResults results(bool measured) {
  PaperResults r;
  r.protocol = PaperProtocol::quick_version();
  for (const PaperReference& ref : paper_references())
    r.conditions.push_back({ref.condition,
                            ref.label,
                            {run(8.0)},
                            {replay(12.0, 0.047, 1.3)},
                            {run(10.0, 0, 1.3)},
                            {}});
  r.noise = {"rough,noise", "rough terrain + servo noise", {run(1.0)}, {run(1.5)}, {}, {}};
  r.graph_tempo = 1.3;
  r.graph_tempo_measured = true;
  r.transition_time_measured = measured;
  r.transition_time_s = measured ? 0.0468 : kPaperTransitionTime;
  return r;
}

TEST(PaperReport, TableHasARowPerConditionWithTheRatio) {
  const std::string md = paper_results_markdown(results(true));
  // Without reflex runs (results of before the baseline) its two columns are dashes.
  EXPECT_NE(md.find("| identical conditions (`flat`) | 8.00 | 12.00 | 150 % | 5.25 | 7.86 | 150 % "
                    "| – | – |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("rough terrain + servo noise (`rough,noise`"), std::string::npos);
  EXPECT_EQ(md.find("Reflex baseline without a graph"), std::string::npos);
}

TEST(PaperReport, TheReflexBaselineHasAColumnWithItsRatioToOpenLoopAndItsSignTests) {
  PaperResults r = results(true);
  // Identical conditions, five seeds: open-loop 8, the graph 12, the reflex 10 (faster than
  // open-loop in all five, slower than the graph in four, tied in one).
  r.conditions[0].open_loop = {run(8), run(8), run(8), run(8), run(8)};
  r.conditions[0].graph = {run(12), run(12), run(12), run(12), run(10)};
  r.conditions[0].reflex = {run(10), run(10), run(10), run(10), run(10)};
  for (RunResult& x : r.conditions[0].reflex) x.forward_progress_m = 2.5;
  const std::string md = paper_results_markdown(r);
  EXPECT_NE(md.find("| paper ratio | reflex | reflex / open-loop |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| identical conditions (`flat`) | 8.00 ± 0.00 | 11.60 ± 0.89 | 145 % | 5.25 | "
                    "7.86 | 150 % | 10.00 ± 0.00 | 125 % |\n"),
            std::string::npos)
      << md;
  // The other rows have no reflex runs; the noise row never has.
  EXPECT_NE(md.find("| friction 10 % (`friction=0.1`) | 8.00 | 12.00 | 150 % | 4.84 | 8.12 | 168 % "
                    "| – | – |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1.90 ± 0.94 | 158 % | – | – |\n"), std::string::npos) << md;
  // Reflex faster than open-loop 5 of 5 (p = 2/32); the graph faster than the reflex in 4 of 5
  // with one tie (p = 2/16).
  EXPECT_NE(md.find("| identical conditions | 2.50 ± 0.00 | 0.0000 ± 0.0000 | 5 of 5, p = 0.0625 | "
                    "4 of 5, p = 0.125 |"),
            std::string::npos)
      << md;
  const nlohmann::json j = paper_results_json(r);
  ASSERT_EQ(j["conditions"][0]["reflex"].size(), 5u);
  EXPECT_DOUBLE_EQ(j["conditions"][0]["reflex"][0]["mean_velocity_cm_s"].get<double>(), 10.0);
  EXPECT_TRUE(j["conditions"][1]["reflex"].empty());
}

TEST(PaperReport, ComparesTheGraphWithOpenLoopAtItsTempoAndSharesItsDecisions) {
  const std::string md = paper_results_markdown(results(true));
  EXPECT_NE(md.find("Tempo of the graph replay in identical conditions (t* advance per second): "
                    "1.300."),
            std::string::npos)
      << md;
  // 12 cm/s through the graph against 10 open-loop at tempo 1.3: 120 %.
  EXPECT_NE(md.find("| identical conditions | 10.00 | 120 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| identical conditions | 10 % | 30 % | 60 % | 0 % | 20 % | 70 % | 10 % | "
                    "1.30 |"),
            std::string::npos)
      << md;
  const nlohmann::json j = paper_results_json(results(true));
  EXPECT_DOUBLE_EQ(j["graph_tempo"].get<double>(), 1.3);
  EXPECT_DOUBLE_EQ(j["conditions"][0]["open_loop_at_graph_tempo"][0]["tempo"].get<double>(), 1.3);
  EXPECT_EQ(j["conditions"][0]["graph"][0]["graph"]["decisions"]["per_branch"]["reach"], 60);
}

TEST(PaperReport, EachRowHasAPairedSignTest) {
  PaperResults r = results(true);
  // Five seeds of identical conditions: the graph faster in 4, slower in 1.
  r.conditions[0].open_loop = {run(8), run(8), run(8), run(8), run(8)};
  r.conditions[0].graph = {run(9), run(9), run(9), run(7), run(9)};
  const std::string md = paper_results_markdown(r);
  // P(X <= 1) for Binomial(5, 1/2) = 6/32; two-sided 0.375.
  EXPECT_NE(md.find("| identical conditions | 4 of 5, p = 0.375 |"), std::string::npos) << md;
}

TEST(SignTest, CountsWinsAndGivesTheExactTwoSidedBinomialP) {
  const SignTest all = paired_sign_test({1, 2, 3, 4, 5}, {2, 3, 4, 5, 6});
  EXPECT_EQ(all.wins, 5);
  EXPECT_EQ(all.losses, 0);
  EXPECT_DOUBLE_EQ(all.p_two_sided, 2.0 / 32.0);  // the smallest p five pairs can give
  const SignTest half = paired_sign_test({1, 1, 1, 1}, {2, 2, 0, 0});
  EXPECT_DOUBLE_EQ(half.p_two_sided, 1.0);
  const SignTest ties = paired_sign_test({1, 1, 1}, {1, 2, 1});
  EXPECT_EQ(ties.ties, 2);
  EXPECT_DOUBLE_EQ(ties.p_two_sided, 1.0);  // one untied pair
  // 10 of 10: 2 / 1024.
  EXPECT_DOUBLE_EQ(
      paired_sign_test(std::vector<double>(10, 0), std::vector<double>(10, 1)).p_two_sided,
      2.0 / 1024.0);
  EXPECT_THROW(paired_sign_test({1}, {1, 2}), std::invalid_argument);
}

TEST(PaperReport, SaysWhenTransitionTimeWasMeasured) {
  const std::string md = paper_results_markdown(results(true));
  EXPECT_NE(md.find("t_T in graph replay (identical conditions): 46.8 ms (paper: 45 ms)"),
            std::string::npos)
      << md;
  EXPECT_TRUE(paper_results_json(results(true))["transition_time_measured"].get<bool>());
}

TEST(PaperReport, SaysWhenThePapersTransitionTimeStoodIn) {
  const std::string md = paper_results_markdown(results(false));
  EXPECT_NE(md.find("t_T: **not measured**"), std::string::npos) << md;
  EXPECT_NE(md.find("uses the paper's 45 ms instead"), std::string::npos) << md;
  EXPECT_EQ(md.find("46.8 ms"), std::string::npos);
  const nlohmann::json j = paper_results_json(results(false));
  EXPECT_FALSE(j["transition_time_measured"].get<bool>());
  EXPECT_DOUBLE_EQ(j["transition_time_s"].get<double>(), 0.045);
}

}  // namespace
}  // namespace sg
