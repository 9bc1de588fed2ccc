// The one run loop (core/experiment/run_loop.h) with hand-made sources and observers: the order
// of the calls, stopping, a blow-up, progress; and the compositions built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/experiment/com_trail.h"
#include "core/experiment/keyframe_source.h"
#include "core/experiment/open_loop_run.h"
#include "core/experiment/run_loop.h"
#include "robot_fixture.h"

namespace sg {
namespace {

// Holds the kneeling pose; logs every call; NaN targets from step nan_at on.
struct LoggingSource : TargetSource {
  std::vector<std::string>& log;
  Eigen::VectorXd q = test::kneeling_pose(test::humanoid());
  long nan_at = -1;
  explicit LoggingSource(std::vector<std::string>& l) : log(l) {}
  void begin(const Simulation&) override { log.push_back("source.begin"); }
  const Eigen::VectorXd& targets(const Simulation&, long step) override {
    log.push_back("targets " + std::to_string(step));
    if (step == nan_at) q[0] = std::numeric_limits<double>::quiet_NaN();
    return q;
  }
};

struct LoggingObserver : RunObserver {
  std::vector<std::string>& log;
  std::string name;
  long stop_at = -1;
  LoggingObserver(std::vector<std::string>& l, std::string n) : log(l), name(std::move(n)) {}
  void begin(const Simulation&) override { log.push_back(name + ".begin"); }
  bool after_step(const Simulation&, long steps_done) override {
    log.push_back(name + " " + std::to_string(steps_done));
    return steps_done != stop_at;
  }
  void finish(const Simulation&) override { log.push_back(name + ".finish"); }
};

RunSetup kneeling(long steps) {
  return RunSetup{
      test::humanoid(),     Condition{}, SimConfig{}, test::kneeling_pose(test::humanoid()),
      test::kneeling_rpy(), kSettleTime, steps,       {}};
}

TEST(RunLoop, CallsTheSourceBeforeAndTheObserversAfterEveryStepInOrder) {
  std::vector<std::string> log;
  LoggingSource source(log);
  LoggingObserver a(log, "a"), b(log, "b");
  RunObserver* const observers[] = {&a, &b};
  const RunOutcome out = run_simulation(kneeling(2), source, observers);
  EXPECT_TRUE(out.ok);
  EXPECT_FALSE(out.stopped);
  EXPECT_EQ(out.steps, 2);
  const std::vector<std::string> expected = {"source.begin", "a.begin",  "b.begin",   "targets 0",
                                             "a 1",          "b 1",      "targets 1", "a 2",
                                             "b 2",          "a.finish", "b.finish"};
  EXPECT_EQ(log, expected);
}

TEST(RunLoop, AnObserverEndsTheRunAfterTheStepEveryObserverSaw) {
  std::vector<std::string> log;
  LoggingSource source(log);
  LoggingObserver a(log, "a"), b(log, "b");
  a.stop_at = 3;
  RunObserver* const observers[] = {&a, &b};
  const RunOutcome out = run_simulation(kneeling(100), source, observers);
  EXPECT_TRUE(out.ok);
  EXPECT_TRUE(out.stopped);
  EXPECT_EQ(out.steps, 3);
  ASSERT_GE(log.size(), 3u);
  EXPECT_EQ(log[log.size() - 3], "b 3");  // b saw the step a stopped on
  EXPECT_EQ(log[log.size() - 2], "a.finish");
  EXPECT_EQ(log.back(), "b.finish");
}

TEST(RunLoop, ABlowUpEndsTheRunWithItsMessageAndNoFinish) {
  std::vector<std::string> log;
  LoggingSource source(log);
  source.nan_at = 5;
  LoggingObserver a(log, "a");
  RunObserver* const observers[] = {&a};
  const RunOutcome out = run_simulation(kneeling(100), source, observers);
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("not finite"), std::string::npos) << out.error;
  EXPECT_EQ(out.steps, 5);  // steps 0..4 completed
  EXPECT_EQ(log.back(), "targets 5");
}

TEST(RunLoop, ReportsProgressUpToTheWholeRun) {
  std::vector<std::string> log;
  LoggingSource source(log);
  RunSetup setup = kneeling(400);
  std::vector<double> fractions;
  setup.progress = [&](double f) { fractions.push_back(f); };
  run_simulation(setup, source, {});
  ASSERT_EQ(fractions.size(), 200u);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GT(fractions[i], fractions[i - 1]);
}

TEST(RunLoop, KeyFramesAreSampledAtTheStartOfEveryStep) {
  const Motion& m = test::crawl_motion();
  KeyFrameSource source(m, 0.002);
  Simulation sim(test::humanoid(), Condition{}, SimConfig{}, start_posture(m), start_rpy(m));
  for (long step : {0L, 1L, 2L, 3L, 1001L, 123457L}) {
    EXPECT_EQ(source.motion_time(step), 0.002 * static_cast<double>(step));
    EXPECT_EQ(source.targets(sim, step), m.sample(0.002 * static_cast<double>(step)));
  }
}

TEST(RunLoop, KeyFramesPlayedAtATempoAreTheMotionAtScaledTime) {
  // play --tempo K: q(K t). At K = 1.3 step 1000 of 1 ms is motion time 1.3 s.
  const Motion& m = test::crawl_motion();
  KeyFrameSource source(m, 0.001, 1.3);
  Simulation sim(test::humanoid(), Condition{}, SimConfig{}, start_posture(m), start_rpy(m));
  for (long step : {0L, 7L, 1000L, 54321L}) {
    const double t = 1.3 * 0.001 * static_cast<double>(step);
    EXPECT_DOUBLE_EQ(source.motion_time(step), t);
    EXPECT_TRUE(source.targets(sim, step).isApprox(m.sample(t), 1e-12)) << step;
  }
  EXPECT_THROW(KeyFrameSource(m, 0.001, 0.0), std::invalid_argument);
  EXPECT_THROW(KeyFrameSource(m, 0.001, -1.0), std::invalid_argument);
  // A faster tempo covers the same gait in less time: more distance in the same 20 s.
  RunOptions options;
  options.duration = 20;
  const RunResult normal = run_open_loop(test::humanoid(), m, Condition{}, SimConfig{}, options);
  options.tempo = 1.3;
  const RunResult faster = run_open_loop(test::humanoid(), m, Condition{}, SimConfig{}, options);
  EXPECT_DOUBLE_EQ(faster.tempo, 1.3);
  EXPECT_GT(faster.forward_progress_m, 1.1 * normal.forward_progress_m);
}

TEST(RunLoop, OpenLoopRunIsTheLoopWithKeyFramesAndItsMeter) {
  // The same run, once through run_open_loop and once assembled from the parts, ends in the
  // same state; extra observers (here the COM trail) see every step.
  struct HashAtEnd : RunObserver {
    std::uint64_t hash = 0;
    void finish(const Simulation& sim) override { hash = sim.state_hash(); }
  } composed, assembled;
  ComTrail trail(SimConfig{}.dt);
  RunOptions options;
  options.duration = 0.5;
  options.observers = {&composed, &trail};
  const RunResult r =
      run_open_loop(test::humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, options);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.duration_s, 0.5);
  EXPECT_EQ(trail.points().size(), 26u);  // the start and one every 20 ms

  KeyFrameSource source(test::crawl_motion(), SimConfig{}.dt);
  RunObserver* const observers[] = {&assembled};
  const RunSetup setup{test::humanoid(),
                       Condition{},
                       SimConfig{},
                       start_posture(test::crawl_motion()),
                       start_rpy(test::crawl_motion()),
                       kSettleTime,
                       500,
                       {}};
  ASSERT_TRUE(run_simulation(setup, source, observers).ok);
  EXPECT_EQ(composed.hash, assembled.hash);
}

}  // namespace
}  // namespace sg
