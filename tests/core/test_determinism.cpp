// Same seed, same run: bit-identical state after N steps, whether the runs go one after the
// other or at the same time on several threads (ODE's random generator is per world here).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "core/sim/ode_runtime.h"
#include "core/sim/simulation.h"
#include "robot_fixture.h"

namespace sg {
namespace {

std::uint64_t hash_after(std::uint64_t seed, int steps, const char* condition = "rough") {
  SimConfig config;
  config.seed = seed;
  Simulation sim(test::humanoid(), Condition::parse(condition), config,
                 test::kneeling_pose(test::humanoid()), test::kneeling_rpy());
  Eigen::VectorXd q = test::kneeling_pose(test::humanoid());
  for (int i = 0; i < steps; ++i) {
    // A little motion so the contacts change and the solver's ordering matters.
    q[test::humanoid().joint_index("l_shoulder_pitch")] = -1.3 + 0.3 * std::sin(i * 0.01);
    sim.set_servo_targets(q);
    sim.step();
  }
  return sim.state_hash();
}

TEST(Determinism, SameSeedSameStateSerially) {
  EXPECT_EQ(hash_after(7, 1500), hash_after(7, 1500));
}

TEST(Determinism, DifferentSeedsGiveDifferentRuns) {
  EXPECT_NE(hash_after(7, 1500), hash_after(8, 1500));
}

TEST(Determinism, ParallelRunsMatchSerialRuns) {
  const std::vector<std::uint64_t> seeds = {1, 2, 3, 4};
  std::vector<std::uint64_t> serial;
  for (std::uint64_t s : seeds) serial.push_back(hash_after(s, 1000));
  std::vector<std::uint64_t> parallel(seeds.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < seeds.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = hash_after(seeds[i], 1000); });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
}

TEST(Determinism, QuickStepDrawsFromOurPerWorldGenerator) {
  // If libode ever stopped calling dRandInt through the PLT, our interposition (and with it
  // parallel determinism) would silently stop working: this catches it.
  const std::uint64_t before = ode_random_draws();
  hash_after(1, 50, "flat");
  EXPECT_GT(ode_random_draws(), before);
}

TEST(Determinism, TheCallersRandomStateIsLeftAlone) {
  set_ode_random_state(12345);
  hash_after(1, 20, "flat");
  EXPECT_EQ(ode_random_state(), 12345u);
}

}  // namespace
}  // namespace sg
