#include "core/experiment/noise_tuning.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/sim/condition.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

namespace fs = std::filesystem;

const std::array<NoiseGene, kNoiseGenes>& noise_genes() {
  static const std::array<NoiseGene, kNoiseGenes> genes = {{
      {"alpha", "noise.alpha", "rad", 0.0, 0.1},
      {"beta", "noise.beta", "rad", 0.0, 0.1},
      {"gamma", "noise.gamma", "rad", 0.0, 0.1},
      {"v_alpha", "noise.v_alpha", "cm/s", 0.0, 15.0},
      {"v_beta", "noise.v_beta", "cm/s", 0.0, 15.0},
      {"v_gamma", "noise.v_gamma", "cm/s", 0.0, 15.0},
  }};
  return genes;
}

NoiseGenes genes_of(const EtaParams& e) {
  return {e.alpha, e.beta, e.gamma, e.v_alpha, e.v_beta, e.v_gamma};
}

EtaParams eta_of(const NoiseGenes& g) {
  return {g[0], g[1], g[2], g[3], g[4], g[5]};
}

TuneNoiseOptions TuneNoiseOptions::quick_version() {
  TuneNoiseOptions o;
  o.population = 6;
  o.generations = 3;
  o.runs = 1;
  o.duration = 30;
  o.record_executions = 20;
  o.sensitivity_points = 3;
  o.quick = true;
  return o;
}

double Generation::mean_fitness() const {
  double sum = 0;
  int n = 0;
  for (const Individual& i : population)
    if (std::isfinite(i.fitness)) sum += i.fitness, ++n;
  return n ? sum / n : NAN;
}

namespace {

// The GA's random numbers, from an engine whose state can be saved: std::mt19937_64 is fully
// specified by the standard, and these transforms are written out (as GaussianNoise's are), so
// a seed gives the same search with any standard library.
class GaRandom {
 public:
  explicit GaRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  int below(int n) { return static_cast<int>(uniform() * n); }
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();  // u1 in (0, 1]
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  std::string state() const {
    std::ostringstream s;
    s << engine_;
    return s.str();
  }
  void restore(const std::string& state) {
    std::istringstream s(state);
    s >> engine_;
    if (!s) throw std::runtime_error("tune-noise: a checkpoint's random state does not read");
  }

 private:
  std::mt19937_64 engine_;
};

double clipped(double v, const NoiseGene& g) {
  return std::clamp(v, g.lo, g.hi);
}

// eta decreasing: the sigmas from the largest, the velocities from the smallest.
void repair(NoiseGenes& g) {
  std::sort(g.begin(), g.begin() + 3, std::greater<>());
  std::sort(g.begin() + 3, g.end());
}

bool better(const Individual& a, const Individual& b) {
  const double fa = std::isfinite(a.fitness) ? a.fitness : -HUGE_VAL;
  const double fb = std::isfinite(b.fitness) ? b.fitness : -HUGE_VAL;
  return fa > fb;
}

const Individual& tournament(const std::vector<Individual>& pop, int size, GaRandom& rng) {
  const Individual* best = &pop[static_cast<std::size_t>(rng.below(static_cast<int>(pop.size())))];
  for (int k = 1; k < size; ++k) {
    const Individual& c = pop[static_cast<std::size_t>(rng.below(static_cast<int>(pop.size())))];
    if (better(c, *best)) best = &c;
  }
  return *best;
}

std::vector<Individual> first_population(const TuneNoiseOptions& o, GaRandom& rng) {
  std::vector<Individual> pop(static_cast<std::size_t>(o.population));
  for (Individual& i : pop) {
    for (std::size_t k = 0; k < kNoiseGenes; ++k) {
      const NoiseGene& g = noise_genes()[k];
      i.genes[k] = g.lo + rng.uniform() * (g.hi - g.lo);
    }
    repair(i.genes);
  }
  return pop;
}

// The next generation: the elite unchanged (with their fitness), the rest bred and unevaluated.
std::vector<Individual> next_population(const std::vector<Individual>& sorted,
                                        const TuneNoiseOptions& o, GaRandom& rng) {
  std::vector<Individual> next(sorted.begin(), sorted.begin() + o.elite);
  while (static_cast<int>(next.size()) < o.population) {
    const Individual& a = tournament(sorted, o.tournament, rng);
    const Individual& b = tournament(sorted, o.tournament, rng);
    Individual child;
    const bool cross = rng.uniform() < o.crossover_rate;
    for (std::size_t k = 0; k < kNoiseGenes; ++k) {
      const NoiseGene& g = noise_genes()[k];
      double v = a.genes[k];
      if (cross) {
        const double lo = std::min(a.genes[k], b.genes[k]), hi = std::max(a.genes[k], b.genes[k]);
        const double w = hi - lo;
        v = lo - o.blend * w + rng.uniform() * (w + 2 * o.blend * w);
      }
      if (rng.uniform() < o.mutation_rate) v += rng.normal() * o.mutation_sigma * (g.hi - g.lo);
      child.genes[k] = clipped(v, g);
    }
    repair(child.genes);
    next.push_back(child);
  }
  return next;
}

std::string two_digits(int i, int width) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%0*d", width, i);
  return buf;
}

