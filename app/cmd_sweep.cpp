// sensegraph sweep: named parameters x conditions x seeds, each cell an open-loop run and a
// graph replay (core/experiment/sweep.h); resumable. The robustness study's tool
// (docs/robustness.md).
#include <charconv>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/engine_options.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/sweep.h"
#include "core/robot/robot_loader.h"
#include "core/sim/condition.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "render/sweep_figure.h"

namespace sg {

namespace {

const char* kCommand = "sensegraph sweep";
const char* kPaperConditions = "flat;friction=0.1;mass=0.5;slope=20;rough";

const std::vector<OptionSpec> kOptions = with_engine_options({
    {"param", true, "NAME=V1,V2,...", "a parameter and its values (repeatable; see --list)", true},
    {"conditions", true, "C1;C2;...",
     std::string("conditions, ';'-separated (default: the paper's ") + kPaperConditions + ")"},
    {"seeds", true, "A..B|S1,S2,...", "seeds (default 1..5: the study's training seeds)"},
    {"duration", true, "S", "seconds per run (default 240)"},
    {"list", false, "", "print the parameters with their defaults and units, and exit"},
    study_option::out("folder for sweep.csv, sweep.json, the graphs and one file per run"),
    study_option::jobs(),
    study_option::motion(),
    study_option::robot(),
});

double parse_number(const std::string& text, const std::string& what) {
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || p != text.data() + text.size())
    throw InputError(kCommand, 0, what + ": '" + text + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = s.find(sep, begin);
    out.push_back(s.substr(begin, end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return out;
}

SweepAxis parse_axis(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(kCommand, 0, "--param: expected NAME=V1,V2,..., got '" + text + "'");
  SweepAxis axis{text.substr(0, eq), {}};
  const SweepParameter* p = find_sweep_parameter(axis.name);
  if (!p)
    throw InputError(kCommand, 0,
                     "--param: no parameter '" + axis.name + "' (sensegraph sweep --list)");
  if (p->affects == SweepAffects::Reflex)
    throw InputError(kCommand, 0,
                     "--param " + axis.name +
                         ": a gain of the reflex baseline, which a sweep does not run "
                         "(docs/future_work/tune_reflex.py tunes it)");
  for (const std::string& v : split(text.substr(eq + 1), ',')) {
    const double x = parse_number(v, "--param " + axis.name);
    if (x < p->min || x > p->max ||
        (p->whole && x != static_cast<double>(static_cast<long long>(x))))
      throw InputError(kCommand, 0,
                       "--param " + axis.name + ": " + v + " is outside its range" +
                           (p->whole ? " (whole numbers)" : ""));
    axis.values.push_back(x);
  }
  return axis;
}

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  const auto seed = [&](const std::string& s) {
    std::uint64_t v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size())
      throw InputError(kCommand, 0, "--seeds: '" + s + "' is not a seed (a whole number >= 0)");
    return v;
  };
  if (const std::size_t dots = text.find(".."); dots != std::string::npos) {
    const std::uint64_t a = seed(text.substr(0, dots)), b = seed(text.substr(dots + 2));
    if (b < a || b - a >= 10000)
      throw InputError(kCommand, 0, "--seeds: '" + text + "' is not a range A..B with A <= B");
    for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
  } else {
    for (const std::string& s : split(text, ',')) seeds.push_back(seed(s));
  }
  return seeds;
}

void print_parameters(const RobotModel& robot) {
  StudySettings defaults;
  defaults.robot = robot;
  std::printf("%-28s %-12s %-12s %s\n", "parameter", "default", "unit", "what it sets");
  for (const SweepParameter& p : sweep_parameters()) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", p.get(defaults));
    std::printf("%-28s %-12s %-12s %s\n", p.name.c_str(), value, p.unit.c_str(), p.help.c_str());
  }
}

}  // namespace

