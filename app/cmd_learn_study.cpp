// sensegraph learn-study: online learning without forgetting (issue 16, item 1; Sec. IV).
// Episodes of learning replay in a row on each condition and seed, then the forgetting check
// on flat ground; the table, the runs as CSV and the figure of docs/future_work.md.
#include <cmath>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/learn_options.h"
#include "app/progress_bar.h"
#include "app/study_options.h"
#include "core/experiment/online_learning_study.h"
#include "core/graph/graph_file.h"
#include "core/graph/online_learning.h"
#include "core/sim/condition.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "render/line_chart.h"

namespace sg {

namespace {

const char* kLearnCommand = "sensegraph learn-study";

const std::vector<OptionSpec> kOptions = {
    {"graph", true, "GRAPH", "the offline graph, full (not pruned): `sensegraph record` writes it"},
    study_option::out("folder for online_learning.md, .csv, .png and .svg"),
    {"condition", true, "C",
     "a condition to learn on; repeat for several (default friction=0.1, slope=20, rough)"},
    {"check", true, "C", "where forgetting is looked for (default flat)"},
    {"seeds", true, "N", "seeds per condition (default 5)"},
    {"first-seed", true, "S", "the first seed (default 101; choose parameters on 1-5)"},
    {"episodes", true, "N", "learning replays in a row per condition and seed (default 10)"},
    {"duration", true, "S", "seconds per episode (default 60)"},
    learn_option::rule(),
    learn_option::cap(),
    study_option::jobs(),
    study_option::robot(),
};

constexpr unsigned kConditionColours[] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0x8c564b};

// Mean velocity per episode per condition, and the forgetting check beside the episodes.
PlotImage learn_study_figure(const LearnStudy& study) {
  const LearnStudyOptions& o = study.options;
  LineChart chart;
  chart.title = "Online learning: mean v per episode (mean of " + std::to_string(o.seeds.size()) +
                " seeds); at the right, each learnt graph on " + o.check_condition;
  chart.x_title = "episode (" + std::to_string(static_cast<int>(o.duration)) +
                  " s each); x = " + std::to_string(o.episodes + 2) + ": replay on " +
                  o.check_condition;
  chart.y_title = "mean velocity v (cm/s)";
  const double check_x = o.episodes + 2;
  for (std::size_t c = 0; c < o.conditions.size(); ++c) {
    ChartLine line{"learning on " + o.conditions[c], {}, {}, kConditionColours[c % 5], false};
    ChartLine check{
        o.conditions[c] + " graph on " + o.check_condition, {}, {}, kConditionColours[c % 5], true};
    for (int k = 0; k < o.episodes; ++k) {
      double sum = 0;
      int n = 0;
      for (const LearnChain& chain : study.chains)
        if (chain.condition == o.conditions[c])
          sum += chain.episodes[static_cast<std::size_t>(k)].velocity_cm_s, ++n;
      line.x.push_back(k + 1);
      line.y.push_back(n > 0 ? sum / n : NAN);
    }
    double sum = 0;
    int n = 0;
    for (const LearnChain& chain : study.chains)
      if (chain.condition == o.conditions[c]) sum += chain.check.velocity_cm_s, ++n;
    // From the last episode to the check, dashed: the same graph, another floor.
    check.x = {static_cast<double>(o.episodes), check_x};
    check.y = {line.y.back(), n > 0 ? sum / n : NAN};
    chart.lines.push_back(std::move(line));
    chart.lines.push_back(std::move(check));
  }
  double sum = 0;
  for (const LearnEpisode& e : study.check_base) sum += e.velocity_cm_s;
  const double base = study.check_base.empty() ? NAN : sum / study.check_base.size();
  chart.lines.push_back(ChartLine{"offline graph on " + o.check_condition + " (not learnt)",
                                  {1, check_x},
                                  {base, base},
                                  0x7f7f7f,
                                  true});
  return line_chart(chart);
}

}  // namespace

