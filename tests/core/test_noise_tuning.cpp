// The genetic algorithm for eta(v) (core/experiment/noise_tuning.h) on a tiny search: seeded,
// checkpointed and resumed, the elite carried over, every individual within its bounds and eta
// decreasing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/experiment/noise_tuning.h"
#include "robot_fixture.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() /
                  ("sg_tune_noise_" +
                   std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                   "_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

// 4 individuals, 2 generations, one 9 s run each, a graph of 3 periods, 2 points per gene.
TuneNoiseOptions tiny(std::uint64_t seed = 1) {
  TuneNoiseOptions o;
  o.population = 4;
  o.generations = 2;
  o.runs = 1;
  o.duration = 9;
  o.record_executions = 3;
  o.sensitivity_points = 2;
  o.seed = seed;
  return o;
}

TuneNoiseResults search(const fs::path& dir, const TuneNoiseOptions& o) {
  EngineOptions e;
  e.jobs = 2;
  const auto engine = make_job_engine(e);
  return run_tune_noise(
      {test::asset("assets/robot/humanoid22.urdf"), test::asset("assets/motions/crawl.json"), dir},
      o, *engine);
}

void expect_valid(const Individual& i) {
  for (std::size_t k = 0; k < kNoiseGenes; ++k) {
    EXPECT_GE(i.genes[k], noise_genes()[k].lo);
    EXPECT_LE(i.genes[k], noise_genes()[k].hi);
  }
  EXPECT_GE(i.genes[0], i.genes[1]);  // alpha >= beta >= gamma: eta decreasing
  EXPECT_GE(i.genes[1], i.genes[2]);
  EXPECT_LE(i.genes[3], i.genes[4]);  // v_alpha <= v_beta <= v_gamma
  EXPECT_LE(i.genes[4], i.genes[5]);
}

TEST(TuneNoise, SearchesCheckpointsAndResumesToTheSameResult) {
  TempDir dir;
  const TuneNoiseResults first = search(dir.path, tiny());
  ASSERT_TRUE(first.record_ok) << first.record_error;
  EXPECT_TRUE(first.failures.empty());
  ASSERT_EQ(first.generations.size(), 2u);
  EXPECT_EQ(first.resumed_from, -1);
  for (const Generation& g : first.generations) {
    ASSERT_EQ(g.population.size(), 4u);
    for (const Individual& i : g.population) {
      expect_valid(i);
      EXPECT_TRUE(std::isfinite(i.fitness));
      EXPECT_TRUE(std::isfinite(i.mean_velocity));
    }
    // Sorted best first.
    for (std::size_t k = 1; k < g.population.size(); ++k)
      EXPECT_GE(g.population[k - 1].fitness, g.population[k].fitness);
  }
  // The elite of generation 0 is in generation 1 with its fitness, so the best never worsens.
  EXPECT_GE(first.generations[1].best_fitness(), first.generations[0].best_fitness());
  bool carried = false;
  for (const Individual& i : first.generations[1].population)
    carried = carried || (i.genes == first.generations[0].population[0].genes &&
                          i.fitness == first.generations[0].population[0].fitness);
  EXPECT_TRUE(carried);
  EXPECT_EQ(first.best.genes, first.generations[1].population[0].genes);
  EXPECT_TRUE(std::isfinite(first.paper.fitness));  // the paper's genes on the same runs
  ASSERT_EQ(first.sensitivity.size(), kNoiseGenes);
  // Each gene at both ends of its range and at the best's own value.
  ASSERT_EQ(first.sensitivity[0].values.size(), 3u);
  EXPECT_EQ(first.sensitivity[0].values[0], 0.0);
  EXPECT_EQ(first.sensitivity[0].values[1], first.best.genes[0]);
  EXPECT_EQ(first.sensitivity[0].fitness[1], first.best.fitness);
  EXPECT_EQ(first.sensitivity[0].values[2], 0.1);
  EXPECT_GT(first.full_search_core_hours, 0);
  EXPECT_NE(tune_noise_markdown(first).find("| alpha (rad) | [0, 0.1] |"), std::string::npos);

  // As if killed after generation 0: its checkpoint is where the search resumes, and the
  // search ends where it ended before (the jobs' results are reused).
  fs::remove(dir.path / "generations" / "001.json");
  const TuneNoiseResults second = search(dir.path, tiny());
  EXPECT_EQ(second.resumed_from, 0);
  ASSERT_EQ(second.generations.size(), 2u);
  EXPECT_EQ(second.best.genes, first.best.genes);
  EXPECT_EQ(second.best.fitness, first.best.fitness);
  EXPECT_EQ(second.generations[1].random_state, first.generations[1].random_state);
}

TEST(TuneNoise, AnotherSeedIsAnotherSearch) {
  TempDir dir;
  TuneNoiseOptions o = tiny(7);
  o.generations = 1;
  o.sensitivity_points = 0;  // none: only the search
  const TuneNoiseResults a = search(dir.path / "a", o);
  o.seed = 8;
  const TuneNoiseResults b = search(dir.path / "b", o);
  ASSERT_TRUE(a.record_ok && b.record_ok);
  EXPECT_NE(a.generations[0].population[0].genes, b.generations[0].population[0].genes);
  // A checkpoint of another seed is not resumed from.
  o.seed = 7;
  const TuneNoiseResults again = search(dir.path / "b", o);
  EXPECT_EQ(again.resumed_from, -1);
  EXPECT_EQ(again.best.genes, a.best.genes);
}

TEST(TuneNoise, RefusesOptionsThatCannotRun) {
  EngineOptions e;
  const auto engine = make_job_engine(e);
  TuneNoiseOptions o = tiny();
  o.elite = 4;
  EXPECT_THROW(run_tune_noise({"r", "m", "/nonexistent"}, o, *engine), std::invalid_argument);
  o = tiny();
  o.population = 1;
  EXPECT_THROW(run_tune_noise({"r", "m", "/nonexistent"}, o, *engine), std::invalid_argument);
}

}  // namespace
}  // namespace sg
