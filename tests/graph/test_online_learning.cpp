// Online learning without forgetting (core/graph/online_learning.h): what a learning replay's
// trace adds to the graph, the protection rule's choices, and the file's new fields.
#include <gtest/gtest.h>

#include <memory>
#include <tuple>
#include <vector>

#include "core/graph/graph_file.h"
#include "core/graph/graph_player.h"
#include "core/graph/online_learning.h"
#include "core/graph/replay_trace.h"
#include "keyframes/io/input_error.h"
#include "tests/graph/one_joint_chain.h"

namespace sg {
namespace {

using one_joint::chain;
using one_joint::kNone;
using one_joint::metadata;
using one_joint::q;

// A replay's sensor stream with the targets the player sent at each sample: n0, n1, then
// 20 rad (outside Delta of every node), 20.5 (the same hypercube), back to n2.
MotionGraph learn_once(const MotionGraph& played) {
  ReplayTrace trace(played);
  trace.begin({q(0.0), kNone, 0.0}, 0.0, q(0.1));
  trace.observe({q(3.1), kNone, 0.05}, 0.05, q(3.0));
  trace.observe({q(20.0), kNone, 0.06}, 0.06, q(19.0));
  trace.observe({q(20.5), kNone, 0.07}, 0.07, q(19.5));
  trace.observe({q(6.2), kNone, 0.1}, 0.1, q(6.0));
  return learn_from_trace(played, trace.graph());
}

// A graph file's text that graph_from_json refuses, with `reason` in its message.
void rejected(const std::string& bad, const std::string& reason) {
  try {
    graph_from_json(bad, "bad.json");
    ADD_FAILURE() << "accepted: " << reason;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

// `s` with the first `from` replaced by `to` (which must be there).
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(OnlineLearning, AStateOutsideDeltaAddsANodeWithThePlayersCommand) {
  const MotionGraph offline = chain();
  const MotionGraph g = learn_once(offline);
  ASSERT_EQ(g.node_count(), 4u);
  const Node& n = g.node(3);
  EXPECT_EQ(n.origin, Origin::Online);
  EXPECT_DOUBLE_EQ(n.angles[0], 20.0);
  // The command it carries: what the player was sending when it met the state.
  ASSERT_EQ(n.commanded.size(), 1);
  EXPECT_DOUBLE_EQ(n.commanded[0], 19.0);
  EXPECT_EQ(g.metadata().online_episodes, 1);
  EXPECT_FALSE(g.metadata().pruned);
  // The offline edge taken online keeps its recorded weight and dwell; the online traversal
  // is counted apart.
  EXPECT_EQ(g.edge(0).origin, Origin::Offline);
  EXPECT_EQ(g.edge(0).weight, 4);
  EXPECT_EQ(g.edge(0).online_weight, 1);
  EXPECT_EQ(g.edge(0).dwell, offline.edge(0).dwell);
  EXPECT_EQ(g.edge(1).online_weight, 0);  // 1 -> 2 not taken
  // New transitions are Online edges whose weight is their online count.
  const EdgeId in = *g.find_edge(1, 3), out = *g.find_edge(3, 2);
  EXPECT_EQ(g.edge(in).origin, Origin::Online);
  EXPECT_EQ(g.edge(in).weight, 1);
  EXPECT_EQ(g.edge(out).weight, 1);
  EXPECT_EQ(g.edge(out).dwell.mode_bin(), 4);  // entered n3 at 0.06, left at 0.1
  EXPECT_EQ(g.edge(out).online_weight, 0);
  EXPECT_EQ(g.edge_count(), 4u);
}

TEST(OnlineLearning, ARepeatedTransitionAddsWeightAndNoNewNode) {
  const MotionGraph twice = learn_once(learn_once(chain()));
  EXPECT_EQ(twice.node_count(), 4u);  // 20 rad is now within Delta of n3
  EXPECT_EQ(twice.edge_count(), 4u);
  EXPECT_EQ(twice.edge(0).weight, 4);
  EXPECT_EQ(twice.edge(0).online_weight, 2);
  EXPECT_EQ(twice.edge(*twice.find_edge(1, 3)).weight, 2);
  EXPECT_EQ(twice.edge(*twice.find_edge(3, 2)).weight, 2);
  EXPECT_EQ(twice.edge(*twice.find_edge(3, 2)).dwell.total(), 2);
  EXPECT_EQ(twice.node(3).visits, 2);
  EXPECT_EQ(twice.metadata().online_episodes, 2);
}

TEST(OnlineLearning, ATraceOfAnotherGraphIsRefused) {
  MotionGraph small(metadata());
  small.add_node({q(0.0), kNone, 0.0}, 0.0, 0, Origin::Offline);
  EXPECT_THROW(learn_from_trace(chain(), small), std::invalid_argument);
}

// n0 (0 rad, t 0) with two out-edges: to n1 (3 rad) and to n2 (-3 rad), both at t 0.05.
MotionGraph fork(Origin second, std::int64_t second_weight, std::int64_t second_online) {
  MotionGraph g(metadata());
  g.add_node({q(0.0), kNone, 0.0}, 0.0, 0, Origin::Offline);
  g.add_node({q(3.0), kNone, 0.05}, 0.0, 0, Origin::Offline);
  g.add_node({q(-3.0), kNone, 0.05}, 0.0, 0, second);
  const EdgeId a = g.add_edge(0, 1, Origin::Offline);
  g.edge(a).weight = 10;
  g.edge(a).dwell.add(5, 10);
  const EdgeId b = g.add_edge(0, 2, second);
  g.edge(b).weight = second_weight;
  g.edge(b).online_weight = second_online;
  g.edge(b).dwell.add(5, second_weight);
  return g;
}

NodeId played_target(const MotionGraph& g, double cap) {
  PlayerParams p;
  p.online_share_cap = cap;
  GraphPlayer player(g, p);
  player.begin(q(0.0), kNone, 0.0);
  player.step(q(0.0), kNone, 0.0);
  EXPECT_EQ(player.command().kind, CommandKind::Edge);
  return player.command().target.value_or(99);
}

TEST(OnlineLearning, AnOnlineEdgeOutweighsAnOfflineOneOnlyBeyondTheCap) {
  // Online edge 0 -> 2 taken 100 times online; the recorded 0 -> 1 has weight 10.
  const MotionGraph g = fork(Origin::Online, 100, 0);
  const VirtualTimeRule rule(g.metadata());
  EXPECT_DOUBLE_EQ(protected_edge_score(g, g.edge(0), 0.5), 10.0);
  EXPECT_DOUBLE_EQ(protected_edge_score(g, g.edge(1), 0.5), 5.0);  // min(100, 0.5 * 10)
  EXPECT_EQ(protected_later_out_edge(g, 0, 0.0, rule, 0.5), EdgeId{0});
  EXPECT_EQ(played_target(g, 0.5), 1u);
  EXPECT_EQ(played_target(g, 0.0), 1u);
  // Uncapped (the counts simply added), the online experience takes over.
  EXPECT_EQ(played_target(g, 1e9), 2u);
}

TEST(OnlineLearning, OnlineTraversalsOfAnOfflineEdgeMoveTheChoiceByAtMostTheCap) {
  // Both recorded: 0 -> 1 weight 10, 0 -> 2 weight 8 but taken 100 times online.
  const MotionGraph g = fork(Origin::Offline, 8, 100);
  EXPECT_DOUBLE_EQ(protected_edge_score(g, g.edge(1), 0.5), 17.0);  // 8 + min(100, 9)
  EXPECT_EQ(played_target(g, 0.5), 2u);
  EXPECT_EQ(played_target(g, 0.0), 1u);  // cap 0: the recording alone decides
  EXPECT_EQ(played_target(g, 0.1), 1u);  // 8 + 1.8 < 10
}

TEST(OnlineLearning, InsideAnOfflineHypercubeTheOfflineNodeDecides) {
  // Offline n0 (0 rad) -> n2 (3 rad); online n1 (-2.5 rad) -> n3 (-5 rad).
  MotionGraph g(metadata());
  g.add_node({q(0.0), kNone, 0.0}, 0.0, 0, Origin::Offline);
  g.add_node({q(-2.5), kNone, 0.0}, 0.0, 0, Origin::Online);
  g.add_node({q(3.0), kNone, 0.05}, 0.0, 0, Origin::Offline);
  g.add_node({q(-5.0), kNone, 0.05}, 0.0, 0, Origin::Online);
  for (const auto& [from, to, origin] :
       {std::tuple{0, 2, Origin::Offline}, std::tuple{1, 3, Origin::Online}}) {
    const EdgeId e = g.add_edge(static_cast<NodeId>(from), static_cast<NodeId>(to), origin);
    g.edge(e).weight = 4;
    g.edge(e).dwell.add(5, 4);
  }
  const auto target_from = [&](double angle) {
    GraphPlayer player(g);
    player.begin(q(angle), kNone, 0.0);
    player.step(q(angle), kNone, 0.0);
    EXPECT_EQ(player.command().kind, CommandKind::Edge);
    return player.command().target.value_or(99);
  };
  // -1.3 rad: nearer the online n1 (1.2) than n0 (1.3), but inside n0's hypercube.
  EXPECT_EQ(target_from(-1.3), 2u);
  // -2.4 rad: outside every offline hypercube, inside n1's: the learnt edge.
  EXPECT_EQ(target_from(-2.4), 3u);
}

TEST(OnlineLearning, TheLearntGraphRoundTripsThroughItsFile) {
  const MotionGraph g = learn_once(chain());
  const std::string text = graph_to_json(g);
  EXPECT_NE(text.find("\"online_episodes\": 1"), std::string::npos) << text;
  EXPECT_NE(text.find("\"weight\":4,\"online_weight\":1,\"origin\":\"offline\""), std::string::npos)
      << text;
  const MotionGraph loaded = graph_from_json(text, "learnt.json");
  EXPECT_EQ(graph_to_json(loaded), text);
  EXPECT_EQ(loaded.metadata().online_episodes, 1);
  EXPECT_EQ(loaded.edge(0).online_weight, 1);
  ASSERT_EQ(loaded.node(3).commanded.size(), 1);
  EXPECT_DOUBLE_EQ(loaded.node(3).commanded[0], 19.0);
  // A graph never learnt on has neither field.
  const std::string plain = graph_to_json(chain());
  EXPECT_EQ(plain.find("online_"), std::string::npos);

  // Version 3 files did not have the fields.
  rejected(replaced(text, "\"version\": 5", "\"version\": 3"), "online_episodes");
  rejected(replaced(replaced(replaced(text, "\"version\": 5", "\"version\": 3"),
                             "    \"online_episodes\": 1,\n", ""),
                    "    \"online_rule\": \"count\",\n", ""),
           "online_weight");
  rejected(replaced(text, "\"online_weight\":1", "\"online_weight\":-1"), "online_weight");
  rejected(replaced(text, "\"online_episodes\": 1", "\"online_episodes\": -2"), "online_episodes");
  // An online edge's weight is all online: a separate online count there is refused.
  const std::string online_edge = "{\"from\":1,\"to\":3,\"weight\":1,";
  rejected(replaced(text, online_edge, online_edge + "\"online_weight\":2,"), "online edge");
}

// A learnt graph's file as if learnt with the progress rule.
std::string replaced_rule(std::string text) {
  const std::string from = "\"online_rule\": \"count\"";
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  return text.replace(at, from.size(), "\"online_rule\": \"progress\"");
}

// The stream of learn_once(), kept apart: the trace and its transitions (n0 -> n1 at 0.05 s,
// n1 -> the new n3 at 0.06, n3 -> n2 at 0.1).
struct Stream {
  std::unique_ptr<ReplayTrace> trace;
  std::vector<TraceTransition> transitions() const { return trace->transitions(); }
};

Stream stream_once(const MotionGraph& played) {
  Stream s{std::make_unique<ReplayTrace>(played)};
  s.trace->begin({q(0.0), kNone, 0.0}, 0.0, q(0.1));
  s.trace->observe({q(3.1), kNone, 0.05}, 0.05, q(3.0));
  s.trace->observe({q(20.0), kNone, 0.06}, 0.06, q(19.0));
  s.trace->observe({q(20.5), kNone, 0.07}, 0.07, q(19.5));
  s.trace->observe({q(6.2), kNone, 0.1}, 0.1, q(6.0));
  return s;
}

MotionGraph learn_with_progress(const MotionGraph& played, std::vector<double> progress) {
  const Stream s = stream_once(played);
  return learn_from_trace(played, s.trace->graph(), TraceProgress{s.transitions(), progress});
}

TEST(OnlineLearning, TheTraceKeepsEveryTransitionWithItsClockAndDwell) {
  const Stream s = stream_once(chain());
  const std::vector<TraceTransition> t = s.transitions();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].edge, 0u);  // the offline n0 -> n1
  EXPECT_DOUBLE_EQ(t[0].clock, 0.05);
  EXPECT_DOUBLE_EQ(t[0].dwell, 0.05);
  EXPECT_EQ(t[1].edge, *s.trace->graph().find_edge(1, 3));
  EXPECT_DOUBLE_EQ(t[1].dwell, 0.01);
  EXPECT_EQ(t[2].edge, *s.trace->graph().find_edge(3, 2));
  EXPECT_DOUBLE_EQ(t[2].clock, 0.1);
  EXPECT_NEAR(t[2].dwell, 0.04, 1e-12);  // the stay in n3 (20.5 rad was inside it)
}

TEST(OnlineLearning, ProgressRuleGoingBackwardAddsNothing) {
  const MotionGraph offline = chain();
  const MotionGraph g = learn_with_progress(offline, {-0.02, -0.01, 0.0});
  // No transition with progress above 0 m: the offline graph, one episode more.
  EXPECT_EQ(g.node_count(), 3u);
  EXPECT_EQ(g.edge_count(), 2u);
  EXPECT_EQ(g.edge(0).weight, 4);
  EXPECT_EQ(g.edge(0).online_weight, 0);
  EXPECT_EQ(g.edge(1).online_weight, 0);
  EXPECT_EQ(g.metadata().online_episodes, 1);
  EXPECT_EQ(g.metadata().online_rule, LearnRule::Progress);
}

TEST(OnlineLearning, ProgressRuleGoingForwardAddsWeight) {
  const MotionGraph offline = chain();
  // Forward everywhere: what the count rule learns.
  const MotionGraph all = learn_with_progress(offline, {0.1, 0.1, 0.1});
  EXPECT_EQ(graph_to_json(all), replaced_rule(graph_to_json(learn_once(offline))));
  // Forward on n0 -> n1 only: that edge gains an online count, and the excursion to 20 rad,
  // met while going backward, is not learnt (nor is n3, which no credited transition touches).
  const MotionGraph first = learn_with_progress(offline, {0.03, -0.01, -0.01});
  EXPECT_EQ(first.node_count(), 3u);
  EXPECT_EQ(first.edge_count(), 2u);
  EXPECT_EQ(first.edge(0).online_weight, 1);
  // Backward into n3, forward out of it: n3 and n3 -> n2 are learnt, n1 -> n3 is not.
  const MotionGraph out = learn_with_progress(offline, {-0.01, -0.01, 0.02});
  ASSERT_EQ(out.node_count(), 4u);
  EXPECT_DOUBLE_EQ(out.node(3).angles[0], 20.0);
  EXPECT_DOUBLE_EQ(out.node(3).commanded[0], 19.0);
  EXPECT_EQ(out.edge(0).online_weight, 0);
  EXPECT_FALSE(out.find_edge(1, 3));
  const EdgeId e = *out.find_edge(3, 2);
  EXPECT_EQ(out.edge(e).origin, Origin::Online);
  EXPECT_EQ(out.edge(e).weight, 1);
  EXPECT_EQ(out.edge(e).dwell.mode_bin(), 4);  // its credited traversal's dwell, 0.04 s
  // A second forward episode adds to what the first learnt.
  const Stream s = stream_once(out);
  const MotionGraph twice =
      learn_from_trace(out, s.trace->graph(), TraceProgress{s.transitions(), {0.1, 0.1, 0.1}});
  EXPECT_EQ(twice.node_count(), 4u);
  EXPECT_EQ(twice.edge(*twice.find_edge(3, 2)).weight, 2);
  EXPECT_EQ(twice.edge(*twice.find_edge(1, 3)).weight, 1);
  EXPECT_EQ(twice.edge(0).online_weight, 1);
}

TEST(OnlineLearning, ProgressRuleRefusesMismatchedProgressAndMixedRules) {
  const MotionGraph offline = chain();
  const Stream s = stream_once(offline);
  EXPECT_THROW(learn_from_trace(offline, s.trace->graph(), TraceProgress{s.transitions(), {0.1}}),
               std::invalid_argument);
  std::vector<TraceTransition> bad = s.transitions();
  bad[0].edge = 99;
  EXPECT_THROW(learn_from_trace(offline, s.trace->graph(), TraceProgress{bad, {0.1, 0.1, 0.1}}),
               std::invalid_argument);
  // Counts of two rules in one graph could not be told apart.
  const MotionGraph counted = learn_once(offline);
  const Stream again = stream_once(counted);
  EXPECT_THROW(learn_from_trace(counted, again.trace->graph(),
                                TraceProgress{again.transitions(), {0.1, 0.1, 0.1}}),
               std::invalid_argument);
  const MotionGraph progressed = learn_with_progress(offline, {0.1, 0.1, 0.1});
  EXPECT_THROW(learn_once(progressed), std::invalid_argument);
}

TEST(OnlineLearning, TheFileRecordsTheRule) {
  const MotionGraph g = learn_with_progress(chain(), {-0.01, -0.01, 0.02});
  const std::string text = graph_to_json(g);
  EXPECT_NE(text.find("\"online_rule\": \"progress\""), std::string::npos) << text;
  const MotionGraph loaded = graph_from_json(text, "learnt.json");
  EXPECT_EQ(loaded.metadata().online_rule, LearnRule::Progress);
  EXPECT_EQ(graph_to_json(loaded), text);
  rejected(replaced(text, "\"progress\"", "\"reward\""), "must be \"count\" or \"progress\"");
  rejected(replaced(text, "    \"online_rule\": \"progress\",\n", ""), "online_rule");
  rejected(replaced(text, "\"online_episodes\": 1", "\"online_episodes\": 0"),
           "\"online_rule\" needs \"online_episodes\" above 0");
  // A version 4 file learnt on was learnt by counting; the field is unknown to it.
  const std::string counted = graph_to_json(learn_once(chain()));
  const MotionGraph v4 =
      graph_from_json(replaced(replaced(counted, "\"version\": 5", "\"version\": 4"),
                               "    \"online_rule\": \"count\",\n", ""),
                      "v4.json");
  EXPECT_EQ(v4.metadata().online_episodes, 1);
  EXPECT_EQ(v4.metadata().online_rule, LearnRule::Count);
  rejected(replaced(text, "\"version\": 5", "\"version\": 4"), "online_rule");
}

}  // namespace
}  // namespace sg
