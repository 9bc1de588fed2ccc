// sensegraph disturbance-study: recovery time and damage after pushes and obstacles, open-loop
// against graph replay (issue 16, item 2; docs/future_work.md section 2).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/disturbance_study.h"
#include "core/experiment/graph_runs.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"
#include "render/line_chart.h"
#include "render/plots.h"

namespace sg {

namespace {

const char* kCommand = "sensegraph disturbance-study";

const std::vector<OptionSpec> kOptions = {
    study_option::out("folder for the tables (CSV, Markdown), the runs' JSON and the figures"),
    {"graph", true, "GRAPH",
     "the offline graph (default: recorded first, 100 executions on flat ground, seed 1, to "
     "DIR/graph.json)"},
    {"seeds", true, "N,...", "seeds (default 101,102,103,104,105)"},
    {"duration", true, "S", "seconds of motion per run (default 50)"},
    {"pushes", true, "F,...", "push forces in newtons, or none (default 0,5,10,20,40)"},
    {"push-time", true, "T", "motion time of the push, s (default 20)"},
    {"directions", true, "D,...", "push directions: back, left, right (default back,left)"},
    {"heights", true, "H,...",
     "obstacle heights in metres, or none (default 0.005,0.01,0.02,0.03,0.04)"},
    {"obstacle-at", true, "X", "metres from the start COM to the bar (default 0.3)"},
    {"from", true, "RUNS.json",
     "no runs: the tables and figures again from an earlier study's disturbance_runs.json"},
    {"base", true, "C", "condition every disturbance is combined with (default flat)"},
    {"known", true, "cycle|all",
     "known crawling states: all the graph's offline nodes (default) or its main cycle"},
    study_option::jobs(),
    study_option::motion(),
    study_option::robot(),
};

std::vector<std::string> items(const std::string& list) {
  std::vector<std::string> out;
  size_t begin = 0;
  while (true) {
    const size_t comma = list.find(',', begin);
    out.push_back(list.substr(begin, comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return out;
}

std::vector<double> numbers(const CliArgs& args, const std::string& option,
                            const std::string& fallback) {
  std::vector<double> out;
  const std::string list = args.get(option, fallback);
  // "none": a study of pushes only, or of bars only (pushes on a slope: --heights none).
  if (list == "none") return out;
  for (const std::string& t : items(list)) {
    double v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size() || t.empty() || !std::isfinite(v) || v < 0)
      throw InputError(kCommand, 0, "--" + option + ": '" + t + "' is not a non-negative number");
    out.push_back(v);
  }
  return out;
}

// Recovery time against the disturbance's size, one line per family and mode; each point
// labelled with how many runs recovered and tipped over.
PlotImage recovery_figure(const std::vector<DisturbanceSummary>& summary, bool pushes,
                          const std::string& title, const std::string& x_title) {
  LineChart chart;
  chart.title = title;
  chart.x_title = x_title;
  chart.y_title = "median recovery time (s), recovered runs; no dot: none recovered";
  std::vector<std::string> families;
  for (const DisturbanceSummary& s : summary)
    if ((s.disturbance.family != "obstacle") == pushes &&
        std::find(families.begin(), families.end(), s.disturbance.family) == families.end())
      families.push_back(s.disturbance.family);
  for (std::size_t f = 0; f < families.size(); ++f)
    for (const char* mode_name : {"open-loop", "graph"}) {
      const std::string mode = mode_name;
      ChartLine line;
      line.label = mode + (pushes ? ", " + families[f] : std::string());
      line.colour = mode == "graph" ? kGraphColour : kOpenLoopColour;
      line.dashed = f > 0;
      for (const DisturbanceSummary& s : summary) {
        if (s.disturbance.family != families[f] || s.mode != mode) continue;
        line.x.push_back(s.disturbance.x);
        line.y.push_back(s.recovered > 0 ? s.median_recovery_s : NAN);
        std::string label = std::to_string(s.recovered) + "/" + std::to_string(s.events) + " rec";
        if (s.tipped > 0) label += ", " + std::to_string(s.tipped) + " TIPPED";
        if (s.events < s.runs) label += ", " + std::to_string(s.runs - s.events) + " not reached";
        if (s.recovered > 0)
          chart.notes.push_back({s.disturbance.x, s.median_recovery_s, label, line.colour});
      }
      chart.lines.push_back(line);
    }
  chart.width = 1100;
  chart.height = 560;
  return line_chart(chart);
}

void write_figure(const PlotImage& image, const std::filesystem::path& stem) {
  write_file_atomically(stem.string() + ".png", image.png);
  write_file_atomically(stem.string() + ".svg", image.svg);
}

}  // namespace

int cmd_disturbance_study(const Arguments& argv) {
  CliArgs args("disturbance-study", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph disturbance-study [--graph GRAPH] [--seeds N,...] [--pushes F,...] "
            "[--heights H,...] --out DIR",
            "Recovery time and damage after a push on the torso (condition push=F@T:DIR) and\n"
            "after a bar across the path (obstacle=H@X), open-loop against graph replay, per\n"
            "seed. Recovery: from the end of the push, or the first touch of the bar, until the\n"
            "encoders and FSRs are within Delta of an offline node of the graph for a majority\n"
            "of one period (the graph as a ruler for both modes). Writes\n"
            "DIR/disturbance_runs.csv, disturbance_summary.csv, disturbance_summary.md,\n"
            "disturbance_runs.json and the figures recovery_push.png/.svg and\n"
            "recovery_obstacle.png/.svg.",
            kOptions)
            .c_str());
    return 0;
  }
  const StudyInputs in = parse_study_options(args, kCommand);
  DisturbanceStudySpec spec;
  spec.push_forces = numbers(args, "pushes", "0,5,10,20,40");
  spec.push_time = args.get_double("push-time", 20);
  spec.push_directions = items(args.get("directions", "back,left"));
  spec.obstacle_heights = numbers(args, "heights", "0.005,0.01,0.02,0.03,0.04");
  spec.obstacle_distance = args.get_double("obstacle-at", 0.3);
  spec.base_condition = args.get("base", "flat");
  spec.duration = args.get_double("duration", 50);
  const std::string known = args.get("known", "all");
  if (known != "cycle" && known != "all")
    throw InputError(kCommand, 0, "--known must be cycle or all, got '" + known + "'");
  spec.all_nodes_known = known == "all";
  if (!(spec.duration > 0)) throw InputError(kCommand, 0, "--duration must be positive");
  spec.seeds.clear();
  for (const double s : numbers(args, "seeds", "101,102,103,104,105")) {
    if (s != std::floor(s)) throw InputError(kCommand, 0, "--seeds must be whole numbers");
    spec.seeds.push_back(static_cast<std::uint64_t>(s));
  }
  // Every condition through the parser before anything runs (its reason, under --pushes...).
  try {
    (void)disturbance_cases(spec);
  } catch (const InputError& e) {
    throw InputError(kCommand, 0, std::string("a disturbance does not parse: ") + e.what());
  }
  std::vector<DisturbanceRun> runs;
  if (args.has("from")) {
    const std::string path = args.get("from");
    try {
      for (const nlohmann::json& r : nlohmann::json::parse(read_input_file(path))) {
        const RunResult run = RunResult::from_json(r.at("run"));
        runs.push_back({{r.at("family").get<std::string>(), r.at("x").get<double>(), run.condition},
                        r.at("mode").get<std::string>(),
                        run});
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path, 0, std::string("not a disturbance_runs.json: ") + e.what());
    }
    create_output_folder(in.out);
  }
  std::optional<MotionGraph> loaded;
  if (args.has("graph") && !args.has("from"))
    loaded.emplace(
        load_graph_for_robot(args.get("graph"), in.robot.joint_names(), in.robot.fsr_names()));
  if (!args.has("from")) create_output_folder(in.out);
  if (!loaded && !args.has("from")) {
    std::printf("recording the graph (100 executions, flat, seed 1)...\n");
    RecordOptions record;
    RecordResult r = record_graph(in.robot, in.motion, Condition{}, SimConfig{}, record);
    if (!r.ok) {
      std::fprintf(stderr, "%s: the recording failed: %s\n", kCommand, r.error.c_str());
      return 1;
    }
    save_graph(*r.graph, (in.out / "graph.json").string());
    loaded.emplace(std::move(*r.graph));
  }
  if (!args.has("from")) {
    const MotionGraph graph = prune_unless_pruned(*loaded);
    ProgressBar bar("disturbance-study");
    runs = run_disturbance_study(in.robot, in.motion, graph, spec, in.jobs,
                                 [&](int done, int total) { bar.update(double(done) / total); });
    bar.finish();
  }
  const std::vector<DisturbanceSummary> summary = summarise(runs);
  write_file_atomically((in.out / "disturbance_runs.csv").string(), disturbance_runs_csv(runs));
  write_file_atomically((in.out / "disturbance_summary.csv").string(),
                        disturbance_summary_csv(summary));
  const std::string md = disturbance_summary_markdown(summary);
  write_file_atomically((in.out / "disturbance_summary.md").string(), md);
  nlohmann::json all = nlohmann::json::array();
  for (const DisturbanceRun& r : runs)
    all.push_back({{"family", r.disturbance.family},
                   {"x", r.disturbance.x},
                   {"mode", r.mode},
                   {"run", r.run.to_json()}});
  write_file_atomically((in.out / "disturbance_runs.json").string(), all.dump(1) + "\n");
  // A figure per family the study has (a study can be of pushes only, or of bars only), its
  // title naming the base condition when it is not flat ground.
  const auto has_family = [&](bool push) {
    for (const DisturbanceSummary& s : summary)
      if ((s.disturbance.family != "obstacle") == push) return true;
    return false;
  };
  std::string on_base;
  if (spec.base_condition != "flat" && !spec.base_condition.empty()) {
    on_base = ", on ";
    on_base += spec.base_condition;
  }
  if (has_family(true)) {
    std::string push_title = "Recovery after a push on the torso at t = ";
    push_title += std::to_string(static_cast<int>(spec.push_time));
    push_title += " s (100 ms)";
    push_title += on_base;
    write_figure(recovery_figure(summary, true, push_title, "push force (N)"),
                 in.out / "recovery_push");
  }
  if (has_family(false)) {
    std::string bar_title = "Recovery after touching a bar ";
    bar_title += std::to_string(static_cast<int>(std::lround(100 * spec.obstacle_distance)));
    bar_title += " cm ahead";
    bar_title += on_base;
    write_figure(recovery_figure(summary, false, bar_title, "bar height (cm)"),
                 in.out / "recovery_obstacle");
  }
  std::printf("%s\nwritten to %s\n", md.c_str(), in.out.string().c_str());
  return 0;
}

}  // namespace sg
