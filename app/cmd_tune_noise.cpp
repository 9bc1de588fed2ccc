// sensegraph tune-noise: the paper's genetic algorithm for the servo noise eta(v) (Sec. III-C),
// each generation's evaluations a stage of jobs on an engine (core/experiment/noise_tuning.h).
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/engine_options.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/noise_tuning.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "render/tune_noise_figures.h"

namespace sg {

namespace {

const char* kCommand = "sensegraph tune-noise";

const std::vector<OptionSpec> kOptions = with_engine_options({
    {"out", true, "DIR",
     "folder for tune_noise.md, tune_noise.json, the figures, the checkpoints "
     "(DIR/generations) and the jobs (DIR/jobs); a search there resumes"},
    {"quick", false, "", "6 individuals, 3 generations, one 30 s run each (CI, a first look)"},
    {"population", true, "N", "individuals per generation (default 20, the paper's)"},
    {"generations", true, "N", "generations (default 50, the paper's)"},
    {"runs", true, "N", "replays per evaluation (default 3)"},
    {"duration", true, "S", "seconds per replay (default 240)"},
    {"seed", true, "N", "the search's random seed (default 1)"},
    study_option::jobs(),
    study_option::motion(),
    study_option::robot(),
});

nlohmann::json results_json(const TuneNoiseResults& r) {
  const auto number = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  const auto individual = [&](const Individual& i) {
    nlohmann::json genes;
    for (std::size_t k = 0; k < kNoiseGenes; ++k) genes[noise_genes()[k].name] = i.genes[k];
    return nlohmann::json{{"genes", genes},
                          {"fitness_m", number(i.fitness)},
                          {"mean_velocity_cm_s", number(i.mean_velocity)},
                          {"failed_runs", i.failed_runs}};
  };
  nlohmann::json generations = nlohmann::json::array();
  for (const Generation& g : r.generations)
    generations.push_back({{"generation", g.index},
                           {"best_fitness_m", number(g.best_fitness())},
                           {"mean_fitness_m", number(g.mean_fitness())},
                           {"best", individual(g.population.front())}});
  nlohmann::json sensitivity = nlohmann::json::array();
  for (const SensitivityLine& s : r.sensitivity) {
    nlohmann::json f = nlohmann::json::array();
    for (double v : s.fitness) f.push_back(number(v));
    sensitivity.push_back({{"gene", s.gene}, {"values", s.values}, {"fitness_m", f}});
  }
  const TuneNoiseOptions& o = r.options;
  return {{"options",
           {{"population", o.population},
            {"generations", o.generations},
            {"runs", o.runs},
            {"duration_s", o.duration},
            {"elite", o.elite},
            {"tournament", o.tournament},
            {"crossover_rate", o.crossover_rate},
            {"blend", o.blend},
            {"mutation_rate", o.mutation_rate},
            {"mutation_sigma", o.mutation_sigma},
            {"seed", o.seed},
            {"first_run_seed", o.first_run_seed},
            {"quick", o.quick}}},
          {"best", individual(r.best)},
          {"paper", individual(r.paper)},
          {"generations", generations},
          {"sensitivity", sensitivity},
          {"execution",
           {{"resumed_from_generation", r.resumed_from},
            {"replay_jobs", r.run_jobs},
            {"mean_replay_wall_s", r.mean_run_wall_s},
            {"full_search_core_hours", r.full_search_core_hours},
            {"failed_jobs", r.failures.size()}}}};
}

}  // namespace

int cmd_tune_noise(const Arguments& argv) {
  CliArgs args("tune-noise", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help("sensegraph tune-noise [--quick] [--engine local|slurm|parallel] --out DIR",
                    "The paper's genetic algorithm for the servo noise eta(v) (Sec. III-C):\n"
                    "population 20, 50 generations, genes alpha, beta, gamma, v_alpha, v_beta,\n"
                    "v_gamma; fitness the forward progress of replays through the graph on rough\n"
                    "terrain with the noise. Checkpointed each generation: run it again with the\n"
                    "same --out to resume. Writes DIR/tune_noise.md and .json, the fitness per\n"
                    "generation and the fitness along each gene (PNG, SVG).",
                    kOptions)
            .c_str());
    return 0;
  }
  TuneNoiseOptions o = args.has("quick") ? TuneNoiseOptions::quick_version() : TuneNoiseOptions{};
  const auto count = [&](const char* name, int fallback, int min) {
    const std::uint64_t v = args.get_uint(name, static_cast<std::uint64_t>(fallback));
    if (v < static_cast<std::uint64_t>(min) || v > 100000)
      throw InputError(
          kCommand, 0,
          std::string("--") + name + " must be in [" + std::to_string(min) + ", 100000]");
    return static_cast<int>(v);
  };
  o.population = count("population", o.population, 2);
  o.generations = count("generations", o.generations, 1);
  o.runs = count("runs", o.runs, 1);
  o.duration = args.get_double("duration", o.duration);
  if (!(o.duration > 8))
    throw InputError(kCommand, 0, "--duration must be over 8 s (v(t) starts at 2T = 8 s)");
  o.seed = args.get_uint("seed", o.seed);
  if (o.elite >= o.population) o.elite = o.population - 1;
  const StudyInputs in = parse_study_options(args, kCommand);
  const EngineOptions engine_options = parse_engine_options(args, kCommand, in.jobs);
  if (engine_options.dry_run)
    throw InputError(kCommand, 0,
                     "--dry-run: each generation depends on the last one's results, so there is "
                     "no list of jobs to show in advance");
  create_output_folder(in.out);
  const std::unique_ptr<JobEngine> engine = make_job_engine(engine_options);

  StageProgress progress("tune-noise");
  const TuneNoiseResults r =
      run_tune_noise({in.robot_path, in.motion_path, std::filesystem::absolute(in.out)}, o, *engine,
                     [&](const std::string& s, int d, int n) { progress.update(s, d, n); });
  progress.finish();
  const std::string md = tune_noise_markdown(r);
  write_file_atomically((in.out / "tune_noise.md").string(), md);
  write_file_atomically((in.out / "tune_noise.json").string(), results_json(r).dump(1) + "\n");
  std::printf("%s\n", md.c_str());
  if (!r.record_ok) return 1;
  for (const auto& [name, image] :
       {std::pair{"tune_noise_fitness", tune_noise_fitness_plot(r)},
        std::pair{"tune_noise_sensitivity", tune_noise_sensitivity_plot(r)}}) {
    write_file_atomically((in.out / (std::string(name) + ".png")).string(), image.png);
    write_file_atomically((in.out / (std::string(name) + ".svg")).string(), image.svg);
  }
  std::printf("figures: tune_noise_fitness.png .svg, tune_noise_sensitivity.png .svg in %s\n",
              in.out.string().c_str());
  return r.failures.empty() ? 0 : 1;
}

}  // namespace sg
