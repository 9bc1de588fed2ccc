// A simulation that blows up is caught in the step it happens (NaN state, a body moving at an
// impossible speed or flying off the ground, a joint torn apart); the run ends with a clear
// error, is recorded as failed in the results, and the runs beside it go on. A robot that only
// travels far along the ground (sliding down a slope) has not blown up.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "core/experiment/open_loop_run.h"
#include "core/experiment/paper_protocol.h"
#include "core/experiment/paper_report.h"
#include "core/experiment/parallel_runs.h"
#include "core/sim/simulation.h"
#include "robot_fixture.h"

namespace sg {
namespace {

using test::humanoid;

std::unique_ptr<Simulation> settled_kneeling(const SimConfig& config = {}) {
  auto sim = std::make_unique<Simulation>(humanoid(), Condition{}, config,
                                          test::kneeling_pose(humanoid()), test::kneeling_rpy());
  for (int i = 0; i < 200; ++i) sim->step();
  return sim;
}

// Steps with `force` on the torso until the simulation throws (at most max_steps); returns the
// error, or nothing when the run survived.
std::optional<SimulationError> push_until_error(Simulation& sim, const Eigen::Vector3d& force,
                                                int max_steps) {
  for (int i = 0; i < max_steps; ++i) {
    sim.apply_root_force(force);
    try {
      sim.step();
    } catch (const SimulationError& e) {
      return e;
    }
  }
  return std::nullopt;
}

double time_after_steps(const Simulation& sim, long steps) {
  return static_cast<double>(steps) * sim.config().dt;
}

TEST(BlowUp, ANonFiniteStateIsCaughtInTheStepItAppears) {
  const auto owned = settled_kneeling();
  Simulation& sim = *owned;
  const long before = sim.step_count();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto error = push_until_error(sim, Eigen::Vector3d(nan, 0, 0), 1);
  ASSERT_TRUE(error.has_value());
  // ODE itself meets the NaN first, normalising a quaternion inside the step; its internal
  // error becomes this run's error instead of aborting the process.
  EXPECT_NE(std::string(error->what()).find("non-finite"), std::string::npos) << error->what();
  EXPECT_NEAR(error->time(), time_after_steps(sim, before + 1), 1e-9);
}

TEST(BlowUp, AnImpossibleSpeedIsCaughtInTheStepItAppears) {
  // 10^6 N on a 2.6 kg robot: the torso is at hundreds of m/s after one 1 ms step.
  const auto owned = settled_kneeling();
  Simulation& sim = *owned;
  const long before = sim.step_count();
  const auto error = push_until_error(sim, Eigen::Vector3d(1e6, 0, 0), 1);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::string(error->what()).find("impossible speed"), std::string::npos)
      << error->what();
  EXPECT_EQ(error->cause(), SimulationError::Cause::BlowUp);
  EXPECT_EQ(std::string(error->what()).rfind("simulation blew up at t=", 0), 0u) << error->what();
  EXPECT_NEAR(error->time(), time_after_steps(sim, before + 1), 1e-9);
}

TEST(BlowUp, ABodyBeyondTheSaneHeightIsCaughtInTheFirstStepPastIt) {
  // Lifted by 20 N more than its weight, the robot rises slowly enough to stay below the speed
  // limit (a few m/s, a few mm per step). The error names how far the link flew: past the
  // limit by less than one step's travel, so it was caught in the first step beyond it.
  SimConfig config;
  config.max_height = 1.0;
  const auto owned = settled_kneeling(config);
  Simulation& sim = *owned;
  const Eigen::Vector3d lift(0, 0, sim.total_mass() * 9.81 + 20);
  const auto error = push_until_error(sim, lift, 5000);
  ASSERT_TRUE(error.has_value());
  const std::string what = error->what();
  const std::size_t at = what.find("flew ");
  ASSERT_NE(at, std::string::npos) << what;
  const double flew = std::stod(what.substr(at + 5));
  const double step_travel = sim.center_of_mass_velocity().norm() * sim.config().dt;
  EXPECT_GT(flew, 1.0);
  EXPECT_LT(flew - 1.0, 2 * step_travel) << what;
  EXPECT_NE(what.find(" m away from the ground"), std::string::npos) << what;
  EXPECT_LT(sim.center_of_mass_velocity().norm(), 50.0);
}

TEST(BlowUp, ABodyFallingThroughTheGroundIsCaught) {
  // A ground as soft as a sponge (1 N/m per contact point) holds nothing: the robot sinks into
  // it almost as in free fall, slowly enough for the speed limit, until its bodies are more
  // than max_height below the plane.
  SimConfig config;
  config.contact_stiffness = 1;
  config.contact_damping = 1;
  config.max_height = 0.3;
  Simulation sim(humanoid(), Condition{}, config, test::kneeling_pose(humanoid()),
                 test::kneeling_rpy());
  const auto error = push_until_error(sim, Eigen::Vector3d::Zero(), 3000);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::string(error->what()).find(" m through the ground"), std::string::npos)
      << error->what();
}

// The -45 degree slope of `play --condition slope=-45`: the crawling robot slides down it. The
// run once ended "simulation blew up ... link 'l_ankle_link' flew 100.017136 m away" after 10 s,
// from a distance check measured from the start; the ground is an unbounded plane, so sliding
// along it is physics. 12 s take the robot past those 100 m, and nothing trips.
TEST(BlowUp, ARobotSlidingDownASteepSlopeHasNotBlownUp) {
  RunOptions options;
  options.duration = 12;
  const RunResult r = run_open_loop(humanoid(), test::crawl_motion(), Condition::parse("slope=-45"),
                                    SimConfig{}, options);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_DOUBLE_EQ(r.duration_s, 12.0);
  EXPECT_GT((r.com_end - r.com_start).norm(), 100.0);
}

