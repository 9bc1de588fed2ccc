// Condition sensor_noise=S (issue 16, item 3): encoders read like a 4096-step servo's, every
// reading carries Gaussian noise of S stated sigmas, the runs stay deterministic, and the
// noise never reaches the physics.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "core/experiment/open_loop_run.h"
#include "core/sim/sensor_readout.h"
#include "core/sim/simulation.h"
#include "robot_fixture.h"

namespace sg {
namespace {

SimConfig seeded(std::uint64_t seed) {
  SimConfig c;
  c.seed = seed;
  return c;
}

// The robot kneeling at rest, settled.
std::unique_ptr<Simulation> at_rest(const std::string& condition, std::uint64_t seed = 1,
                                    const RobotModel& robot = test::humanoid()) {
  auto sim = std::make_unique<Simulation>(robot, Condition::parse(condition), seeded(seed),
                                          test::kneeling_pose(robot), test::kneeling_rpy());
  sim->settle(0.5);
  return sim;
}

bool on_the_step_grid(double angle) {
  return kEncoderStep * std::nearbyint(angle / kEncoderStep) == angle;
}

TEST(SensorNoise, EncoderStepsAreExactlyATurnIn4096) {
  EXPECT_DOUBLE_EQ(kEncoderStep * kEncoderSteps, 2 * M_PI);
  EXPECT_NEAR(kEncoderStep * 180 / M_PI, 360.0 / 4096, 1e-15);
  std::set<double> readings;
  for (int k = 0; k < kEncoderSteps; ++k)
    for (const double offset : {-0.49, 0.0, 0.49}) {
      const double r = quantise_encoder((k + offset) * kEncoderStep);
      EXPECT_DOUBLE_EQ(r, k * kEncoderStep);
      readings.insert(r);
    }
  EXPECT_EQ(readings.size(), static_cast<std::size_t>(kEncoderSteps));
  EXPECT_DOUBLE_EQ(quantise_encoder(-0.6 * kEncoderStep), -kEncoderStep);
}

// S = 0: quantisation alone. Every reading is a whole number of steps within half a step of
// the truth, and the forces are the noise-free ones.
TEST(SensorNoise, ZeroNoiseReadsWholeSteps) {
  auto sim = at_rest("sensor_noise=0");
  for (int i = 0; i < 50; ++i) {
    sim->step();
    for (Eigen::Index j = 0; j < sim->joint_angles().size(); ++j) {
      const double r = sim->joint_angles()[j];
      EXPECT_TRUE(on_the_step_grid(r)) << r;
      EXPECT_LE(std::abs(r - sim->true_joint_angles()[j]), kEncoderStep / 2 + 1e-15);
    }
    EXPECT_EQ(sim->fsr_forces(), sim->true_fsr_forces());
  }
  // Not every angle already sat on the grid: quantisation changed something.
  EXPECT_NE(sim->joint_angles(), sim->true_joint_angles());
}

// The condition replaces the robot file's noise switch: S = 0 on a robot with noise on is
// still noise-free.
TEST(SensorNoise, ConditionReplacesTheRobotsNoiseSwitch) {
  RobotModel noisy = test::humanoid();
  noisy.sensors.noise_enabled = true;
  auto sim = at_rest("sensor_noise=0", 1, noisy);
  sim->step();
  EXPECT_EQ(sim->fsr_forces(), sim->true_fsr_forces());
  for (Eigen::Index j = 0; j < sim->joint_angles().size(); ++j)
    EXPECT_TRUE(on_the_step_grid(sim->joint_angles()[j]));
}

// At rest the truth hardly moves; the readings' error has the standard deviation S times the
// stated sigma (the encoder's also holds the quantisation's step / sqrt(12), 3 % of sigma).
TEST(SensorNoise, MeasuredSpreadMatchesTheStatedSigma) {
  const SensorModel& stated = test::humanoid().sensors;
  for (const double s : {0.5, 2.0}) {
    auto sim = at_rest("sensor_noise=" + std::to_string(s));
    double enc_sq = 0, fsr_sq = 0;
    long enc_n = 0, fsr_n = 0;
    bool all_on_grid = true;
    for (int i = 0; i < 400; ++i) {
      sim->step();
      const Eigen::VectorXd e = sim->joint_angles() - sim->true_joint_angles();
      enc_sq += e.squaredNorm();
      enc_n += e.size();
      for (Eigen::Index j = 0; j < e.size(); ++j)
        all_on_grid = all_on_grid && on_the_step_grid(sim->joint_angles()[j]);
      // Only FSRs pressed well beyond the noise: at 0 N the reading is clipped at zero.
      for (Eigen::Index f = 0; f < sim->fsr_forces().size(); ++f)
        if (sim->true_fsr_forces()[f] > 6 * s * stated.fsr_sigma) {
          const double d = sim->fsr_forces()[f] - sim->true_fsr_forces()[f];
          fsr_sq += d * d;
          ++fsr_n;
        }
    }
    EXPECT_TRUE(all_on_grid);
    const double enc_expected =
        std::sqrt(std::pow(s * stated.encoder_sigma, 2) + kEncoderStep * kEncoderStep / 12);
    EXPECT_NEAR(std::sqrt(enc_sq / enc_n) / enc_expected, 1.0, 0.04) << "S = " << s;
    ASSERT_GT(fsr_n, 400) << "the kneeling robot presses some FSRs";
    EXPECT_NEAR(std::sqrt(fsr_sq / fsr_n) / (s * stated.fsr_sigma), 1.0, 0.08) << "S = " << s;
  }
}

TEST(SensorNoise, SameSeedSameReadingsOtherSeedOthers) {
  auto a = at_rest("sensor_noise=1", 7), b = at_rest("sensor_noise=1", 7),
       c = at_rest("sensor_noise=1", 8);
  for (int i = 0; i < 20; ++i) {
    a->step();
    b->step();
    c->step();
  }
  EXPECT_EQ(a->joint_angles(), b->joint_angles());
  EXPECT_EQ(a->fsr_forces(), b->fsr_forces());
  EXPECT_NE(a->joint_angles(), c->joint_angles());
}

// An open-loop run reads no sensor: with or without real sensors its physics is bit-identical
// (the noise has a stream of its own). The golden hashes hold the runs without the key.
TEST(SensorNoise, NeverReachesThePhysicsOfAnOpenLoopRun) {
  struct HashAtEnd : RunObserver {
    std::uint64_t hash = 0;
    void finish(const Simulation& sim) override { hash = sim.state_hash(); }
  };
  const auto hash = [](const char* condition) {
    HashAtEnd at_end;
    RunOptions o;
    o.duration = 1.0;
    o.observers = {&at_end};
    const RunResult r = run_open_loop(test::humanoid(), test::crawl_motion(),
                                      Condition::parse(condition), SimConfig{}, o);
    EXPECT_TRUE(r.ok) << r.error;
    return at_end.hash;
  };
  const std::uint64_t flat = hash("flat");
  EXPECT_EQ(hash("sensor_noise=0"), flat);
  EXPECT_EQ(hash("sensor_noise=2"), flat);
}

}  // namespace
}  // namespace sg
