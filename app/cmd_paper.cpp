// sensegraph paper: the paper's experiments (Sec. III) in one command.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/engine_options.h"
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
const std::vector<OptionSpec> kOptions = with_engine_options({
    {"out", true, "DIR",
     "folder for results.md, results.json, the graph, the replay traces, the figures and the "
     "jobs (DIR/jobs)"},
    {"quick", false, "", "fewer and shorter runs (20 executions, 60 s runs, 1 seed, 3 noise runs)"},
    {"resume", false, "",
     "reuse the results in DIR/jobs of an earlier, interrupted invocation (same build)"},
    study_option::jobs(),
    study_option::motion(),
    study_option::robot(),
});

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
            "sensegraph paper [--quick] [--jobs N] [--engine local|slurm|parallel] [--resume] "
            "--out DIR",
            "Runs the paper's protocol: records the crawl's graph from open-loop executions on\n"
            "flat ground (Delta = 2), compares open-loop and graph replay for 4 minutes in\n"
            "identical conditions, friction 10 %, half weight, 20 deg slope and rough terrain,\n"
            "and with servo noise on rough terrain (30 runs each way). Writes DIR/results.md\n"
            "(our numbers beside the paper's), DIR/results.json, the graph, the replay traces\n"
            "and the paper's figures (as `sensegraph figures` draws them). Its runs are jobs\n"
            "(DIR/jobs) on an engine: this machine's threads, Slurm or GNU parallel\n"
            "(docs/scaling.md).",
            kOptions)
            .c_str());
    return 0;
  }
  const StudyInputs in = parse_study_options(args, "sensegraph paper");
  const RobotModel& robot = in.robot;
  const std::filesystem::path& out = in.out;
  const EngineOptions engine_options = parse_engine_options(args, "sensegraph paper", in.jobs);
  create_output_folder(out);
  const PaperProtocol protocol =
      args.has("quick") ? PaperProtocol::quick_version() : PaperProtocol::full();
  const std::filesystem::path work = std::filesystem::absolute(out / "jobs");
  // Without --resume, results of an earlier invocation (perhaps of another build) must not be
  // taken for this one's.
  if (!args.has("resume") && !engine_options.dry_run) std::filesystem::remove_all(work);
  const std::unique_ptr<JobEngine> engine = make_job_engine(engine_options);

  StageProgress progress("paper");
  const PaperResults results = run_paper_protocol(
      {in.robot_path, in.motion_path, work}, protocol, *engine, in.jobs,
      [&](const std::string& s, int d, int n) { progress.update(s, d, n); },
      engine_options.dry_run);
  progress.finish();
  if (results.dry_run) {
    std::printf(
        "dry run: nothing was run; the specs are in %s/specs. The baselines' stage "
        "(open-loop at the graph's tempo, the noise row's open-loop) follows once the "
        "flat replays' numbers exist.\n",
        work.string().c_str());
    return 0;
  }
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
  for (const JobFailure& f : results.failures)
    std::fprintf(stderr, "job %s left no result; its log, %s:\n%s", f.id.c_str(),
                 f.log.string().c_str(), f.last_lines.c_str());
  return results.record_ok && results.failures.empty() ? 0 : 1;
}

}  // namespace sg
