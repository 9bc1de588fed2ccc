// sensegraph noise-study: the crawl's graph recorded and replayed under real sensors' noise
// (issue 16, item 3; core/experiment/sensor_noise_study.h), its table and figures.
#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/engine_options.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/sensor_noise_study.h"
#include "core/sim/condition.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "render/sensor_noise_figures.h"

namespace sg {

namespace {

const char* kCommand = "sensegraph noise-study";

const std::vector<OptionSpec> kOptions = with_engine_options({
    {"levels", true, "L1,L2,...",
     "sensor noise levels S (times the stated sigmas) and 'exact' for no sensor_noise key "
     "(default exact,0,0.25,0.5,1,2,4)"},
    {"conditions", true, "C1;C2", "where the replays run, ';'-separated (default flat;slope=20)"},
    {"seeds", true, "N", "replays and open-loop runs per condition (default 5)"},
    {"first-seed", true, "N", "their first seed (default 101: seeds nothing was chosen on)"},
    {"duration", true, "S", "seconds per run (default 60)"},
    {"executions", true, "N", "periods recorded into each graph (default 100, the paper's)"},
    {"figures", true, "DIR", "also write the PNG figures there (e.g. docs/future_work)"},
    study_option::out("folder for noise_study.md, noise_study.json, figures, graphs and jobs"),
    study_option::jobs(),
    study_option::motion(),
    study_option::robot(),
});

std::vector<std::optional<double>> parse_levels(const std::string& text) {
  std::vector<std::optional<double>> levels;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item == "exact") {
      levels.emplace_back();
      continue;
    }
    double v = 0;
    const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || p != item.data() + item.size() || !(v >= 0) || v > 10)
      throw InputError(kCommand, 0,
                       "--levels: '" + item + "' is neither 'exact' nor a number in [0, 10]");
    levels.emplace_back(v);
  }
  if (levels.empty()) throw InputError(kCommand, 0, "--levels: no level");
  return levels;
}

void write_figure(const PlotImage& image, const std::filesystem::path& dir, const std::string& stem,
                  bool svg) {
  write_file_atomically((dir / (stem + ".png")).string(), image.png);
  if (svg) write_file_atomically((dir / (stem + ".svg")).string(), image.svg);
}

}  // namespace

int cmd_noise_study(const Arguments& argv) {
  CliArgs args("noise-study", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph noise-study [--levels exact,0,0.5,1] [--conditions \"flat;slope=20\"] "
            "[--seeds N] [--duration S] [--jobs N] [--figures DIR] --out DIR",
            "Real sensor noise (issue 16, item 3; docs/future_work.md, 3). Per noise level the\n"
            "crawl's graph is recorded under condition sensor_noise=S as the paper protocol\n"
            "records it (flat, one continuous run of --executions periods, seed 1) and replayed\n"
            "under the same noise on each condition, seeds first-seed on; the open-loop baseline\n"
            "reads no sensor and runs once per condition and seed. One open-loop run per level\n"
            "(flat, seed 1, 20 periods) measures the spread of repeated readings of one state\n"
            "against the normaliser's 3 sigma. Writes DIR/noise_study.md (the table),\n"
            "DIR/noise_study.json and the figures sensor_noise.png (graph size),\n"
            "sensor_noise_gain.png and sensor_noise_spread.png (and .svg). Resumable.",
            kOptions)
            .c_str());
    return 0;
  }
  SensorNoiseStudySpec spec;
  spec.levels = parse_levels(args.get("levels", "exact,0,0.25,0.5,1,2,4"));
  spec.conditions.clear();
  std::istringstream conditions(args.get("conditions", "flat;slope=20"));
  for (std::string c; std::getline(conditions, c, ';');) {
    if (Condition::parse(c, "--conditions").sensor_noise)
      throw InputError("--conditions", 0, "'" + c + "' has its own sensor_noise: --levels sets it");
    spec.conditions.push_back(c);
  }
  if (spec.conditions.empty()) throw InputError("--conditions", 0, "no condition");
  const std::uint64_t seeds = args.get_uint("seeds", 5), first = args.get_uint("first-seed", 101);
  if (seeds < 1 || seeds > 1000) throw InputError(kCommand, 0, "--seeds must be in 1..1000");
  spec.seeds.clear();
  for (std::uint64_t s = 0; s < seeds; ++s) spec.seeds.push_back(first + s);
  spec.duration = args.get_double("duration", 60);
  if (!(spec.duration > 8))
    throw InputError(kCommand, 0, "--duration must be over 8 s (v(t) starts at 2T = 8 s)");
  const std::uint64_t executions = args.get_uint("executions", 100);
  if (executions < 1 || executions > 10000)
    throw InputError(kCommand, 0, "--executions must be in 1..10000");
  spec.record_executions = static_cast<int>(executions);
  const StudyInputs in = parse_study_options(args, kCommand);
  if (!in.motion.loop) throw InputError(in.motion_path, 0, "noise-study needs a looping motion");
  const EngineOptions engine_options = parse_engine_options(args, kCommand, in.jobs);
  create_output_folder(in.out);
  const std::filesystem::path figures = args.get("figures", in.out.string());
  if (args.has("figures")) create_output_folder(figures);
  const std::unique_ptr<JobEngine> engine = make_job_engine(engine_options);

  StageProgress progress("noise-study");
  const SensorNoiseStudyResults results = run_sensor_noise_study(
      {in.robot_path, in.motion_path}, in.robot, in.motion, spec, in.out, *engine,
      [&](const std::string& s, int d, int n) { progress.update(s, d, n); },
      engine_options.dry_run);
  progress.finish();
  if (report_dry_run_or_failures(results.dry_run, results.failed_jobs, in.out)) return 0;
  const std::string table = sensor_noise_table(results);
  write_file_atomically((in.out / "noise_study.md").string(), table);
  write_file_atomically((in.out / "noise_study.json").string(),
                        sensor_noise_json(results).dump(1) + "\n");
  std::fputs(table.c_str(), stdout);
  // After the numbers: they are safe on disk if drawing fails.
  const bool elsewhere = figures != in.out;
  for (const auto& [stem, image] :
       {std::pair{"sensor_noise", sensor_noise_size_plot(results)},
        std::pair{"sensor_noise_gain", sensor_noise_gain_plot(results)},
        std::pair{"sensor_noise_spread", sensor_noise_spread_plot(results)}}) {
    write_figure(image, in.out, stem, true);
    if (elsewhere) write_figure(image, figures, stem, false);
  }
  std::printf("%d jobs done, %d reused, %.0f s; written to %s\n", results.jobs_ran,
              results.jobs_reused, results.wall_time_s, in.out.string().c_str());
  return results.failed_jobs.empty() ? 0 : 1;
}

}  // namespace sg
