// A learning replay in the simulation (core/experiment/online_learning_study.h): on a floor
// the graph was not recorded on, the replay meets states outside Delta of every node and the
// graph grows by them; the learnt graph loads back from its file and replays.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/experiment/learning_progress.h"
#include "core/experiment/online_learning_study.h"
#include "core/graph/graph_file.h"
#include "robot_fixture.h"

namespace sg {
namespace {

// A hand-made run: 10 ms samples, the centre of mass 1 cm forward per sample for 1 s, then
// back 1 cm per sample for 1 s (sample k is taken at (k + 1) * 10 ms).
RunResult there_and_back() {
  RunResult run;
  run.sample_period_s = 0.01;
  run.com_start = Eigen::Vector3d(0.5, 0, 0.1);
  double x = 0.5;
  for (int k = 0; k < 200; ++k) {
    x += k < 100 ? 0.01 : -0.01;
    run.com_trajectory.emplace_back(x, 0, 0.1);
  }
  return run;
}

TEST(LearningProgress, TheRewardIsTheForwardDisplacementOverTheWindowAroundEachTransition) {
  const RunResult run = there_and_back();
  EXPECT_DOUBLE_EQ(com_x_at(run, 0.0), 0.5);
  EXPECT_NEAR(com_x_at(run, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(com_x_at(run, 1.0), 1.5, 1e-12);
  EXPECT_NEAR(com_x_at(run, 9.0), 0.5, 1e-12);  // clamped to the run's end
  const std::vector<double> p =
      progress_around(run, {{0, 0.5, 0.1}, {1, 1.0, 0.1}, {2, 1.5, 0.1}, {3, 0.1, 0.1}}, 0.4);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(p[0], 0.4, 1e-12);   // going forward: 20 samples x 2 cm
  EXPECT_NEAR(p[1], 0.0, 1e-12);   // the turn: as far forward as back
  EXPECT_NEAR(p[2], -0.4, 1e-12);  // going back
  EXPECT_NEAR(p[3], 0.3, 1e-12);   // the window clamped at the start: 0 .. 0.3 s
}

TEST(OnlineLearningRun, ALearningReplayOnLowFrictionAddsNodesAndTheFileLoadsBack) {
  RecordOptions record;
  record.executions = 20;
  const RecordResult offline =
      record_graph(test::humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, record);
  ASSERT_TRUE(offline.ok) << offline.error;
  const MotionGraph& graph = *offline.graph;

  RunOptions run;
  run.duration = 10;
  run.keep_velocity_series = false;
  const LearningReplay l =
      learning_replay(test::humanoid(), graph, Condition::parse("friction=0.1"), SimConfig{}, run);
  ASSERT_TRUE(l.replay.run.ok) << l.replay.run.error;
  EXPECT_GT(l.nodes_added, 0);
  EXPECT_GT(l.edges_added, 0);
  EXPECT_EQ(l.learned.node_count(), graph.node_count() + static_cast<std::size_t>(l.nodes_added));
  // Every offline node and edge is still there, with its recorded weight.
  for (const Edge& e : graph.edges()) {
    const Edge& kept = l.learned.edge(*l.learned.find_edge(e.from, e.to));
    EXPECT_EQ(kept.weight, e.weight);
    EXPECT_EQ(kept.origin, Origin::Offline);
  }
  std::int64_t online = 0;
  for (const Edge& e : l.learned.edges()) online += e.online_weight;
  EXPECT_GT(online, 0);  // the replay took recorded transitions too
  // Every learnt node carries a motor command (the player's targets when it met the state).
  for (std::size_t i = graph.node_count(); i < l.learned.node_count(); ++i)
    EXPECT_EQ(l.learned.node(i).commanded.size(), l.learned.node(i).angles.size());

  const auto path = std::filesystem::temp_directory_path() / "sg_online_learning_run.json";
  save_graph(l.learned, path.string());
  const MotionGraph loaded = load_graph(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(graph_to_json(loaded), graph_to_json(l.learned));
  EXPECT_EQ(loaded.metadata().online_episodes, 1);

  // The same replay (same graph, floor and seed) learnt with the progress rule keeps a part
  // of it: what happened while the robot went forward.
  const LearningReplay p =
      learning_replay(test::humanoid(), graph, Condition::parse("friction=0.1"), SimConfig{}, run,
                      {}, LearnRule::Progress);
  ASSERT_TRUE(p.replay.run.ok) << p.replay.run.error;
  EXPECT_DOUBLE_EQ(p.replay.run.mean_velocity_cm_s, l.replay.run.mean_velocity_cm_s);
  EXPECT_EQ(p.learned.metadata().online_rule, LearnRule::Progress);
  EXPECT_LE(p.nodes_added, l.nodes_added);
  EXPECT_LE(p.edges_added, l.edges_added);
  std::int64_t credited = 0;
  for (const Edge& e : p.learned.edges()) credited += e.online_weight;
  EXPECT_LE(credited, online);
  EXPECT_GT(credited, 0);  // it crawls forward on friction=0.1 (2-3 cm/s), so most counts stay
  EXPECT_TRUE(p.replay.run.com_trajectory.empty());  // kept for the reward only
}

}  // namespace
}  // namespace sg