struct Evaluation {
  std::vector<JobSpec> jobs;  // per individual, `runs` of them in a row
};

JobSpec replay_job(const TuneNoiseInputs& in, const TuneNoiseOptions& o, const std::string& id,
                   const NoiseGenes& genes, std::uint64_t seed) {
  JobSpec j;
  j.id = id;
  j.kind = JobKind::Replay;
  j.robot = in.robot_path;
  j.graph = fs::absolute(in.dir / "graph.json").string();
  j.condition = Condition::parse("rough,noise").to_string();
  j.seed = seed;
  j.duration = o.duration;
  j.velocity_series = false;
  for (std::size_t k = 0; k < kNoiseGenes; ++k) j.parameters[noise_genes()[k].parameter] = genes[k];
  return j;
}

// Fills fitness and mean velocity of `who` from its runs' results.
void score(Individual& who, const std::vector<std::optional<JobResult>>& results, std::size_t first,
           int runs, TuneNoiseResults& out) {
  double progress = 0, v = 0;
  int n = 0;
  who.failed_runs = 0;
  for (int r = 0; r < runs; ++r) {
    const std::optional<JobResult>& res = results[first + static_cast<std::size_t>(r)];
    if (!res || !res->run.ok) {
      ++who.failed_runs;
      continue;
    }
    progress += res->run.forward_progress_m;
    v += res->run.mean_velocity_cm_s;
    out.mean_run_wall_s += res->wall_time_s;
    out.run_jobs += 1;
    ++n;
  }
  who.fitness = n ? progress / n : NAN;
  who.mean_velocity = n ? v / n : NAN;
}

// Evaluates the individuals without a fitness (and `extra` ones, e.g. the paper's genes) as one
// stage of jobs.
void evaluate(const TuneNoiseInputs& in, const TuneNoiseOptions& o, const std::string& stage,
              std::vector<Individual*> who, JobEngine& engine, const JobProgress& progress,
              TuneNoiseResults& out) {
  std::vector<Individual*> unevaluated;
  for (Individual* i : who)
    if (!std::isfinite(i->fitness) && i->failed_runs == 0) unevaluated.push_back(i);
  JobStage jobs{stage, {}};
  for (std::size_t i = 0; i < unevaluated.size(); ++i)
    for (int r = 0; r < o.runs; ++r) {
      const std::uint64_t seed = o.first_run_seed + static_cast<std::uint64_t>(r);
      jobs.jobs.push_back(replay_job(
          in, o,
          stage + "__" + two_digits(static_cast<int>(i), 3) + "__seed" + std::to_string(seed),
          unevaluated[i]->genes, seed));
    }
  if (jobs.jobs.empty()) return;
  const StagesOutcome done = run_job_stages(engine, {jobs}, JobLayout{in.dir / "jobs"}, progress);
  out.failures.insert(out.failures.end(), done.failures.begin(), done.failures.end());
  for (std::size_t i = 0; i < unevaluated.size(); ++i)
    score(*unevaluated[i], done.results[0], i * static_cast<std::size_t>(o.runs), o.runs, out);
}

nlohmann::json individual_json(const Individual& i) {
  return {{"genes", i.genes},
          {"fitness_m", std::isfinite(i.fitness) ? nlohmann::json(i.fitness) : nlohmann::json()},
          {"mean_velocity_cm_s",
           std::isfinite(i.mean_velocity) ? nlohmann::json(i.mean_velocity) : nlohmann::json()},
          {"failed_runs", i.failed_runs}};
}

Individual individual_from_json(const nlohmann::json& j) {
  Individual i;
  i.genes = j.at("genes").get<NoiseGenes>();
  i.fitness = j.at("fitness_m").is_null() ? NAN : j.at("fitness_m").get<double>();
  i.mean_velocity =
      j.at("mean_velocity_cm_s").is_null() ? NAN : j.at("mean_velocity_cm_s").get<double>();
  i.failed_runs = j.at("failed_runs").get<int>();
  return i;
}

fs::path checkpoint(const fs::path& dir, int g) {
  return dir / "generations" / (two_digits(g, 3) + ".json");
}

