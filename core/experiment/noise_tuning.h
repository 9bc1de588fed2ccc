// `sensegraph tune-noise`: the paper's genetic algorithm for the servo noise eta(v) (Sec. III-C:
// "using a genetic algorithm (population size 20, 50 generations)"), on the job engines
// (job_engine.h): every generation's evaluations are one stage of jobs.
//
// - Genes: alpha, beta, gamma (rad) and v_alpha, v_beta, v_gamma (cm/s), within noise_genes()'s
//   bounds. After crossover and mutation the sigmas are sorted decreasing and the velocities
//   increasing, so that eta stays "a decreasing function of velocity".
// - Fitness: the mean forward progress (m) of N replays through the graph on rough terrain with
//   the noise, each run its own tiles and noise stream; the same N seeds for every individual
//   and generation (common random numbers: genes are compared on the same terrains). The
//   paper's mean velocity v is reported beside it but not searched on: v is a norm, and a search
//   on it rewards jiggling in place (issue 9).
// - Selection: tournaments of 3. Crossover (rate 0.9): BLX-0.25, each gene drawn uniformly
//   from its parents' interval widened by a quarter on both sides. Mutation: each gene with
//   probability 1/6, Gaussian of 10 % of its range. Everything clipped to the bounds.
//   Elitism: the 2 best are carried over unchanged, with their fitness.
// - Seeded and checkpointed: DIR/generations/NNN.json after each generation holds the
//   population, its fitness and the random engine's state, so a killed search resumes from the
//   last generation it finished (and a half-evaluated generation reuses its jobs' results).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/experiment/job_engine.h"
#include "core/experiment/servo_noise.h"

namespace sg {

struct NoiseGene {
  const char* name;       // "alpha"
  const char* parameter;  // the sweep parameter it sets: "noise.alpha"
  const char* unit;
  double lo, hi;
};
inline constexpr std::size_t kNoiseGenes = 6;
using NoiseGenes = std::array<double, kNoiseGenes>;  // alpha, beta, gamma, v_alpha, v_beta, v_gamma
// alpha, beta, gamma in [0, 0.1] rad (the paper's alpha is 0.035: a third of the range); the
// velocities in [0, 15] cm/s (our crawl's flat speed is under 12 cm/s, the paper's 5.25).
const std::array<NoiseGene, kNoiseGenes>& noise_genes();
NoiseGenes genes_of(const EtaParams& eta);
EtaParams eta_of(const NoiseGenes& genes);

struct TuneNoiseOptions {
  int population = 20;   // the paper's
  int generations = 50;  // the paper's
  // Replays per evaluation. The paper does not say; 3 halves the spread of one run's
  // progress on rough terrain (about ±0.3 m in 240 s, docs/robustness.md) relative to 1, at a
  // third of the cost of 9.
  int runs = 3;
  double duration = 240;  // s per replay: the paper's 4 minutes
  int record_executions = 100;
  int elite = 2;
  int tournament = 3;
  double crossover_rate = 0.9;
  double blend = 0.25;                  // BLX-alpha's widening
  double mutation_rate = 1.0 / 6;       // per gene
  double mutation_sigma = 0.1;          // of the gene's range
  std::uint64_t seed = 1;               // the GA's own random engine
  std::uint64_t first_run_seed = 3001;  // the runs' seeds: 3001 .. 3000 + runs
  int sensitivity_points = 5;  // per gene, over its whole range, the others at the best (0: none)
  bool quick = false;

  // For CI and a first look: 6 individuals, 3 generations, one 30 s run, 20 executions.
  static TuneNoiseOptions quick_version();
};

struct Individual {
  NoiseGenes genes{};
  double fitness = NAN;        // mean forward progress, m
  double mean_velocity = NAN;  // mean of the runs' v, cm/s
  int failed_runs = 0;
};

struct Generation {
  int index = 0;
  std::vector<Individual> population;  // sorted best first
  std::string random_state;            // the engine after breeding this generation
  double best_fitness() const { return population.front().fitness; }
  double mean_fitness() const;
};

struct SensitivityLine {
  std::string gene;
  std::vector<double> values;   // the gene's values, increasing; the best's own among them
  std::vector<double> fitness;  // with the other genes at the best's
};

struct TuneNoiseResults {
  TuneNoiseOptions options;
  std::vector<Generation> generations;
  Individual best;
  Individual paper;  // the paper's genes, evaluated on the same runs
  std::vector<SensitivityLine> sensitivity;
  int resumed_from = -1;       // the last checkpointed generation found, -1: none
  double mean_run_wall_s = 0;  // per replay job, measured
  double run_jobs = 0;         // replays evaluated in this search (all invocations)
  // The full search (20 x 50, N runs, 240 s) from the measured cost per simulated second.
  double full_search_core_hours = 0;
  std::vector<JobFailure> failures;
  bool record_ok = true;
  std::string record_error;
};

struct TuneNoiseInputs {
  std::string robot_path, motion_path;
  std::filesystem::path dir;  // checkpoints in DIR/generations, jobs in DIR/jobs
};

// Throws std::invalid_argument for options that cannot run (population < 2, elite >= population,
// ...). progress(stage, done, total).
TuneNoiseResults run_tune_noise(const TuneNoiseInputs& inputs, const TuneNoiseOptions& options,
                                JobEngine& engine, const JobProgress& progress = {});

std::string tune_noise_markdown(const TuneNoiseResults& results);

}  // namespace sg
