// A learning replay in the simulation (core/experiment/online_learning_study.h): on a floor
// the graph was not recorded on, the replay meets states outside Delta of every node and the
// graph grows by them; the learnt graph loads back from its file and replays.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/experiment/online_learning_study.h"
#include "core/graph/graph_file.h"
#include "robot_fixture.h"

namespace sg {
namespace {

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
}

}  // namespace
}  // namespace sg
