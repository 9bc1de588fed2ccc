// The app's simulation thread: jobs run off the caller's thread, publish what the UI draws,
// and obey pause and stop.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "app/gui/sim_worker.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

std::shared_ptr<const RobotModel> robot() {
  return std::make_shared<const RobotModel>(test::humanoid());
}

SimRequest play(double seconds, double speed = 0.0) {
  SimRequest r;
  r.kind = SimJobKind::Play;
  r.motion = test::crawl_motion();
  r.seconds = seconds;
  r.speed = speed;
  return r;
}

TEST(SimWorker, PlaysAMotionAndPublishesWhatTheUiDraws) {
  SimWorker worker(robot());
  worker.start(play(0.5));
  ASSERT_TRUE(worker.wait_idle(60));
  SimView view;
  worker.sync(view);
  EXPECT_FALSE(view.running);
  EXPECT_EQ(view.job, SimJobKind::Play);
  EXPECT_EQ(view.link_poses.size(), test::humanoid().links.size());
  EXPECT_NEAR(view.time, 0.5, 0.011);
  EXPECT_GE(view.com_trail.size(), 20u);  // one point per 20 ms
  ASSERT_TRUE(view.result != nullptr);
  EXPECT_TRUE(view.result->ok);
  EXPECT_NEAR(view.result->duration_s, 0.5, 1e-9);
  ASSERT_TRUE(view.terrain);
  EXPECT_NE(view.status.find("open-loop"), std::string::npos);
}

TEST(SimWorker, RecordingPublishesTheGrowingGraph) {
  SimWorker worker(robot());
  SimRequest r;
  r.kind = SimJobKind::Record;
  r.motion = test::crawl_motion();
  r.runs = 2;
  r.speed = 0;
  worker.start(r);
  ASSERT_TRUE(worker.wait_idle(120));
  SimView view;
  worker.sync(view);
  ASSERT_TRUE(view.graph);
  EXPECT_GT(view.graph->node_count(), 5u);
  EXPECT_EQ(view.graph->metadata().executions, 2);
  EXPECT_GT(view.graph_version, 1u);  // copies while it grew, then the final graph
  EXPECT_NE(view.status.find("nodes"), std::string::npos);

  // Replaying it publishes the trace and the current node.
  SimRequest rp;
  rp.kind = SimJobKind::Replay;
  rp.graph = view.graph;
  rp.seconds = 1.0;
  rp.speed = 0;
  worker.start(rp);
  ASSERT_TRUE(worker.wait_idle(120));
  SimView after;
  worker.sync(after);
  ASSERT_TRUE(after.graph);
  EXPECT_GE(after.graph->node_count(), view.graph->node_count());  // + online-only states
  EXPECT_TRUE(after.current_node.has_value());
  ASSERT_TRUE(after.result != nullptr);
  EXPECT_EQ(after.result->mode, "graph");
}

TEST(SimWorker, PauseHoldsTheSimulationAndStopEndsIt) {
  SimWorker worker(robot());
  worker.start(play(600, 1.0));  // real time: it would take 10 minutes
  // Let it start.
  SimView view;
  for (int i = 0; i < 400 && view.time < 0.05; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    worker.sync(view);
  }
  ASSERT_TRUE(view.running);
  worker.set_paused(true);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  worker.sync(view);
  const double paused_at = view.time;
  EXPECT_TRUE(view.paused);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  worker.sync(view);
  EXPECT_DOUBLE_EQ(view.time, paused_at);
  worker.stop();
  ASSERT_TRUE(worker.wait_idle(30));
  worker.sync(view);
  EXPECT_FALSE(view.running);
  ASSERT_TRUE(view.result != nullptr);
  EXPECT_LT(view.result->duration_s, 60);  // ended early
}

TEST(SimWorker, AReplayWithoutAGraphFailsWithAMessage) {
  SimWorker worker(robot());
  SimRequest r;
  r.kind = SimJobKind::Replay;
  worker.start(r);
  ASSERT_TRUE(worker.wait_idle(30));
  SimView view;
  worker.sync(view);
  EXPECT_NE(view.status.find("no graph"), std::string::npos) << view.status;
}

// A view kept across two jobs of the same kind and length shows the second job's trail and
// plot only: once by job kind, duration and trail length, sync() could not tell the two jobs
// apart and kept the first job's points in front of the second's.
TEST(SimWorker, ANewJobOfTheSameKindAndLengthDoesNotInheritTheOldTrail) {
  SimWorker worker(robot());
  worker.start(play(1.0));
  ASSERT_TRUE(worker.wait_idle(60));
  SimView kept;
  worker.sync(kept);
  ASSERT_GE(kept.com_trail.size(), 40u);

  SimRequest second = play(1.0);
  second.condition = Condition::parse("slope=10");  // another path, the same kind and length
  worker.start(second);
  ASSERT_TRUE(worker.wait_idle(60));
  worker.sync(kept);
  SimView fresh;
  worker.sync(fresh);
  ASSERT_EQ(kept.com_trail.size(), fresh.com_trail.size());
  for (std::size_t i = 0; i < fresh.com_trail.size(); ++i)
    ASSERT_EQ(kept.com_trail[i], fresh.com_trail[i]) << "trail point " << i;
  EXPECT_EQ(kept.velocity_cm_s, fresh.velocity_cm_s);
  EXPECT_NE(kept.job_id, 0u);
}

// Pausing and then stopping or destroying the worker, many times over: every flag the paused
// thread waits on is written under the wait's mutex, so no stop is lost between the thread's
// check and its wait and the worker always ends (a lost wake-up hangs here until ctest's
// timeout).
TEST(SimWorker, StopAndQuitAlwaysReachAPausedJob) {
  for (int round = 0; round < 40; ++round) {
    SimWorker worker(robot());
    worker.start(play(600, 0.0));
    SimView view;
    for (int i = 0; i < 2000 && view.time <= 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      worker.sync(view);
    }
    worker.set_paused(true);
    if (round % 2 == 0) {
      worker.stop();
      ASSERT_TRUE(worker.wait_idle(30)) << "round " << round;
    }
    // odd rounds: the destructor stops the paused job and joins
  }
}

}  // namespace
}  // namespace sg
