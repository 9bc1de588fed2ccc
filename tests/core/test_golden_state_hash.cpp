// Determinism across commits and compilers: the state hash (every body's position, orientation
// and velocity bits) at the end of short runs, compared with the hashes stored in
// tests/core/golden_state_hashes.txt. Two runs in one process agreeing (test_determinism.cpp)
// cannot see drift between builds; this can. When physics changes on purpose, refresh the file:
//
//   SG_UPDATE_GOLDEN=1 build/release/tests/core/test_core_golden_state_hash
//
// and say in the commit why the hashes changed (docs/reliability.md, "Determinism").
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/experiment/graph_runs.h"
#include "core/experiment/open_loop_run.h"
#include "core/graph/graph_pruning.h"
#include "keyframes/io/atomic_file.h"
#include "robot_fixture.h"

namespace sg {
namespace {

const std::string kGoldenFile = test::asset("tests/core/golden_state_hashes.txt");

// The state hash of the simulation when the run ends, as an observer of the run loop.
struct HashAtEnd : RunObserver {
  std::uint64_t hash = 0;
  void finish(const Simulation& sim) override { hash = sim.state_hash(); }
};

RunOptions short_run(HashAtEnd& at_end) {
  RunOptions o;
  o.duration = 3.0;
  o.observers = {&at_end};
  return o;
}

std::uint64_t open_loop_hash(const char* condition) {
  HashAtEnd at_end;
  const RunResult r = run_open_loop(test::humanoid(), test::crawl_motion(),
                                    Condition::parse(condition), SimConfig{}, short_run(at_end));
  EXPECT_TRUE(r.ok) << r.error;
  return at_end.hash;
}

std::uint64_t replay_hash(const char* condition) {
  RecordOptions record;
  record.executions = 3;
  const RecordResult rec =
      record_graph(test::humanoid(), test::crawl_motion(), Condition{}, SimConfig{}, record);
  EXPECT_TRUE(rec.ok) << rec.error;
  HashAtEnd at_end;
  const ReplayResult r = replay_graph(test::humanoid(), prune(*rec.graph),
                                      Condition::parse(condition), SimConfig{}, short_run(at_end));
  EXPECT_TRUE(r.run.ok) << r.run.error;
  return at_end.hash;
}

std::map<std::string, std::uint64_t> current_hashes() {
  return {{"open_loop_flat", open_loop_hash("flat")},
          {"open_loop_rough", open_loop_hash("rough")},
          {"replay_flat", replay_hash("flat")}};
}

std::map<std::string, std::uint64_t> read_golden() {
  std::map<std::string, std::uint64_t> golden;
  std::ifstream in(kGoldenFile);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name, hex;
    fields >> name >> hex;
    golden[name] = std::stoull(hex, nullptr, 16);
  }
  return golden;
}

std::string hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TEST(GoldenStateHash, ShortRunsEndInTheStoredState) {
  const std::map<std::string, std::uint64_t> now = current_hashes();
  if (const char* update = std::getenv("SG_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    std::string text =
        "# Simulation::state_hash at the end of 3 s runs of the crawl (tests/core/"
        "test_golden_state_hash.cpp).\n# Refresh when physics changes on purpose: "
        "SG_UPDATE_GOLDEN=1 build/release/tests/core/test_core_golden_state_hash\n";
    for (const auto& [name, h] : now) text += name + " " + hex(h) + "\n";
    write_file_atomically(kGoldenFile, text);
    GTEST_SKIP() << "wrote " << kGoldenFile;
  }
  const std::map<std::string, std::uint64_t> golden = read_golden();
  ASSERT_FALSE(golden.empty()) << "no hashes in " << kGoldenFile;
  for (const auto& [name, h] : now) {
    ASSERT_TRUE(golden.count(name)) << name << " is missing from " << kGoldenFile;
    EXPECT_EQ(hex(golden.at(name)), hex(h))
        << name << ": the simulation drifted from the stored state. If physics changed on "
        << "purpose, refresh with SG_UPDATE_GOLDEN=1 (see this file's header).";
  }
}

}  // namespace
}  // namespace sg
