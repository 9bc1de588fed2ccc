// sensegraph paper: the paper's experiments (Sec. III) in one command.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/paper_protocol.h"
#include "core/experiment/paper_report.h"
#include "core/experiment/parallel_runs.h"
#include "core/graph/graph_file.h"
#include "core/robot/robot_loader.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"
#include "render/decision_shares.h"
#include "render/paper_figures.h"
#include "render/posture_thumbnails.h"
#include "render/velocity_results.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    {"out", true, "DIR",
     "folder for results.md, results.json, the graph, the replay traces and the figures"},
    {"quick", false, "", "fewer and shorter runs (20 executions, 60 s runs, 1 seed, 3 noise runs)"},
    study_option::jobs(),
    study_option::motion(),
    study_option::robot(),
};

std::string file_name_for(const std::string& condition) {
  std::string s = condition;
  for (char& c : s)
    if (c == '=' || c == ':' || c == ',') c = '_';
  return s;
}
}  // namespace

int cmd_paper(const Arguments& argv) {
  CliArgs args("paper", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph paper [--quick] [--jobs N] --out DIR",
            "Runs the paper's protocol: records the crawl's graph from open-loop executions on\n"
            "flat ground (Delta = 2), compares open-loop and graph replay for 4 minutes in\n"
            "identical conditions, friction 10 %, half weight, 20 deg slope and rough terrain,\n"
            "and with servo noise on rough terrain (30 runs each way). Writes DIR/results.md\n"
            "(our numbers beside the paper's), DIR/results.json, the graph, the replay traces\n"
            "and the paper's figures (as `sensegraph figures` draws them).",
            kOptions)
            .c_str());
    return 0;
  }
  const StudyInputs in = parse_study_options(args, "sensegraph paper");
  const RobotModel& robot = in.robot;
  const Motion& motion = in.motion;
  const int jobs = in.jobs;
  const std::filesystem::path& out = in.out;
  create_output_folder(out);
  const PaperProtocol protocol =
      args.has("quick") ? PaperProtocol::quick_version() : PaperProtocol::full();

  std::string stage;
  std::unique_ptr<ProgressBar> bar;
  const PaperResults results =
      run_paper_protocol(robot, motion, protocol, jobs, [&](const std::string& s, int d, int n) {
        if (s != stage) {
          if (bar) bar->finish();
          stage = s;
          bar = std::make_unique<ProgressBar>("paper: " + s);
        }
        bar->update(static_cast<double>(d) / n);
      });
  if (bar) bar->finish();
  const std::string md = paper_results_markdown(results);
  write_file_atomically((out / "results.md").string(), md);
  const nlohmann::json results_json = paper_results_json(results);
  write_file_atomically((out / "results.json").string(), results_json.dump(2) + "\n");
  save_graph(*results.graph, (out / "graph.json").string());
  if (results.pruned) save_graph(*results.pruned, (out / "graph_pruned.json").string());
  for (size_t i = 0; i < results.traces.size() && i < results.conditions.size(); ++i)
    save_graph(
        *results.traces[i],
        (out / ("trace_" + file_name_for(results.conditions[i].condition) + ".json")).string());
  std::printf("%s\nwritten to %s\n", md.c_str(), out.string().c_str());
  if (results.graph && results.graph->node_count() > 0) {
    // The figures come last: results.md/json, the graph and the traces are already safe on
    // disk if drawing fails.
    std::vector<ConditionTrace> traces;
    for (size_t i = 0; i < results.traces.size() && i < results.conditions.size(); ++i)
      if (results.traces[i])
        traces.push_back({results.conditions[i].condition, results.traces[i].get()});
    const std::string results_path = (out / "results.json").string();
    const VelocityResults velocities = velocity_results_from_json(results_json, results_path);
    const std::vector<DecisionShares> decisions =
        decision_shares_from_results(results_json, results_path);
    const std::vector<std::string> figures =
        write_paper_figures(out.string(), *results.graph, traces, &velocities, &decisions, {},
                            rendered_postures(*results.graph, robot, posture_folder(out.string())));
    std::printf("figures (%zu files):", figures.size());
    for (const std::string& f : figures)
      std::printf(" %s", std::filesystem::path(f).filename().string().c_str());
    std::printf("\n");
  }
  return results.record_ok ? 0 : 1;
}

}  // namespace sg