int cmd_learn_study(const Arguments& argv) {
  CliArgs args("learn-study", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph learn-study --graph GRAPH --out DIR [--condition C]... [--seeds N] "
            "[--first-seed S] [--episodes N] [--duration S] [--learn-rule RULE] [--online-cap CAP]",
            "Online learning without forgetting (paper Sec. IV): on each condition and seed,\n"
            "episodes of learning replay in a row (`replay --learn`: the full graph, plus the\n"
            "states and transitions met online), each playing the graph learnt so far; then\n"
            "each learnt graph, and the offline one, replayed on flat ground. Writes\n"
            "DIR/online_learning.md (table), .csv (every run) and .png/.svg (figure).",
            kOptions)
            .c_str());
    return 0;
  }
  const StudyInputs in = parse_study_options(args, kLearnCommand);
  LearnStudyOptions options;
  if (args.has("condition")) {
    options.conditions = args.all("condition");
    for (const std::string& c : options.conditions) Condition::parse(c, "--condition");
  }
  options.check_condition = args.get("check", "flat");
  Condition::parse(options.check_condition, "--check");
  const std::uint64_t seeds = args.get_uint("seeds", 5);
  if (seeds < 1 || seeds > 100) throw InputError(kLearnCommand, 0, "--seeds must be 1 to 100");
  const std::uint64_t first_seed = args.get_uint("first-seed", 101);
  options.seeds.clear();
  for (std::uint64_t s = 0; s < seeds; ++s) options.seeds.push_back(first_seed + s);
  const std::uint64_t episodes = args.get_uint("episodes", 10);
  if (episodes < 1 || episodes > 1000)
    throw InputError(kLearnCommand, 0, "--episodes must be 1 to 1000");
  options.episodes = static_cast<int>(episodes);
  options.duration = args.get_double("duration", 60);
  if (!(options.duration > 0) || !std::isfinite(options.duration))
    throw InputError(kLearnCommand, 0, "--duration must be positive");
  options.online_share_cap = parse_online_cap(args, kLearnCommand);
  options.rule = parse_learn_rule(args, kLearnCommand);
  options.threads = in.jobs;
  std::mutex print_lock;
  options.on_chain = [&](const LearnChain& chain) {
    std::ostringstream line;
    line << chain.condition << " seed " << chain.seed << ": v";
    for (const LearnEpisode& e : chain.episodes) line << " " << e.velocity_cm_s;
    line << "; on " << options.check_condition << " " << chain.check.velocity_cm_s << "\n";
    const std::lock_guard lock(print_lock);
    std::fputs(line.str().c_str(), stderr);
  };
  if (!args.has("graph")) throw InputError(kLearnCommand, 0, "--graph GRAPH is required");
  const MotionGraph offline =
      load_graph_for_robot(args.get("graph"), in.robot.joint_names(), in.robot.fsr_names());
  if (offline.metadata().pruned)
    throw InputError(args.get("graph"), 0,
                     "a pruned graph: online learning replays the full graph (record one)");
  if (offline.metadata().online_episodes > 0 && offline.metadata().online_rule != options.rule)
    throw InputError(kLearnCommand, 0,
                     std::string("--learn-rule: the graph was learnt with rule ") +
                         std::string(learn_rule_name(offline.metadata().online_rule)));
  create_output_folder(in.out);

  ProgressBar bar("learn-study");
  const LearnStudy study = run_learn_study(
      in.robot, offline, options, [&](int done, int total) { bar.update(double(done) / total); });
  bar.finish();
  const std::string md = learn_study_markdown(study);
  write_file_atomically((in.out / "online_learning.md").string(), md);
  write_file_atomically((in.out / "online_learning.csv").string(), learn_study_csv(study));
  const PlotImage figure = learn_study_figure(study);
  write_file_atomically((in.out / "online_learning.png").string(), figure.png);
  write_file_atomically((in.out / "online_learning.svg").string(), figure.svg);
  std::printf("%s\nwritten to %s\n", md.c_str(), in.out.string().c_str());
  return 0;
}

}  // namespace sg
