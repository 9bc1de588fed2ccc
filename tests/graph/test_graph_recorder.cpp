// Graph construction (Sec. II-A) on hand-made sensor streams.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/graph/graph_recorder.h"

namespace sg {
namespace {

using Kind = Observation::Kind;

// One joint, no FSR. 3 sigma = 1 rad and a 1 s time scale, so normalised coordinates read
// as radians and seconds; Delta = 2; samples every 0.1 s, which is also the dwell bin width.
GraphMetadata one_joint(double time_scale = 1.0) {
  GraphMetadata m;
  m.joint_names = {"knee"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 1.0 / 3.0);
  m.fsr_sigma = Eigen::VectorXd(0);
  m.time_scale = time_scale;
  m.Delta = 2.0;
  m.sample_period = 0.1;
  m.dwell_bin_width = 0.1;
  return m;
}

SensoryState at(double angle, double time) {
  return {Eigen::VectorXd::Constant(1, angle), Eigen::VectorXd(0), time};
}

using Bins = std::map<std::int64_t, std::int64_t>;

TEST(GraphRecorder, BuildsTheGraphWorkedOutByHand) {
  // Sample k at clock 0.1 k, angle a_k, motion time = clock. Distances are max(|da|, |dt|).
  //  k  a    n*  test against n*         outcome
  //  0  0    -   begin: empty graph      n0 = (0, 0)
  //  1  1    n0  1 <= 2                  stay
  //  2  2.5  n0  2.5 > 2; nearest n0 2.5 new n1 = (2.5, .2); e0 0->1, dwell .2 -> bin 2
  //  3  3    n1  0.5                     stay
  //  4  5    n1  2.5; n1 2.5, n0 5       new n2 = (5, .4); e1 1->2, dwell .2 -> bin 2
  //  5  2    n2  3; n1 max(.5,.3) = .5   move to n1; e2 2->1, dwell .1 -> bin 1
  //  6  5.5  n1  3; n2 max(.5,.2) = .5   move to n2; e1 again: w 2, dwell .1 -> bin 1
  //  7  0.5  n2  5; n0 .7, n1 2 (both    move to the nearer n0; e3 2->0, dwell .1 -> bin 1
  //              within Delta)
  MotionGraph g(one_joint());
  GraphRecorder rec(g, {IndexKind::LinearScan});
  const double angles[] = {0, 1, 2.5, 3, 5, 2, 5.5, 0.5};
  const Kind expected[] = {Kind::Created, Kind::Stayed, Kind::Created, Kind::Stayed,
                           Kind::Created, Kind::Moved,  Kind::Moved,   Kind::Moved};
  const NodeId expected_node[] = {0, 0, 1, 1, 2, 1, 2, 0};
  for (int k = 0; k < 8; ++k) {
    const double t = 0.1 * k;
    const Observation o =
        k == 0 ? rec.begin_execution(at(angles[k], t), t) : rec.observe(at(angles[k], t), t);
    EXPECT_EQ(o.kind, expected[k]) << "sample " << k;
    EXPECT_EQ(o.node, expected_node[k]) << "sample " << k;
  }

  ASSERT_EQ(g.node_count(), 3u);
  EXPECT_DOUBLE_EQ(g.node(1).angles[0], 2.5);
  EXPECT_DOUBLE_EQ(g.node(1).time, 0.2);
  EXPECT_DOUBLE_EQ(g.node(2).created_at, 0.4);
  EXPECT_EQ(g.node(0).visits, 2);  // begin, sample 7
  EXPECT_EQ(g.node(1).visits, 2);  // samples 2 and 5
  EXPECT_EQ(g.node(2).visits, 2);  // samples 4 and 6

  ASSERT_EQ(g.edge_count(), 4u);
  const struct {
    NodeId from, to;
    std::int64_t weight;
    Bins bins;
  } edges[] = {
      {0, 1, 1, {{2, 1}}}, {1, 2, 2, {{1, 1}, {2, 1}}}, {2, 1, 1, {{1, 1}}}, {2, 0, 1, {{1, 1}}}};
  for (EdgeId e = 0; e < 4; ++e) {
    EXPECT_EQ(g.edge(e).from, edges[e].from) << "edge " << e;
    EXPECT_EQ(g.edge(e).to, edges[e].to) << "edge " << e;
    EXPECT_EQ(g.edge(e).weight, edges[e].weight) << "edge " << e;
    EXPECT_EQ(g.edge(e).dwell.bins(), edges[e].bins) << "edge " << e;
  }
  EXPECT_EQ(g.find_edge(1, 2), EdgeId{1});
  EXPECT_FALSE(g.find_edge(1, 0));
  ASSERT_EQ(g.out_edges(2).size(), 2u);
  EXPECT_EQ(g.heaviest_out_edge(2), EdgeId{2});  // 1 vs 1: the earlier edge
  EXPECT_EQ(g.metadata().executions, 1);
}

TEST(GraphRecorder, TakesTheNearestOfSeveralNodesWithinDelta) {
  // Nodes at 0 and 2.5 (time held at 0): 0.9 is within Delta of both and nearer n0; 1.6 is
  // within Delta of both and nearer n1, the later node -- so it is not "the first found".
  MotionGraph g(one_joint());
  GraphRecorder rec(g);
  rec.begin_execution(at(0.0, 0.0), 0.0);
  rec.observe(at(2.5, 0.0), 0.1);  // n1
  rec.observe(at(5.0, 0.0), 0.2);  // n2
  EXPECT_EQ(rec.observe(at(0.9, 0.0), 0.3).node, 0u);
  rec.observe(at(5.0, 0.0), 0.4);  // back to n2
  EXPECT_EQ(rec.observe(at(1.6, 0.0), 0.5).node, 1u);
  EXPECT_EQ(g.node_count(), 3u);
}

TEST(GraphRecorder, TimeSeparatesRepeatedPostures) {
  // With the paper's 50 ms time scale, Delta = 2 spans 100 ms: the same posture 0.3 s later
  // is another node (no perceptual aliasing), 0.05 s later the same one.
  MotionGraph g(one_joint(0.05));
  GraphRecorder rec(g);
  rec.begin_execution(at(0.0, 0.0), 0.0);
  EXPECT_EQ(rec.observe(at(0.0, 0.05), 0.05).kind, Kind::Stayed);
  const Observation later = rec.observe(at(0.0, 0.3), 0.3);
  EXPECT_EQ(later.kind, Kind::Created);
  EXPECT_DOUBLE_EQ(g.node(later.node).centre[1], 0.3 / 0.05);
  // Dwell on n0: from clock 0 to 0.3 = 3 bins of 0.1 s.
  EXPECT_EQ(g.edge(0).dwell.bins(), (Bins{{3, 1}}));
}

TEST(GraphRecorder, LaterExecutionsStartAtTheNearestNodeOrANewOneWithoutAnEdge) {
  MotionGraph g(one_joint());
  GraphRecorder rec(g);
  rec.begin_execution(at(0.0, 0.0), 0.0);
  rec.observe(at(3.0, 0.1), 0.1);  // n1, edge 0->1
  // Second run starts 0.3 rad from n0: n* = n0, no edge from n1.
  const Observation second = rec.begin_execution(at(0.3, 0.0), 10.0);
  EXPECT_EQ(second.kind, Kind::Moved);
  EXPECT_EQ(second.node, 0u);
  EXPECT_FALSE(second.edge);
  EXPECT_EQ(g.edge_count(), 1u);
  // Its first transition reinforces 0->1 with the dwell measured from the run's start.
  const Observation step = rec.observe(at(3.2, 0.2), 10.2);
  EXPECT_EQ(step.edge, EdgeId{0});
  EXPECT_EQ(g.edge(0).weight, 2);
  EXPECT_EQ(g.edge(0).dwell.bins(), (Bins{{1, 1}, {2, 1}}));
  // A third run far from every node: a new node, still no edge.
  const Observation third = rec.begin_execution(at(20.0, 0.0), 20.0);
  EXPECT_EQ(third.kind, Kind::Created);
  EXPECT_EQ(g.node(third.node).execution, 2);
  EXPECT_EQ(g.edge_count(), 1u);
  EXPECT_EQ(g.metadata().executions, 3);
}

TEST(GraphRecorder, ANewNodeKeepsTheTargetsCommandedAtItsSample) {
  MotionGraph g(one_joint());
  GraphRecorder rec(g);
  const auto target = [](double a) { return Eigen::VectorXd::Constant(1, a); };
  rec.begin_execution(at(0.0, 0.0), 0.0, target(0.4));
  rec.observe(at(1.0, 0.1), 0.1, target(1.5));  // stays in n0: n0 keeps its own targets
  rec.observe(at(2.5, 0.2), 0.2, target(2.9));  // makes n1
  rec.observe(at(5.0, 0.4), 0.4);               // makes n2, targets unknown
  ASSERT_EQ(g.node_count(), 3u);
  EXPECT_EQ(g.node(0).commanded, target(0.4));
  EXPECT_EQ(g.node(1).commanded, target(2.9));
  EXPECT_EQ(g.node(2).commanded.size(), 0);
  EXPECT_EQ(g.commanded_or_sensed(2), target(5.0));
  EXPECT_THROW(rec.observe(at(9.0, 0.6), 0.6, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(GraphRecorder, AnEdgeKeepsTheShapeOfTheTargetsHeldWhileItWasTaken) {
  // The angle stays within Delta of n0 for samples 0-8 while the target rises on a tent
  // 0 -> 0.8 -> 0 (peak at sample 4); sample 8's state leaves n0 for a new n1, so the stay in
  // n0 held the targets of samples 0..8 and the edge 0 -> 1 keeps their bend from the straight
  // line between sample 0's and sample 8's targets (both 0): the tent itself.
  MotionGraph g(one_joint(100.0));  // a slow time scale: time stays well inside Delta
  GraphRecorder rec(g);
  const auto target = [](double a) { return Eigen::VectorXd::Constant(1, a); };
  const auto tent = [](int i) { return 0.2 * (4 - std::abs(i - 4)); };
  rec.begin_execution(at(0.0, 0.0), 0.0, target(tent(0)));
  for (int i = 1; i <= 7; ++i) rec.observe(at(0.1 * i, 0.1 * i), 0.1 * i, target(tent(i)));
  EXPECT_EQ(g.node_count(), 1u);
  rec.observe(at(3.0, 0.8), 0.8, target(tent(8)));  // leaves n0
  ASSERT_EQ(g.edge_count(), 1u);
  const EdgeShape& shape = g.edge(0).shape;
  ASSERT_EQ(shape.count(), 1);
  // 9 samples, 8 intervals: knot k/8 is sample k.
  for (int k = 1; k < EdgeShape::kSegments; ++k)
    EXPECT_NEAR(shape.offsets()(0, k - 1), tent(k), 1e-12) << k;

  // The next stay, in n1, has a sample without targets: its edge gets no shape, and the weight
  // still counts (the transition happened).
  rec.observe(at(3.1, 0.9), 0.9);
  rec.observe(at(3.2, 1.0), 1.0, target(0.0));
  rec.observe(at(6.0, 1.1), 1.1, target(0.0));  // leaves n1
  ASSERT_EQ(g.edge_count(), 2u);
  EXPECT_EQ(g.edge(1).weight, 1);
  EXPECT_TRUE(g.edge(1).shape.empty());
}

TEST(GraphRecorder, ObserveBeforeBeginIsAnError) {
  MotionGraph g(one_joint());
  GraphRecorder rec(g);
  EXPECT_THROW(rec.observe(at(0.0, 0.0), 0.0), std::logic_error);
  EXPECT_FALSE(rec.recording());
}

// Random streams: 2 joints + 2 FSRs + periodic time, a random walk with jumps.
MotionGraph record_random(std::uint64_t seed, IndexKind index, std::vector<Observation>* log) {
  GraphMetadata m;
  m.joint_names = {"a", "b"};
  m.fsr_names = {"f", "g"};
  m.encoder_sigma = Eigen::Vector2d(0.01, 0.02);
  m.fsr_sigma = Eigen::Vector2d(0.5, 0.25);
  m.period = 1.0;
  m.sample_period = 0.002;
  m.dwell_bin_width = 0.002;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0.0, 0.02);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  m.Delta = 0.5 + 3.0 * u(rng);
  MotionGraph g(m);
  GraphRecorder rec(g, {index});
  SensoryState s{Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0), 0.0};
  for (int run = 0; run < 3; ++run) {
    log->push_back(rec.begin_execution(s, 10.0 * run));
    for (int k = 1; k < 1500; ++k) {
      for (int j = 0; j < 2; ++j) s.angles[j] += step(rng);
      for (int j = 0; j < 2; ++j) s.forces[j] = u(rng) < 0.9 ? 0.0 : 3.0 * u(rng);
      if (u(rng) < 0.01) s.angles[0] += 0.5;  // a jump now and then
      s.time = 0.002 * k;
      log->push_back(rec.observe(s, 10.0 * run + s.time));
    }
  }
  return g;
}

TEST(GraphRecorder, RandomStreamsNeverMakeSelfLoopsAndKeepTheirInvariants) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    std::vector<Observation> log;
    const MotionGraph g = record_random(seed, IndexKind::KdTree, &log);
    for (const Edge& e : g.edges()) {
      ASSERT_NE(e.from, e.to) << "self loop, seed " << seed;
      ASSERT_EQ(e.weight, e.dwell.total());
    }
    // Every transition is an edge from the previous n* to the new one.
    std::int64_t transitions = 0;
    for (std::size_t i = 1; i < log.size(); ++i) {
      if (log[i].kind == Kind::Stayed || !log[i].edge) continue;
      ++transitions;
      ASSERT_EQ(g.edge(*log[i].edge).from, log[i - 1].node);
      ASSERT_EQ(g.edge(*log[i].edge).to, log[i].node);
    }
    std::int64_t weights = 0;
    for (const Edge& e : g.edges()) weights += e.weight;
    EXPECT_EQ(weights, transitions);
    EXPECT_GT(g.node_count(), 10u);  // the stream did exercise the recorder
  }
}

TEST(GraphRecorder, TreeAndLinearIndexesRecordTheSameGraph) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    std::vector<Observation> a_log, b_log;
    const MotionGraph a = record_random(seed, IndexKind::KdTree, &a_log);
    const MotionGraph b = record_random(seed, IndexKind::LinearScan, &b_log);
    ASSERT_EQ(a.node_count(), b.node_count());
    ASSERT_EQ(a.edge_count(), b.edge_count());
    for (EdgeId e = 0; e < a.edge_count(); ++e) {
      ASSERT_EQ(a.edge(e).from, b.edge(e).from);
      ASSERT_EQ(a.edge(e).to, b.edge(e).to);
      ASSERT_EQ(a.edge(e).dwell, b.edge(e).dwell);
    }
  }
}

}  // namespace
}  // namespace sg
