// Disturbances (issue 16, item 2): a push on the torso, a bar across the path, and what the
// DisturbanceObserver measures after them (recovery time, tip-over, peaks).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/experiment/disturbance_observer.h"
#include "core/experiment/disturbance_study.h"
#include "core/experiment/graph_runs.h"
#include "core/experiment/keyframe_source.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/run_loop.h"
#include "core/sim/simulation.h"
#include "keyframes/io/input_error.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

Eigen::Vector3d momentum(const Simulation& sim) {
  return sim.total_mass() * sim.center_of_mass_velocity();
}

// Newton: F for 0.1 s changes the robot's momentum by F * 0.1 s. On 1 % friction the ground
// can take back at most mu m g * 0.1 s of it (the servos' forces are internal).
TEST(Push, ChangesTheMomentumByTheImpulse) {
  const Motion& crawl = test::crawl_motion();
  for (const char* spec : {"friction=0.01,push=20@0.2", "friction=0.01,push=30@0.2:left",
                           "friction=0.01,push=30@0.2:right"}) {
    const Condition c = Condition::parse(spec);
    Simulation sim(test::humanoid(), c, SimConfig{}, start_posture(crawl), start_rpy(crawl));
    sim.settle(0.5);
    sim.start_motion_clock();
    while (sim.motion_time() < 0.2 - 1e-9) sim.step();
    const Eigen::Vector3d before = momentum(sim);
    int pushed_steps = 0;
    while (sim.motion_time() < 0.3 - 1e-9) {
      sim.step();
      if (sim.push_force().norm() > 0) ++pushed_steps;
    }
    sim.step();
    EXPECT_EQ(sim.push_force().norm(), 0) << spec;  // over after 100 ms
    EXPECT_EQ(pushed_steps, 100) << spec;
    const Eigen::Vector3d change = momentum(sim) - before;
    const double impulse = c.push->force_n * Condition::kPushSeconds;
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    if (c.push->direction == Condition::PushDirection::Back) expected.x() = -impulse;
    if (c.push->direction == Condition::PushDirection::Left) expected.y() = impulse;
    if (c.push->direction == Condition::PushDirection::Right) expected.y() = -impulse;
    const double friction_bound = 0.01 * sim.total_mass() * 9.81 * Condition::kPushSeconds;
    EXPECT_NEAR(change.x(), expected.x(), 0.02 * impulse + friction_bound) << spec;
    EXPECT_NEAR(change.y(), expected.y(), 0.02 * impulse + friction_bound) << spec;
  }
}

// Before the motion clock starts (while settling) nothing pushes.
TEST(Push, WaitsForTheMotionClock) {
  const Motion& crawl = test::crawl_motion();
  Simulation sim(test::humanoid(), Condition::parse("push=50@0"), SimConfig{}, start_posture(crawl),
                 start_rpy(crawl));
  EXPECT_LT(sim.motion_time(), 0);
  for (int i = 0; i < 50; ++i) {
    sim.step();
    EXPECT_EQ(sim.push_force().norm(), 0);
  }
  sim.start_motion_clock();
  sim.step();
  EXPECT_EQ(sim.push_force(), Eigen::Vector3d(-50, 0, 0));
}

struct ComWatch : RunObserver {
  double max_x = -INFINITY;
  bool touched = false;
  bool after_step(const Simulation& sim, long) override {
    max_x = std::max(max_x, sim.center_of_mass().x());
    touched = touched || sim.touching_obstacle();
    return true;
  }
};

// The crawl (about 10 cm/s) passes 30 cm in 8 s on open ground; a 20 cm bar there stops it.
TEST(Obstacle, ATallBarStopsTheCrawl) {
  const Motion& crawl = test::crawl_motion();
  double start_x = 0;
  for (const char* spec : {"flat", "obstacle=0.2@0.3"}) {
    KeyFrameSource source(crawl, SimConfig{}.dt);
    ComWatch watch;
    RunObserver* observers[] = {&watch};
    const RunSetup setup{test::humanoid(),
                         Condition::parse(spec),
                         SimConfig{},
                         start_posture(crawl),
                         start_rpy(crawl),
                         kSettleTime,
                         steps_in(8.0, SimConfig{}),
                         {}};
    // The start COM: the same placement with and without the bar.
    Simulation probe(test::humanoid(), Condition::parse(spec), SimConfig{}, start_posture(crawl),
                     start_rpy(crawl));
    start_x = probe.start_center_of_mass().x();
    ASSERT_TRUE(run_simulation(setup, source, observers).ok) << spec;
    if (std::string(spec) == "flat") {
      EXPECT_GT(watch.max_x, start_x + 0.3) << "the crawl itself passes the bar's place";
      EXPECT_FALSE(watch.touched);
    } else {
      EXPECT_LT(watch.max_x, start_x + 0.3) << "the COM stays behind the bar";
      EXPECT_TRUE(watch.touched);
    }
  }
}