void save_checkpoint(const fs::path& dir, const Generation& gen, const TuneNoiseOptions& o) {
  nlohmann::json pop = nlohmann::json::array();
  for (const Individual& i : gen.population) pop.push_back(individual_json(i));
  const nlohmann::json j = {{"generation", gen.index},         {"seed", o.seed},
                            {"population_size", o.population}, {"runs", o.runs},
                            {"duration_s", o.duration},        {"population", pop},
                            {"random_state", gen.random_state}};
  write_file_atomically(checkpoint(dir, gen.index).string(), j.dump(1) + "\n");
}

// The generations already done by an earlier invocation of the same search, in order; a
// checkpoint of other options ends the list (it is not this search's).
std::vector<Generation> load_checkpoints(const fs::path& dir, const TuneNoiseOptions& o) {
  std::vector<Generation> out;
  for (int g = 0; g < o.generations; ++g) {
    std::ifstream in(checkpoint(dir, g));
    if (!in) break;
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      if (j.at("seed").get<std::uint64_t>() != o.seed ||
          j.at("population_size").get<int>() != o.population || j.at("runs").get<int>() != o.runs ||
          j.at("duration_s").get<double>() != o.duration)
        break;
      Generation gen;
      gen.index = g;
      for (const nlohmann::json& i : j.at("population"))
        gen.population.push_back(individual_from_json(i));
      gen.random_state = j.at("random_state").get<std::string>();
      out.push_back(std::move(gen));
    } catch (const std::exception&) {
      break;  // cut short: that generation runs again
    }
  }
  return out;
}

void check(const TuneNoiseOptions& o) {
  if (o.population < 2) throw std::invalid_argument("tune-noise: the population must be >= 2");
  if (o.generations < 1) throw std::invalid_argument("tune-noise: at least one generation");
  if (o.elite < 0 || o.elite >= o.population)
    throw std::invalid_argument("tune-noise: the elite must be smaller than the population");
  if (o.runs < 1) throw std::invalid_argument("tune-noise: at least one run per evaluation");
  if (!(o.duration > 8)) throw std::invalid_argument("tune-noise: runs must be over 8 s");
}

}  // namespace

