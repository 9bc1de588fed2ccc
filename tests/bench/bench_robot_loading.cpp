// Loading a robot file of growing size: chain URDFs (tests/core/chain_urdf.h) from 125 links to
// the size limit, and, with the limit raised, to 50,000 links, to show the loader is linear
// (before the fix a 8,000-link chain took 20 s: the cycle check walked from every link to the
// root). Google Benchmark fits the complexity over each series (BigO, RMS). Also the refusal
// of a 50,000-link file beyond the default limit, which must cost no more than reading it.
//
//   build/release/tests/bench/bench_robot_loading
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "../core/chain_urdf.h"
#include "core/robot/robot_loader.h"
#include "core/sim/simulation.h"
#include "keyframes/io/input_error.h"

namespace {

const std::string& chain(int links) {
  static std::map<int, std::string> texts;  // generated once per size, outside the timing
  auto it = texts.find(links);
  if (it == texts.end()) it = texts.emplace(links, sg::test::chain_urdf(links)).first;
  return it->second;
}

// Within the default limits: what a user's file costs.
void BM_LoadChain(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const std::string& text = chain(links);
  for (auto _ : state) {
    sg::RobotModel robot = sg::parse_robot_urdf(text, "chain.urdf");
    benchmark::DoNotOptimize(robot);
  }
  state.SetComplexityN(links);
  state.counters["links"] = links;
}
BENCHMARK(BM_LoadChain)
    ->Arg(125)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// The limits raised to the sizes of the report in issue 11 (2,000 / 8,000 / 50,000 links).
void BM_LoadChainBeyondTheLimit(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const std::string& text = chain(links);
  sg::RobotSizeLimits limits;
  limits.max_links = limits.max_joints = limits.max_collision_shapes = links;
  for (auto _ : state) {
    sg::RobotModel robot = sg::parse_robot_urdf(text, "chain.urdf", limits);
    benchmark::DoNotOptimize(robot);
  }
  state.SetComplexityN(links);
}
BENCHMARK(BM_LoadChainBeyondTheLimit)
    ->Arg(2000)
    ->Arg(8000)
    ->Arg(50000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

// Refused at the first link too many, found by the scan of the text before the XML is parsed.
void BM_RefuseAnOversizedChain(benchmark::State& state) {
  const std::string& text = chain(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    try {
      sg::parse_robot_urdf(text, "chain.urdf");
      state.SkipWithError("an oversized robot was accepted");
    } catch (const sg::InputError& e) {
      benchmark::DoNotOptimize(e.line());
    }
  }
}
BENCHMARK(BM_RefuseAnOversizedChain)->Arg(50000)->Unit(benchmark::kMillisecond);

// Building the ODE world for a loaded chain (bodies, hinges, geoms, placement on the floor):
// the other half of "loading a robot" for a run.
void BM_BuildSimulationOfAChain(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const sg::RobotModel robot = sg::parse_robot_urdf(chain(links), "chain.urdf");
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(robot.joints.size()));
  for (auto _ : state) {
    sg::Simulation sim(robot, sg::Condition{}, sg::SimConfig{}, q0);
    benchmark::DoNotOptimize(sim.time());
  }
  state.SetComplexityN(links);
}
BENCHMARK(BM_BuildSimulationOfAChain)
    ->Arg(125)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

}  // namespace