TEST(Obstacle, OverlappingTheStartPostureIsRefused) {
  const Motion& crawl = test::crawl_motion();
  EXPECT_THROW(Simulation(test::humanoid(), Condition::parse("obstacle=0.1@0"), SimConfig{},
                          start_posture(crawl), start_rpy(crawl)),
               std::invalid_argument);
}

// Hand-made distance streams (Delta 2, hold 1.5 s, event at 10 s, a sample every 0.1 s).
TEST(RecoveryClock, NeedsOneHoldPeriodWithinDelta) {
  RecoveryClock clock(10.0, 2.0, 1.5);
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    double d = 1.0;
    if (t < 10)
      d = 5;  // before the event: not counted
    else if (t < 11.0 - 1e-9)
      d = 4;  // knocked out
    else if (t < 11.55)
      d = 1;  // back, for too short a time
    else if (t < 11.65)
      d = 3;          // out once more
    clock.add(t, d);  // from 11.7 on: in for good
  }
  EXPECT_TRUE(clock.recovered());
  EXPECT_NEAR(clock.recovery_time(), 1.7, 1e-9);
  EXPECT_DOUBLE_EQ(clock.max_distance(), 4);
  EXPECT_DOUBLE_EQ(clock.known_fraction_before(), 0);  // the samples before 10 s were at 5

  // A majority within Delta is enough: the one sample out at 11.6 s no longer resets it.
  RecoveryClock majority(10.0, 2.0, 1.5, 0.5);
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    majority.add(t, t < 11.0 - 1e-9 ? 4.0 : (t > 11.55 && t < 11.65 ? 3.0 : 1.0));
  }
  EXPECT_NEAR(majority.recovery_time(), 1.0, 1e-9);
  EXPECT_NEAR(majority.known_fraction_before(), 0, 1e-12);

  RecoveryClock short_run(10.0, 2.0, 1.5);
  for (int i = 100; i <= 120; ++i) short_run.add(0.1 * i, i < 110 ? 3.0 : 1.0);  // in 1.0 s only
  EXPECT_FALSE(short_run.recovered());
  EXPECT_EQ(short_run.recovery_time(), -1);

  RecoveryClock never_left(10.0, 2.0, 1.5);
  for (int i = 100; i <= 120; ++i) never_left.add(0.1 * i, 0.5);
  EXPECT_TRUE(never_left.recovered());
  EXPECT_DOUBLE_EQ(never_left.recovery_time(), 0);
}

// A hand-made graph: a cycle 0 -> 1 -> 2 -> 0 and a branch 0 -> 3 taken less often. The ruler
// measures against the cycle only, and without the time coordinate.
TEST(RecoveryRuler, MeasuresToTheMainCycleWithoutTime) {
  GraphMetadata m;
  m.joint_names = {"j"};
  m.fsr_names = {"f"};
  m.encoder_sigma = Eigen::VectorXd::Constant(1, 0.01);  // 3 sigma = 0.03 rad per unit
  m.fsr_sigma = Eigen::VectorXd::Constant(1, 0.1);       // 3 sigma = 0.3 N per unit
  m.period = 1.0;
  MotionGraph g(m);
  const auto state = [](double a, double f, double t) {
    return SensoryState{Eigen::VectorXd::Constant(1, a), Eigen::VectorXd::Constant(1, f), t};
  };
  g.add_node(state(0.0, 0, 0.0), 0, 0, Origin::Offline);
  g.add_node(state(0.3, 0, 0.3), 0, 0, Origin::Offline);
  g.add_node(state(0.6, 3, 0.6), 0, 0, Origin::Offline);
  g.add_node(state(3.0, 0, 0.5), 0, 0, Origin::Offline);
  g.edge(g.add_edge(0, 1, Origin::Offline)).weight = 5;
  g.edge(g.add_edge(1, 2, Origin::Offline)).weight = 5;
  g.edge(g.add_edge(2, 0, Origin::Offline)).weight = 5;
  g.edge(g.add_edge(0, 3, Origin::Offline)).weight = 1;
  const RecoveryRuler ruler(g);
  EXPECT_EQ(ruler.cycle(), (std::vector<NodeId>{0, 1, 2}));
  EXPECT_NEAR(ruler.distance(state(0.3, 0, 0.9)), 0, 1e-12);  // node 1, whatever the time
  EXPECT_NEAR(ruler.distance(state(0.33, 0.3, 0)), 1, 1e-9);  // one unit off on both
  EXPECT_NEAR(ruler.distance(state(3.0, 0, 0.5)), 80, 1e-9);  // node 3 is off the cycle
  EXPECT_DOUBLE_EQ(ruler.Delta(), 2.0);
  EXPECT_DOUBLE_EQ(ruler.period(), 1.0);
}