TuneNoiseResults run_tune_noise(const TuneNoiseInputs& in, const TuneNoiseOptions& o,
                                JobEngine& engine, const JobProgress& progress) {
  check(o);
  TuneNoiseResults out;
  out.options = o;
  fs::create_directories(in.dir / "generations");

  // The graph: the paper's recording (flat ground, Delta = 2).
  JobSpec rec;
  rec.id = "record";
  rec.kind = JobKind::Record;
  rec.robot = in.robot_path;
  rec.motion = in.motion_path;
  rec.graph = fs::absolute(in.dir / "graph.json").string();
  rec.parameters = {{"record.executions", o.record_executions}};
  const StagesOutcome recorded =
      run_job_stages(engine, {JobStage{"record", {rec}}}, JobLayout{in.dir / "jobs"}, progress);
  const std::optional<JobResult>& r = recorded.results[0][0];
  out.record_ok = r && r->ok;
  out.record_error = !r ? "the record job left no result (see its log)" : r->error;
  out.failures = recorded.failures;
  if (!out.record_ok) return out;

  GaRandom rng(o.seed);
  out.generations = load_checkpoints(in.dir, o);
  out.resumed_from = static_cast<int>(out.generations.size()) - 1;
  if (!out.generations.empty()) rng.restore(out.generations.back().random_state);
  for (int g = static_cast<int>(out.generations.size()); g < o.generations; ++g) {
    Generation gen;
    gen.index = g;
    gen.population = g == 0 ? first_population(o, rng)
                            : next_population(out.generations.back().population, o, rng);
    gen.random_state = rng.state();
    std::vector<Individual*> who;
    for (Individual& i : gen.population) who.push_back(&i);
    evaluate(in, o, "gen" + two_digits(g, 3), who, engine, progress, out);
    std::stable_sort(gen.population.begin(), gen.population.end(), better);
    save_checkpoint(in.dir, gen, o);
    out.generations.push_back(std::move(gen));
  }
  out.best = out.generations.back().population.front();

  // The paper's genes on the same runs, and each gene along its range around the best.
  out.paper.genes = genes_of(EtaParams::paper());
  std::vector<Individual> along;
  for (std::size_t k = 0; k < kNoiseGenes; ++k) {
    const NoiseGene& gene = noise_genes()[k];
    for (int p = 0; p < o.sensitivity_points; ++p) {
      Individual i = out.best;
      i.fitness = NAN;
      i.genes[k] = gene.lo + (gene.hi - gene.lo) * p / std::max(1, o.sensitivity_points - 1);
      along.push_back(i);  // not repaired: the one gene moves, the rest stay the best's
    }
  }
  std::vector<Individual*> who{&out.paper};
  for (Individual& i : along) who.push_back(&i);
  evaluate(in, o, "sensitivity", who, engine, progress, out);
  for (std::size_t k = 0; k < kNoiseGenes; ++k) {
    // The points along the gene, and the best itself among them, in the gene's order.
    std::vector<std::pair<double, double>> points{{out.best.genes[k], out.best.fitness}};
    for (int p = 0; p < o.sensitivity_points; ++p) {
      const Individual& i = along[k * static_cast<std::size_t>(o.sensitivity_points) + p];
      points.emplace_back(i.genes[k], i.fitness);
    }
    std::stable_sort(points.begin(), points.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    SensitivityLine line{noise_genes()[k].name, {}, {}};
    for (const auto& [value, fitness] : points) {
      line.values.push_back(value);
      line.fitness.push_back(fitness);
    }
    out.sensitivity.push_back(std::move(line));
  }
  if (out.run_jobs > 0) out.mean_run_wall_s /= out.run_jobs;
  // The full search: 20 + 49 x 18 evaluations (the elite is not evaluated again) of 3 runs of
  // 240 s, at the measured wall time per simulated second.
  const TuneNoiseOptions full;
  const double evaluations =
      full.population + (full.generations - 1.0) * (full.population - full.elite);
  const double per_sim_second = out.mean_run_wall_s / o.duration;
  out.full_search_core_hours = evaluations * full.runs * full.duration * per_sim_second / 3600.0;
  return out;
}

std::string tune_noise_markdown(const TuneNoiseResults& r) {
  const TuneNoiseOptions& o = r.options;
  char buf[512];
  std::string md = "# sensegraph tune-noise: the genetic algorithm for eta(v) (Sec. III-C)\n\n";
  std::snprintf(buf, sizeof buf,
                "Search%s: population %d, %d generations, elite %d, tournaments of %d, BLX-%.2g "
                "crossover (rate %.2g), Gaussian mutation (%.2g of the range, rate %.2g per gene), "
                "seed %llu. Fitness: mean forward progress of %d replay(s) of %.0f s through the "
                "graph on rough terrain with the noise (seeds %llu-%llu, the same for every "
                "individual).\n\n",
                o.quick ? " (--quick)" : "", o.population, o.generations, o.elite, o.tournament,
                o.blend, o.crossover_rate, o.mutation_sigma, o.mutation_rate,
                static_cast<unsigned long long>(o.seed), o.runs, o.duration,
                static_cast<unsigned long long>(o.first_run_seed),
                static_cast<unsigned long long>(o.first_run_seed + o.runs - 1));
  md += buf;
  if (!r.record_ok) return md + "Recording the graph failed: " + r.record_error + "\n";
  md += "| gene | bounds | best | the paper's |\n|---|---|---|---|\n";
  for (std::size_t k = 0; k < kNoiseGenes; ++k) {
    const NoiseGene& g = noise_genes()[k];
    std::snprintf(buf, sizeof buf, "| %s (%s) | [%g, %g] | %.4g | %.4g |\n", g.name, g.unit, g.lo,
                  g.hi, r.best.genes[k], r.paper.genes[k]);
    md += buf;
  }
  std::snprintf(buf, sizeof buf,
                "| **fitness** (forward, m) | | **%.3f** | %.3f |\n| mean velocity v (cm/s) | | "
                "%.2f | %.2f |\n\n",
                r.best.fitness, r.paper.fitness, r.best.mean_velocity, r.paper.mean_velocity);
  md += buf;
  md += "| generation | best fitness, m | mean fitness, m | best's v, cm/s |\n|---|---|---|---|\n";
  for (const Generation& g : r.generations) {
    std::snprintf(buf, sizeof buf, "| %d | %.3f | %.3f | %.2f |\n", g.index, g.best_fitness(),
                  g.mean_fitness(), g.population.front().mean_velocity);
    md += buf;
  }
  std::snprintf(buf, sizeof buf,
                "\nCost: %.0f replay jobs, %.1f s of wall time each on average. The full search "
                "(20 x 50, 3 runs of 240 s, the elite not re-evaluated) would take %.1f "
                "core-hours at that rate.%s\n",
                r.run_jobs, r.mean_run_wall_s, r.full_search_core_hours,
                r.resumed_from >= 0 ? " (Resumed after a checkpoint.)" : "");
  md += buf;
  if (!r.failures.empty())
    md += "\n" + std::to_string(r.failures.size()) +
          " job(s) left no result; their runs count as failed (see DIR/jobs/logs).\n";
  return md;
}

}  // namespace sg
