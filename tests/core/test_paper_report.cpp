// The paper protocol's report on hand-made results: the table rows, and what it says about t_T
// when the flat replays measured it and when they could not (the paper's 45 ms stands in).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/experiment/paper_report.h"

namespace sg {
namespace {

RunResult run(double v, double t_T = 0) {
  RunResult r;
  r.mean_velocity_cm_s = v;
  r.velocity_measured = true;
  r.graph.mean_transition_time_s = t_T;
  return r;
}

PaperResults results(bool measured) {
  PaperResults r;
  r.protocol = PaperProtocol::quick_version();
  for (const PaperReference& ref : paper_references())
    r.conditions.push_back({ref.condition, ref.label, {run(8.0)}, {run(12.0, 0.047)}});
  r.noise = {"rough,noise", "rough terrain + servo noise", {run(1.0)}, {run(1.5)}};
  r.transition_time_measured = measured;
  r.transition_time_s = measured ? 0.0468 : kPaperTransitionTime;
  return r;
}

TEST(PaperReport, TableHasARowPerConditionWithTheRatio) {
  const std::string md = paper_results_markdown(results(true));
  EXPECT_NE(md.find("| identical conditions (`flat`) | 8.00 | 12.00 | 150 % | 5.25 | 7.86"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("rough terrain + servo noise (`rough,noise`"), std::string::npos);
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
