// The graph file: exact round trips, and every kind of bad file rejected at its line.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "core/graph/graph_recorder.h"
#include "keyframes/io/input_error.h"

namespace sg {
namespace {

GraphMetadata small_metadata() {
  GraphMetadata m;
  m.motion_name = "crawl";
  m.robot_name = "vision4g";
  m.joint_names = {"knee"};
  m.fsr_names = {"foot"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 0.005);
  m.fsr_sigma = Eigen::VectorXd::Constant(1, 0.1);
  m.period = 1.0;
  return m;
}

// Three nodes and the edges 0 -> 1 (weight 2) and 1 -> 2 (weight 1). Its file has a fixed
// layout, which the line numbers in the tests below refer to:
//   1 {            9 "encoder_sigma"   17 "pruned"    25 "edges": [
//   2 "format"    10 "fsr_sigma"       18 "start_rpy" 26 edge 0
//   3 "version"   11 "time_scale"      19 },          27 edge 1
//   4 "metadata"  12 "delta"           20 "nodes": [  28 ]
//   5 "motion"    13 "period"          21 node 0      29 }
//   6 "robot"     14 "sample_period"   22 node 1
//   7 "joint_names" 15 "dwell_bin_width" 23 node 2
//   8 "fsr_names" 16 "executions"      24 ],
MotionGraph small_graph() {
  MotionGraph g(small_metadata());
  const double angles[] = {0.1, 0.2, 0.3}, forces[] = {0.0, 1.5, 0.0}, times[] = {0.0, 0.25, 0.5};
  for (int i = 0; i < 3; ++i) {
    g.add_node({Eigen::VectorXd::Constant(1, angles[i]), Eigen::VectorXd::Constant(1, forces[i]),
                times[i]},
               0.002 * i, 0, Origin::Offline);
  }
  EdgeId e = g.add_edge(0, 1, Origin::Offline);
  g.edge(e).weight = 2;
  g.edge(e).dwell.add(3, 1);
  g.edge(e).dwell.add(5, 1);
  e = g.add_edge(1, 2, Origin::Online);
  g.edge(e).weight = 1;
  g.edge(e).dwell.add(4, 1);
  return g;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void expect_rejected(const std::string& text, int line, const std::string& reason) {
  try {
    graph_from_json(text, "bad.json");
    ADD_FAILURE() << "accepted a file that should fail with: " << reason;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.json");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(GraphFile, HasTheDocumentedLayout) {
  const std::string text = graph_to_json(small_graph());
  EXPECT_EQ(text.substr(0, 48), "{\n  \"format\": \"sensegraph-graph\",\n  \"version\": 5");
  EXPECT_NE(
      text.find("\n    {\"id\":1,\"time\":0.25,\"angles\":[0.2],\"forces\":[1.5],"
                "\"created_at\":0.002,\"execution\":0,\"origin\":\"offline\",\"visits\":0},\n"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("\n    {\"from\":0,\"to\":1,\"weight\":2,\"origin\":\"offline\","
                      "\"dwell\":[[3,1],[5,1]]},\n"),
            std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 29);
}

MotionGraph recorded_graph() {
  GraphMetadata m = small_metadata();
  m.joint_names = {"hip", "knee"};
  m.fsr_names = {"toe", "heel", "palm"};
  m.encoder_sigma = Eigen::Vector2d(0.004, 0.006);
  m.fsr_sigma = Eigen::Vector3d(0.1, 0.2, 0.3);
  m.sample_period = 0.1 + 0.2;  // 0.30000000000000004: must come back bit for bit
  m.dwell_bin_width = 0.002;
  MotionGraph g(m);
  GraphRecorder rec(g);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int run = 0; run < 3; ++run) {
    SensoryState s{Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero(), 0.0};
    rec.begin_execution(s, 0.0);
    for (int k = 1; k < 400; ++k) {
      s.angles += 0.01 * Eigen::Vector2d(n(rng), n(rng));
      s.forces = Eigen::Vector3d(std::fabs(n(rng)), 0.0, 1.0 / 3.0 * k);
      s.time = 0.002 * k;
      // Half the runs know their servo targets (Node::commanded), half do not.
      const Eigen::Vector2d commanded = s.angles + Eigen::Vector2d(0.03, -0.02);
      rec.observe(s, s.time, run % 2 == 0 ? Eigen::VectorXd(commanded) : Eigen::VectorXd());
    }
  }
  return g;
}

void expect_same_graph(const MotionGraph& a, const MotionGraph& b) {
  ASSERT_EQ(a.node_count(), b.node_count());
  ASSERT_EQ(a.edge_count(), b.edge_count());
  for (NodeId i = 0; i < a.node_count(); ++i) {
    EXPECT_EQ(a.node(i).centre, b.node(i).centre);
    EXPECT_EQ(a.node(i).angles, b.node(i).angles);
    EXPECT_EQ(a.node(i).forces, b.node(i).forces);
    EXPECT_EQ(a.node(i).commanded, b.node(i).commanded);
    EXPECT_EQ(a.node(i).time, b.node(i).time);
    EXPECT_EQ(a.node(i).visits, b.node(i).visits);
    EXPECT_EQ(a.node(i).origin, b.node(i).origin);
  }
  for (EdgeId e = 0; e < a.edge_count(); ++e) {
    EXPECT_EQ(a.edge(e).from, b.edge(e).from);
    EXPECT_EQ(a.edge(e).to, b.edge(e).to);
    EXPECT_EQ(a.edge(e).weight, b.edge(e).weight);
    EXPECT_EQ(a.edge(e).dwell, b.edge(e).dwell);
    EXPECT_EQ(a.edge(e).origin, b.edge(e).origin);
    EXPECT_EQ(a.edge(e).shape, b.edge(e).shape);
  }
  EXPECT_EQ(a.metadata().joint_names, b.metadata().joint_names);
  EXPECT_EQ(a.metadata().encoder_sigma, b.metadata().encoder_sigma);
  EXPECT_EQ(a.metadata().sample_period, b.metadata().sample_period);
  EXPECT_EQ(a.metadata().executions, b.metadata().executions);
  EXPECT_EQ(a.metadata().pruned, b.metadata().pruned);
}

TEST(GraphFile, SaveLoadSaveGivesIdenticalBytes) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("sg_graph_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const MotionGraph original = recorded_graph();
  ASSERT_GT(original.node_count(), 20u);
  for (const MotionGraph* g : {&original}) {
    const MotionGraph pruned = prune(*g);
    for (NodeId i = 0; i < g->node_count(); ++i)
      EXPECT_EQ(pruned.node(i).commanded, g->node(i).commanded);  // pruning keeps the nodes
    for (const MotionGraph* graph : {g, &pruned}) {
      const std::string path = (dir / "graph.json").string();
      save_graph(*graph, path);
      const MotionGraph loaded = load_graph(path);
      expect_same_graph(*graph, loaded);
      const std::string first = graph_to_json(*graph);
      save_graph(loaded, path);
      std::ifstream in(path, std::ios::binary);
      const std::string second((std::istreambuf_iterator<char>(in)), {});
      EXPECT_EQ(first, second);
    }
  }
  // The atomic save leaves nothing but the file itself behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

TEST(GraphFile, KeepsTheCommandedTargetsOfVersion2AndStillReadsVersion1) {
  MotionGraph g = small_graph();
  g.node(1).commanded = Eigen::VectorXd::Constant(1, 0.25);
  const std::string text = graph_to_json(g);
  // Only the node that has them carries them, right after its angles.
  EXPECT_NE(text.find("{\"id\":1,\"time\":0.25,\"angles\":[0.2],\"commanded\":[0.25],"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("\"commanded\"", text.find("{\"id\":2")), std::string::npos);
  const MotionGraph loaded = graph_from_json(text, "g.json");
  EXPECT_EQ(loaded.node(1).commanded, g.node(1).commanded);
  EXPECT_EQ(loaded.node(0).commanded.size(), 0);
  EXPECT_EQ(loaded.commanded_or_sensed(1)[0], 0.25);
  EXPECT_EQ(loaded.commanded_or_sensed(0)[0], 0.1);  // falls back to the encoder angles

  // A version 1 file (before the field existed) reads, its nodes without commanded targets;
  // the field itself is unknown to version 1.
  const std::string v1 = replaced(graph_to_json(small_graph()), "\"version\": 5", "\"version\": 1");
  const MotionGraph old = graph_from_json(v1, "old.json");
  EXPECT_EQ(old.node_count(), 3u);
  for (const Node& n : old.nodes()) EXPECT_EQ(n.commanded.size(), 0);
  expect_rejected(replaced(text, "\"version\": 5", "\"version\": 1"), 22, "commanded");
  // One target per joint, like the angles.
  expect_rejected(replaced(text, "\"commanded\":[0.25]", "\"commanded\":[0.25,0.3]"), 22,
                  "the graph has 1 joints");
}

TEST(GraphFile, KeepsTheEdgeShapesOfVersion3AndStillReadsVersion2) {
  MotionGraph g = small_graph();
  Eigen::MatrixXd offsets(1, EdgeShape::kSegments - 1);
  offsets << 0.01, 0.02, 0.03, 0.04, 0.03, 0.02, 0.01;
  g.edge(0).shape.set(offsets, 2);
  const std::string text = graph_to_json(g);
  // Only the edge that has one carries it, after its dwell; still one edge per line.
  EXPECT_NE(text.find("\"dwell\":[[3,1],[5,1]],\"shape\":{\"count\":2,\"offsets\":[[0.01],[0.02],"
                      "[0.03],[0.04],[0.03],[0.02],[0.01]]}},\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("\"shape\"", text.find("{\"from\":1")), std::string::npos);
  const MotionGraph loaded = graph_from_json(text, "g.json");
  EXPECT_EQ(loaded.edge(0).shape, g.edge(0).shape);
  EXPECT_TRUE(loaded.edge(1).shape.empty());
  // Pruning keeps the shapes of the edges it keeps (a recorded graph: half its runs knew
  // their targets).
  const MotionGraph recorded = recorded_graph();
  const MotionGraph pruned = prune(recorded);
  int shaped = 0;
  for (const Edge& e : pruned.edges()) {
    EXPECT_EQ(e.shape, recorded.edge(*recorded.find_edge(e.from, e.to)).shape);
    shaped += e.shape.empty() ? 0 : 1;
  }
  EXPECT_GT(shaped, 0);

  // A version 2 file reads, its edges straight; the field is unknown to version 2.
  const MotionGraph v2 = graph_from_json(
      replaced(graph_to_json(small_graph()), "\"version\": 5", "\"version\": 2"), "v2.json");
  for (const Edge& e : v2.edges()) EXPECT_TRUE(e.shape.empty());
  expect_rejected(replaced(text, "\"version\": 5", "\"version\": 2"), 26, "shape");
  // Bad shapes, at the edge's line.
  expect_rejected(replaced(text, "[0.04]", "[0.04,1]"), 26, "the graph has 1 joints");
  expect_rejected(replaced(text, "[0.04],", ""), 26, "interior offsets");
  expect_rejected(replaced(text, "\"count\":2", "\"count\":3"), 26,
                  "the shape averages 3 traversals but the weight is 2");
  expect_rejected(replaced(text, "\"count\":2", "\"count\":0"), 26, "count");
  expect_rejected(replaced(text, "\"count\":2,", ""), 26, "count");
  expect_rejected(replaced(text, "[0.01],[0.02]", "[0.01],[\"x\"]"), 26, "number");
}

TEST(GraphFile, AMissingFileIsAnInputErrorOfTheWholeFile) {
  try {
    load_graph("/nonexistent/graph.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(GraphFile, RejectsMalformedJson) {
  const std::string good = graph_to_json(small_graph());
  expect_rejected("", 1, "empty file");
  // Without the comma after node 0 the parser stops at node 1's '{'.
  expect_rejected(replaced(good, "\"visits\":0},\n    {\"id\":1", "\"visits\":0}\n    {\"id\":1"),
                  22, "malformed JSON");
  expect_rejected(replaced(good, "\"delta\": 2.0", "\"delta\": NaN"), 12, "malformed JSON");
  expect_rejected(replaced(good, "\"delta\": 2.0", "\"delta\": 1e999"), 12, "out of range");
}

TEST(GraphFile, RejectsOtherFormatsAndNewerVersions) {
  const std::string good = graph_to_json(small_graph());
  expect_rejected("[1, 2]", 1, "a graph file must be a JSON object, not an array");
  expect_rejected("{\"motion\": \"crawl\"}", 1,
                  "not a sensegraph graph file: \"format\" is missing");
  expect_rejected(replaced(good, "sensegraph-graph", "sensegraph-motion"), 2,
                  "not a sensegraph graph file: \"format\" is \"sensegraph-motion\", expected "
                  "\"sensegraph-graph\"");
  expect_rejected(replaced(good, "\"version\": 5", "\"version\": 6"), 3,
                  "format version 6 is newer than this sensegraph reads (version 5); update "
                  "sensegraph to read this file");
  expect_rejected(replaced(good, "\"version\": 5", "\"version\": \"5\""), 3, "must be an integer");
  expect_rejected(replaced(good, "\"version\": 5", "\"version\": 0"), 3,
                  "unsupported format version 0 (this sensegraph reads version 5)");
}

TEST(GraphFile, RejectsMissingWrongAndUnknownFields) {
  const std::string good = graph_to_json(small_graph());
  expect_rejected(replaced(good, "    \"delta\": 2.0,\n", ""), 4,
                  "\"delta\" is missing in \"metadata\"");
  expect_rejected(replaced(good, "\"delta\": 2.0", "\"delta\": \"2\""), 12, "must be a number");
  expect_rejected(replaced(good, "\"delta\": 2.0", "\"delta\": -1.0"), 12, "must be > 0");
  expect_rejected(replaced(good, "\"period\": 1.0", "\"period\": -1.0"), 13, "must be >= 0");
  expect_rejected(replaced(good, "\"pruned\": false", "\"pruned\": 0"), 17, "true or false");
  expect_rejected(replaced(good, "\"joint_names\": [\"knee\"]", "\"joint_names\": [\"\"]"), 7,
                  "must not be empty");
  expect_rejected(replaced(good, "\"visits\":0}", "\"visits\":0,\"colour\":3}"), 21,
                  "unknown field \"colour\"");
  expect_rejected(replaced(good, "{\"id\":2,", "{\"id\":5,"), 23, "creation order");
  expect_rejected(replaced(good, "\"origin\":\"online\"", "\"origin\":\"elsewhere\""), 27,
                  "\"offline\" or \"online\"");
}

TEST(GraphFile, RejectsSizesThatDisagreeWithTheMetadata) {
  const std::string good = graph_to_json(small_graph());
  expect_rejected(replaced(good, "\"encoder_sigma\": [0.005]", "\"encoder_sigma\": [0.005,0.005]"),
                  9, "has 2 values but the graph has 1 joints");
  expect_rejected(replaced(good, "\"fsr_sigma\": [0.1]", "\"fsr_sigma\": [0.0]"), 10, "> 0");
  expect_rejected(replaced(good, "\"angles\":[0.2]", "\"angles\":[0.2,0.3]"), 22,
                  "node 1: \"angles\" has 2 values but the graph has 1 joints");
  expect_rejected(replaced(good, "\"forces\":[1.5]", "\"forces\":[]"), 22, "FSRs");
  expect_rejected(replaced(good, "\"time\":0.5", "\"time\":1.0"), 23, "[0, period)");
}

TEST(GraphFile, RejectsBadEdges) {
  const std::string good = graph_to_json(small_graph());
  const std::string edge1 = "{\"from\":1,\"to\":2,";
  expect_rejected(replaced(good, edge1, "{\"from\":1,\"to\":7,"), 27,
                  "refers to node 7, but the graph has 3 nodes");
  expect_rejected(replaced(good, edge1, "{\"from\":1,\"to\":1,"), 27, "self loop on node 1");
  expect_rejected(replaced(good, edge1, "{\"from\":0,\"to\":1,"), 27, "repeats edge 0");
  expect_rejected(replaced(good, "\"weight\":2", "\"weight\":-3"), 26, "must be >= 0");
  expect_rejected(replaced(good, "[[3,1],[5,1]]", "[[3,1],[5,2]]"), 26,
                  "dwell counts add up to 3 but the weight is 2");
  expect_rejected(replaced(good, "[[3,1],[5,1]]", "[[5,1],[3,1]]"), 26, "strictly increasing");
  expect_rejected(replaced(good, "[[3,1],[5,1]]", "[[3,1,0],[5,1]]"), 26,
                  "\"dwell\"[0] must be a [bin, count] pair, has 3 values");
  // A graph marked pruned keeps one out-edge per node and one dwell bin per edge.
  const std::string pruned = replaced(good, "\"pruned\": false", "\"pruned\": true");
  expect_rejected(pruned, 26, "dwell bins in a graph marked pruned");
  expect_rejected(
      replaced(replaced(pruned, "[[3,1],[5,1]]", "[[3,2]]"), edge1, "{\"from\":0,\"to\":2,"), 27,
      "second out-edge of node 0");
}

// Found by fuzz_graph (tests/fuzz/corpus/graph/seed-big-dwell.graph.json): dwell counts that
// are each valid but add up beyond INT64_MAX overflowed a signed sum (undefined behaviour)
// before the weight check could reject them.
TEST(GraphFile, RejectsDwellCountsWhoseSumOverflows) {
  const std::string good = graph_to_json(small_graph());
  expect_rejected(replaced(good, "[[3,1],[5,1]]", "[[3,9223372036854775807],[5,1]]"), 26,
                  "dwell counts add up to more than 9223372036854775807");
  expect_rejected(replaced(replaced(good, "\"weight\":2", "\"weight\":9223372036854775807"),
                           "[[3,1],[5,1]]", "[[3,9223372036854775806],[5,1],[6,1]]"),
                  26, "dwell counts add up to more than 9223372036854775807");
}

// A file cut anywhere (an interrupted copy, a full disk) is malformed at its last line.
TEST(GraphFile, RejectsATruncatedFileAtItsEnd) {
  const std::string good = graph_to_json(small_graph());
  for (const std::size_t cut : {good.size() - 2, good.size() / 2, std::size_t{30}}) {
    const std::string part = good.substr(0, cut);
    expect_rejected(part, 1 + static_cast<int>(std::count(part.begin(), part.end(), '\n')),
                    "malformed JSON: ");
  }
}

TEST(GraphFile, RejectsAWrongTypeInEachKindOfField) {
  const std::string good = graph_to_json(small_graph());
  expect_rejected(replaced(good, "\"motion\": \"crawl\"", "\"motion\": 3"), 5, "must be a string");
  expect_rejected(replaced(good, "\"joint_names\": [\"knee\"]", "\"joint_names\": \"knee\""), 7,
                  "\"joint_names\" must be an array");
  expect_rejected(replaced(good, "\"joint_names\": [\"knee\"]", "\"joint_names\": [7]"), 7,
                  "\"joint_names\"[0] must be a string, not a number (7)");
  expect_rejected(replaced(good, "\"executions\": 0", "\"executions\": 0.5"), 16,
                  "must be an integer");
  expect_rejected(replaced(good, "\"angles\":[0.2]", "\"angles\":{\"knee\":0.2}"), 22,
                  "node 1: \"angles\" must be an array, not an object");
  expect_rejected(replaced(good, "\"angles\":[0.2]", "\"angles\":[\"0.2\"]"), 22,
                  "node 1: \"angles\"[0] must be a number, not a string (\"0.2\")");
  expect_rejected(replaced(good,
                           "{\"id\":2,\"time\":0.5,\"angles\":[0.3],\"forces\":[0.0],"
                           "\"created_at\":0.004,\"execution\":0,\"origin\":\"offline\","
                           "\"visits\":0}",
                           "[2]"),
                  23, "node 2 must be an object");
  expect_rejected(replaced(good, "\"weight\":2", "\"weight\":true"), 26, "must be an integer");
  expect_rejected(replaced(good, "[[3,1],[5,1]]", "{\"3\":1}"), 26, "\"dwell\" must be an array");
}

TEST(GraphFile, RejectsDuplicateJointAndFsrNames) {
  GraphMetadata m = small_metadata();
  m.joint_names = {"hip", "knee"};
  m.encoder_sigma = Eigen::Vector2d(0.005, 0.005);
  const std::string text = graph_to_json(MotionGraph(m));
  expect_rejected(replaced(text, "[\"hip\",\"knee\"]", "[\"knee\",\"knee\"]"), 7,
                  "duplicate name \"knee\" in \"joint_names\"");
  m.fsr_names = {"toe", "heel"};
  m.fsr_sigma = Eigen::Vector2d(0.1, 0.1);
  expect_rejected(
      replaced(graph_to_json(MotionGraph(m)), "[\"toe\",\"heel\"]", "[\"toe\",\"toe\"]"), 8,
      "duplicate name \"toe\" in \"fsr_names\"");
}

TEST(GraphFile, RejectsAnOversizedFileBeforeParsing) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("sg_graph_huge_" + std::to_string(::getpid()) + ".json");
  save_graph(small_graph(), path.string());
  std::filesystem::resize_file(path, (std::uintmax_t{64} << 20) + 1);  // sparse
  try {
    load_graph(path.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason().rfind("file too large (more than 64 MiB", 0), 0u) << e.what();
  }
  std::filesystem::remove(path);
}

// Replaying needs the robot the graph was recorded on: another joint name, another joint
// order or another number of joints or FSRs is refused at the line of the names.
TEST(GraphFile, LoadForRobotNamesTheLineOfTheNamesThatDiffer) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("sg_graph_robot_" + std::to_string(::getpid()) + ".json");
  save_graph(small_graph(), path.string());
  EXPECT_EQ(load_graph_for_robot(path.string(), {"knee"}, {"foot"}).node_count(), 3u);
  const auto expect_refused = [&](const std::vector<std::string>& joints,
                                  const std::vector<std::string>& fsrs, int line,
                                  const std::string& reason) {
    try {
      load_graph_for_robot(path.string(), joints, fsrs);
      ADD_FAILURE() << reason;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.reason(), reason);
    }
  };
  expect_refused({"hip"}, {"foot"}, 7,
                 "graph was recorded on robot 'vision4g': its joint 0 is 'knee', this robot's is "
                 "'hip'");
  expect_refused({"knee", "hip"}, {"foot"}, 7,
                 "graph was recorded on robot 'vision4g' with 1 joints, this robot has 2");
  expect_refused({"knee"}, {}, 8,
                 "graph was recorded on robot 'vision4g' with 1 FSRs, this robot has 0");
  std::filesystem::remove(path);
}

TEST(GraphFile, CheckCompatibleComparesJointsAndFsrsInOrder) {
  const MotionGraph g = small_graph();
  EXPECT_NO_THROW(check_compatible(g, {"knee"}, {"foot"}, "g.json"));
  try {
    check_compatible(g, {"hip", "knee"}, {"foot"}, "g.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.json: graph was recorded on robot 'vision4g' with 1 joints, this robot has 2");
  }
  try {
    check_compatible(g, {"knee"}, {"hand"}, "g.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("its FSR 0 is 'foot', this robot's is 'hand'"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace sg