int cmd_sweep(const Arguments& argv) {
  CliArgs args("sweep", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph sweep --param NAME=V1,V2 [--param ...] [--conditions \"C1;C2\"] "
            "[--seeds A..B] [--duration S] [--jobs N] [--engine local|slurm|parallel] --out DIR",
            "Runs every combination of the parameters' values in every condition and seed:\n"
            "an open-loop run and a replay through the graph recorded with those values.\n"
            "Every recording and run is a job (DIR/jobs) on an engine: this machine's threads,\n"
            "Slurm or GNU parallel (docs/scaling.md). Each job's result is its own file, written\n"
            "atomically: a restart skips what is done. Writes DIR/sweep.csv and DIR/sweep.json "
            "(means, spreads and the\n"
            "graph/open-loop ratios per cell), then per parameter DIR/sweep_<NAME>.png and .svg\n"
            "(the velocity ratio against its values, a line per condition).",
            kOptions)
            .c_str());
    return 0;
  }
  if (args.has("list")) {
    print_parameters(load_robot(args.get("robot", builtin_robot_path())));
    return 0;
  }
  SweepSpec spec;
  for (const std::string& p : args.all("param")) spec.axes.push_back(parse_axis(p));
  for (std::size_t a = 0; a < spec.axes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (spec.axes[a].name == spec.axes[b].name)
        throw InputError(kCommand, 0, "--param " + spec.axes[a].name + " given twice");
  for (const std::string& c : split(args.get("conditions", kPaperConditions), ';')) {
    Condition::parse(c, "--conditions");  // InputError with the reason
    spec.conditions.push_back(c);
  }
  spec.seeds = parse_seeds(args.get("seeds", "1..5"));
  spec.duration = args.get_double("duration", 240);
  if (!(spec.duration > 8))
    throw InputError(kCommand, 0, "--duration must be over 8 s (v(t) starts at 2T = 8 s)");
  const StudyInputs in = parse_study_options(args, kCommand);
  const EngineOptions engine_options = parse_engine_options(args, kCommand, in.jobs);
  create_output_folder(in.out);
  const std::unique_ptr<JobEngine> engine = make_job_engine(engine_options);

  StageProgress progress("sweep");
  const SweepResults results = run_sweep(
      {in.robot_path, in.motion_path}, spec, in.out, *engine,
      [&](const std::string& s, int d, int n) { progress.update(s, d, n); },
      engine_options.dry_run);
  progress.finish();
  if (report_dry_run_or_failures(results.dry_run, results.failed_jobs, in.out)) return 0;
  write_file_atomically((in.out / "sweep.csv").string(), sweep_csv(results));
  const nlohmann::json j = sweep_json(results);
  write_file_atomically((in.out / "sweep.json").string(), j.dump(1) + "\n");
  std::printf("%-40s %-14s %9s %9s %7s %9s %9s\n", "values", "condition", "open cm/s", "graph cm/s",
              "ratio", "open m", "graph m");
  for (const nlohmann::json& s : j.at("summary")) {
    std::string values;
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s=%g", a ? "," : "", spec.axes[a].name.c_str(),
                    s.at("values")[a].get<double>());
      values += buf;
    }
    if (values.empty()) values = "defaults";
    const double ratio = s.at("v_ratio").is_null() ? 0.0 : s.at("v_ratio").get<double>();
    std::printf("%-40s %-14s %9.2f %9.2f %6.0f%% %9.2f %9.2f\n", values.c_str(),
                s.at("condition").get<std::string>().c_str(),
                s.at("open_loop_v_cm_s").at("mean").get<double>(),
                s.at("graph_v_cm_s").at("mean").get<double>(), 100 * ratio,
                s.at("open_loop_forward_m").at("mean").get<double>(),
                s.at("graph_forward_m").at("mean").get<double>());
  }
  // The figures come after sweep.csv and sweep.json: the numbers are safe on disk if drawing
  // fails. Parameter names are sweep_parameters() names ("servo.kp"), safe in a file name.
  std::printf("figures:");
  std::vector<SweepPlotData> plots = sweep_plots_from_json(j, (in.out / "sweep.json").string());
  const bool severity = plots.empty();
  if (severity) plots = severity_plots_from_json(j, (in.out / "sweep.json").string());
  for (const SweepPlotData& plot : plots) {
    const PlotImage image = sweep_ratio_plot(plot);
    const std::string stem = severity ? "sweep_severity" : "sweep_" + plot.parameter;
    write_file_atomically((in.out / (stem + ".png")).string(), image.png);
    write_file_atomically((in.out / (stem + ".svg")).string(), image.svg);
    std::printf(" %s.png %s.svg", stem.c_str(), stem.c_str());
  }
  std::fputs(
      plots.empty() ? " none (no --param, and no flat condition for severity curves)\n" : "\n",
      stdout);
  std::printf("%d runs done, %d reused, %.0f s; written to %s\n", results.runs_done,
              results.runs_reused, results.wall_time_s, in.out.string().c_str());
  return results.failed_jobs.empty() ? 0 : 1;
}

}  // namespace sg