// A short open-loop crawl pushed from the left at 1 s, measured against a small graph: the
// event is the push's end, the peaks are physical, and the result survives JSON bit for bit.
TEST(DisturbanceObserver, MeasuresAPushedCrawlAndRoundTrips) {
  const Motion& crawl = test::crawl_motion();
  RecordOptions record;
  record.executions = 3;
  const RecordResult rec = record_graph(test::humanoid(), crawl, Condition{}, SimConfig{}, record);
  ASSERT_TRUE(rec.ok);
  RunOptions options;
  options.duration = 3.0;
  options.recovery_ruler = rec.graph.get();
  SimConfig config;
  config.seed = 7;
  const RunResult r =
      run_open_loop(test::humanoid(), crawl, Condition::parse("push=40@1:left"), config, options);
  ASSERT_TRUE(r.ok) << r.error;
  const DisturbanceStats& d = r.disturbance;
  ASSERT_TRUE(d.present);
  EXPECT_NEAR(d.event_time_s, 1.1, 1e-9);
  EXPECT_TRUE(d.recovery_measured);
  EXPECT_GT(d.max_distance, 0);
  EXPECT_GT(d.peak_fsr_force_n, 0);
  EXPECT_GT(d.peak_fsr_force_before_n, 0);
  double stall = 0;
  for (const RobotJoint& j : test::humanoid().joints) stall = std::max(stall, j.servo.max_torque);
  EXPECT_GT(d.peak_joint_torque_nm, 0);
  EXPECT_LE(d.peak_joint_torque_nm, stall);

  const nlohmann::json j = r.to_json();
  const RunResult back = RunResult::from_json(j);
  EXPECT_EQ(back.to_json().dump(), j.dump());
  const DisturbanceStats& b = back.disturbance;
  EXPECT_TRUE(b.present);
  EXPECT_EQ(b.event_time_s, d.event_time_s);
  EXPECT_EQ(b.recovered, d.recovered);
  EXPECT_EQ(b.recovery_time_s, d.recovery_time_s);
  EXPECT_EQ(b.max_distance, d.max_distance);
  EXPECT_TRUE(d.known_fraction_before >= 0 && d.known_fraction_before <= 1);
  EXPECT_EQ(b.known_fraction_before, d.known_fraction_before);
  EXPECT_EQ(b.tipped_over, d.tipped_over);
  EXPECT_EQ(b.peak_fsr_force_n, d.peak_fsr_force_n);
  EXPECT_EQ(b.peak_joint_torque_nm, d.peak_joint_torque_nm);
  EXPECT_EQ(b.peak_fsr_force_before_n, d.peak_fsr_force_before_n);
  EXPECT_EQ(b.peak_joint_torque_before_nm, d.peak_joint_torque_before_nm);

  // Without a disturbance there is nothing to measure, and nothing in the JSON.
  const RunResult plain = run_open_loop(test::humanoid(), crawl, Condition{}, config, options);
  EXPECT_FALSE(plain.disturbance.present);
  EXPECT_FALSE(plain.to_json().contains("disturbance"));
}

// The study's cases are canonical condition specs, and its summary counts what it should on
// hand-made results.
TEST(DisturbanceStudy, CasesAndSummary) {
  DisturbanceStudySpec spec;
  spec.push_forces = {0, 10};
  spec.push_directions = {"back", "left"};
  spec.obstacle_heights = {0.02};
  spec.base_condition = "slope=10";
  const std::vector<DisturbanceCase> cases = disturbance_cases(spec);
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0].condition, "slope=10,push=0@20");
  EXPECT_EQ(cases[3].condition, "slope=10,push=10@20:left");
  EXPECT_EQ(cases[3].family, "push left");
  EXPECT_EQ(cases[4].condition, "slope=10,obstacle=0.02@0.3");
  EXPECT_DOUBLE_EQ(cases[4].x, 2);  // centimetres on the figure
  spec.push_directions = {"up"};
  EXPECT_THROW(disturbance_cases(spec), InputError);

  std::vector<DisturbanceRun> runs;
  for (int seed = 0; seed < 4; ++seed) {
    DisturbanceRun r{cases[1], "graph", {}};
    DisturbanceStats& d = r.run.disturbance;
    d.present = true;
    d.event_time_s = seed == 3 ? -1 : 20.1;  // the last one never had its event
    d.recovered = seed < 2;
    d.recovery_time_s = seed == 0 ? 0.5 : (seed == 1 ? 1.5 : -1);
    d.tipped_over = seed == 2;
    d.peak_fsr_force_n = 10.0 * (seed + 1);
    runs.push_back(r);
  }
  const std::vector<DisturbanceSummary> summary = summarise(runs);
  ASSERT_EQ(summary.size(), 1u);
  const DisturbanceSummary& s = summary[0];
  EXPECT_EQ(s.runs, 4);
  EXPECT_EQ(s.events, 3);
  EXPECT_EQ(s.recovered, 2);
  EXPECT_EQ(s.tipped, 1);
  EXPECT_DOUBLE_EQ(s.median_recovery_s, 1.0);
  EXPECT_DOUBLE_EQ(s.mean_peak_force_n, 20.0);  // over the three runs with an event
}

}  // namespace
}  // namespace sg