// Left to roll on, it goes on gaining speed (no air drag in the simulation) until a body turns
// by more than half a radian per step. The run then ends, saying that the robot rolled down
// faster than the time step can follow, not that it blew up: its energy is what its fall gave.
TEST(BlowUp, ARobotRollingDownASlopeFasterThanTheStepCanFollowIsNotCalledABlowUp) {
  RunOptions options;
  options.duration = 40;
  const RunResult r = run_open_loop(humanoid(), test::crawl_motion(), Condition::parse("slope=-45"),
                                    SimConfig{}, options);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.error.find("blew up"), std::string::npos) << r.error;
  EXPECT_EQ(r.error.rfind("simulation stopped at t=", 0), 0u) << r.error;
  EXPECT_NE(r.error.find("rolling or sliding down the terrain faster than the time step can "
                         "follow"),
            std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("not a blow-up"), std::string::npos) << r.error;
}

TEST(BlowUp, AJointPulledApartIsCaughtAsTornApart) {
  // Crushed by 2,000 N (about 80 times its weight) the knees' constraints give way by more
  // than the 5 mm allowed here.
  SimConfig config;
  config.max_joint_gap = 0.005;
  const auto owned = settled_kneeling(config);
  Simulation& sim = *owned;
  const auto error = push_until_error(sim, Eigen::Vector3d(0, 0, -2000), 200);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(std::string(error->what()).find("torn apart"), std::string::npos) << error->what();
  EXPECT_NE(std::string(error->what()).find("mm between its anchors"), std::string::npos);
}

TEST(BlowUp, ANonFiniteServoTargetEndsTheRunBeforeItReachesODE) {
  const auto owned = settled_kneeling();
  Simulation& sim = *owned;
  Eigen::VectorXd q = sim.servo_targets();
  q[3] = std::numeric_limits<double>::infinity();
  try {
    sim.set_servo_targets(q);
    FAIL() << "an infinite target was accepted";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("servo target of joint '" + humanoid().joints[3].name +
                                         "' is not finite"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(sim.servo_targets().allFinite());
}

// step_physics_only shares step's handling of an ODE internal error: a SimulationError, not
// an escaping OdeInternalError; and a world ODE failed in refuses to be stepped again.
TEST(BlowUp, AnOdeFailureInAPhysicsOnlyStepIsASimulationErrorAndTheWorldStops) {
  const auto owned = settled_kneeling();
  Simulation& sim = *owned;
  sim.apply_root_force(Eigen::Vector3d(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  try {
    sim.step_physics_only();
    FAIL() << "a NaN force went through";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("ODE failed inside the step"), std::string::npos)
        << e.what();
  }
  for (int i = 0; i < 2; ++i) {
    try {
      i == 0 ? sim.step() : sim.step_physics_only();
      FAIL() << "a failed world was stepped again";
    } catch (const SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find("ODE failed in an earlier step"), std::string::npos)
          << e.what();
    }
  }
}

TEST(BlowUp, TheSameRobotSurvivesTheLoadsOfAnOrdinaryRun) {
  // The limits are not so tight that a normal run trips them: the open-loop crawl for 20 s.
  RunOptions options;
  options.duration = 20;
  const RunResult r =
      run_open_loop(humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, options);
  EXPECT_TRUE(r.ok) << r.error;
}

// A robot whose servos are far too stiff for the step: its run blows up within a second.
RobotModel wild_robot() {
  RobotModel wild = humanoid();
  for (RobotJoint& j : wild.joints) {
    j.servo.kp = 1e6;
    j.servo.max_torque = 1e4;
    j.servo.max_speed = 1e4;
  }
  return wild;
}

TEST(BlowUp, AFailedRunIsRecordedAndTheOthersGoOn) {
  static const RobotModel wild = wild_robot();
  RunOptions options;
  options.duration = 6;
  std::vector<Job<RunResult>> jobs;
  for (int i = 0; i < 3; ++i) {
    const RobotModel& robot = i == 1 ? wild : humanoid();
    SimConfig config;
    config.seed = static_cast<std::uint64_t>(i + 1);
    jobs.push_back([&robot, config, options] {
      return run_open_loop(robot, test::crawl_motion(), Condition{}, config, options);
    });
  }
  const std::vector<RunResult> runs = run_in_parallel(jobs, 2);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_TRUE(runs[0].ok) << runs[0].error;
  EXPECT_FALSE(runs[1].ok);
  EXPECT_TRUE(runs[2].ok) << runs[2].error;
  EXPECT_NE(runs[1].error.find("blew up"), std::string::npos) << runs[1].error;
  EXPECT_LT(runs[1].duration_s, 6.0);
  EXPECT_DOUBLE_EQ(runs[0].duration_s, 6.0);
  EXPECT_DOUBLE_EQ(runs[2].duration_s, 6.0);

  // In the results: the table counts it as failed beside the mean of the others, and the
  // JSON keeps its error.
  PaperResults results;
  results.protocol = PaperProtocol::quick_version();
  ConditionRuns flat{"flat", "identical conditions", runs, runs, runs, {}};
  results.conditions.push_back(flat);
  const std::string md = paper_results_markdown(results);
  EXPECT_NE(md.find("(1 failed)"), std::string::npos) << md;
  const nlohmann::json j = paper_results_json(results);
  const std::string dumped = j.dump();
  EXPECT_NE(dumped.find("\"ok\":false"), std::string::npos);
  EXPECT_NE(dumped.find(runs[1].error), std::string::npos);
}

}  // namespace
}  // namespace sg
