// The graph driven by the simulation: recording the crawl's graph, replaying it, and the
// paper's protocol giving the same numbers whatever the number of threads.
#include <gtest/gtest.h>

#include "core/experiment/graph_runs.h"
#include "core/experiment/paper_protocol.h"
#include "core/experiment/paper_report.h"
#include "core/experiment/parallel_runs.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "keyframes/motion_file.h"
#include "robot_fixture.h"

namespace sg {
namespace {

const Motion& crawl() {
  return test::crawl_motion();
}

const MotionGraph& crawl_graph() {
  static const std::unique_ptr<MotionGraph> g = [] {
    RecordOptions o;
    o.executions = 20;
    RecordResult r = record_graph(test::humanoid(), crawl(), Condition{}, SimConfig{}, o);
    EXPECT_TRUE(r.ok) << r.error;
    return std::move(r.graph);
  }();
  return *g;
}

TEST(GraphRuns, RecordingTheCrawlGivesAPeriodicGraphWithoutSelfLoops) {
  const MotionGraph& g = crawl_graph();
  EXPECT_EQ(g.metadata().executions, 20);  // one execution per period
  EXPECT_DOUBLE_EQ(g.metadata().period, crawl().period);
  EXPECT_EQ(g.metadata().joint_names, test::humanoid().joint_names());
  EXPECT_EQ(g.metadata().start_rpy, start_rpy(crawl()));
  EXPECT_GT(g.node_count(), 20u);
  EXPECT_DOUBLE_EQ(g.node(0).time, 0.0);
  for (const Node& n : g.nodes()) {
    EXPECT_GE(n.time, 0.0);
    EXPECT_LT(n.time, crawl().period);
  }
  for (const Edge& e : g.edges()) {
    EXPECT_NE(e.from, e.to);
    EXPECT_GT(e.weight, 0);
  }
  // Every node but the last one made has somewhere to go.
  size_t dead_ends = 0;
  for (const Node& n : g.nodes()) dead_ends += g.out_edges(n.id).empty();
  EXPECT_LE(dead_ends, 1u);
  // Every node keeps what the servos were commanded when it was made. The P servos hold
  // their loads with a standing error, so the encoders read a little less than commanded:
  // visibly (mean over nodes and joints above 0.5 mrad) but far from a whole posture off.
  double error_sum = 0.0;
  for (const Node& n : g.nodes()) {
    ASSERT_EQ(n.commanded.size(), n.angles.size());
    error_sum += (n.commanded - n.angles).cwiseAbs().mean();
  }
  const double mean_error = error_sum / static_cast<double>(g.node_count());
  EXPECT_GT(mean_error, 5e-4);
  EXPECT_LT(mean_error, 0.1);
}

TEST(GraphRuns, APeriodicMotionCanBeRecordedAsOneRunFromRestPerPeriod) {
  // Hypothesis c of the robustness study: fresh starts instead of one long crawl. Each period
  // is its own execution, from rest, with its own seed.
  RecordOptions o;
  o.executions = 3;
  o.continuous_periodic = false;
  const RecordResult r = record_graph(test::humanoid(), crawl(), Condition{}, SimConfig{}, o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.graph->metadata().executions, 3);
  EXPECT_NEAR(r.simulated_s, 3 * crawl().period, 0.01);
  int last_execution = -1;
  for (const Node& n : r.graph->nodes()) last_execution = std::max(last_execution, n.execution);
  EXPECT_EQ(last_execution, 2);
  // Not the same recording as one run of three periods.
  o.continuous_periodic = true;
  const RecordResult one = record_graph(test::humanoid(), crawl(), Condition{}, SimConfig{}, o);
  EXPECT_EQ(one.graph->metadata().executions, 3);
  EXPECT_NE(graph_to_json(*one.graph), graph_to_json(*r.graph));
}

TEST(GraphRuns, AWarmUpIsPlayedButNotRecorded) {
  // The warm-up hypothesis of the robustness study: the recorder first sees the crawl one
  // period after its start, in motion, not at rest before the first step.
  RecordOptions o;
  o.executions = 3;
  const RecordResult cold = record_graph(test::humanoid(), crawl(), Condition{}, SimConfig{}, o);
  o.warmup_periods = 1;
  const RecordResult warm = record_graph(test::humanoid(), crawl(), Condition{}, SimConfig{}, o);
  ASSERT_TRUE(cold.ok && warm.ok) << cold.error << warm.error;
  EXPECT_EQ(warm.graph->metadata().executions, 3);  // the warm-up is no execution
  EXPECT_NEAR(warm.simulated_s, cold.simulated_s, 0.01);
  // The first node is the state a period into the crawl, at the cycle's start again (within a
  // sample: the period is not a whole number of samples), and no longer the resting one.
  const Node& first = warm.graph->node(0);
  EXPECT_LT(std::min(first.time, crawl().period - first.time), 0.003);
  EXPECT_GT((first.angles - cold.graph->node(0).angles).cwiseAbs().maxCoeff(), 0.01);
  for (const Node& n : warm.graph->nodes()) {
    EXPECT_GE(n.created_at, 0.0);
    EXPECT_LT(n.created_at, 3 * crawl().period + 0.01);  // its clock starts with the recording
  }
}

TEST(GraphRuns, ReplayInIdenticalConditionsKeepsCrawlingForward) {
  const MotionGraph pruned = prune(crawl_graph());
  RunOptions o;
  o.duration = 16;
  const ReplayResult r = replay_graph(test::humanoid(), pruned, Condition{}, SimConfig{}, o);
  ASSERT_TRUE(r.run.ok) << r.run.error;
  EXPECT_GT(r.run.forward_progress_m, 0.3);
  EXPECT_LT(r.run.fall_time_s, 0.0);
  EXPECT_GT(r.run.graph.visited_offline_nodes, static_cast<long>(pruned.node_count() / 4));
  // Both branches of II-B are used; most commands are Reach commands (outside Delta), see
  // docs/interpretation.md.
  EXPECT_GT(r.run.graph.edge_commands, 10);
  EXPECT_GT(r.run.graph.reach_commands, r.run.graph.edge_commands);
  ASSERT_NE(r.trace, nullptr);
  EXPECT_EQ(r.trace->node_count(),
            pruned.node_count() + static_cast<size_t>(r.run.graph.new_states));
}

TEST(GraphRuns, ParallelReplaysMatchSerialOnes) {
  const MotionGraph pruned = prune(crawl_graph());
  RunOptions o;
  o.duration = 3;
  std::vector<Job<RunResult>> jobs;
  for (std::uint64_t seed : {1, 2, 3}) {
    jobs.push_back([&, seed] {
      SimConfig c;
      c.seed = seed;
      ReplayOptions r;
      r.noise_seed = seed;
      return replay_graph(test::humanoid(), pruned, Condition::parse("rough:4,noise"), c, o, r).run;
    });
  }
  const std::vector<RunResult> serial = run_in_parallel<RunResult>(jobs, 1);
  const std::vector<RunResult> parallel = run_in_parallel<RunResult>(jobs, 3);
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(serial[i].com_end, parallel[i].com_end) << i;
    EXPECT_EQ(serial[i].graph.edge_commands, parallel[i].graph.edge_commands);
  }
}

TEST(GraphRuns, NoisyOpenLoopBaselineFollowsTheMotionInTransitions) {
  // With noise but before v(t) exists (t < 8 s) the baseline is the motion's postures joined by
  // linear transitions of t_T: the robot still crawls forward.
  RunOptions o;
  o.duration = 6;
  o.transition_time = 0.045;
  const RunResult r =
      run_open_loop(test::humanoid(), crawl(), Condition::parse("noise"), SimConfig{}, o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_GT(r.forward_progress_m, 0.1);
}

}  // namespace
}  // namespace sg
