// sensegraph replay: the motion reproduced through its graph (Sec. II-B).
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/learn_options.h"
#include "app/progress_bar.h"
#include "app/sim_options.h"
#include "core/experiment/decision_log.h"
#include "core/experiment/graph_runs.h"
#include "core/experiment/online_learning_study.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "core/graph/online_learning.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    sim_option::graph(),
    sim_option::condition(
        "environment: flat, friction=F, mass=M, slope=DEG, rough[:SEED], roughness=S, noise, "
        "sensor_noise=S, push=F@T[:DIR], obstacle=H@X"),
    sim_option::duration("seconds to replay (default 240)"),
    sim_option::seed(),
    sim_option::noise(),
    {"json", true, "OUT", "write the result as JSON (written atomically)"},
    {"series", false, "", "include the v(t), COM, torso roll and heading series in the JSON"},
    {"decisions", true, "OUT.csv",
     "write every decision (branch, distance, the channel that set it, t*) as CSV (atomically)"},
    {"trace", true, "GRAPH",
     "write the replay's trace graph (offline nodes + online-only states, Fig. 4)"},
    {"learn", false, "",
     "online learning (Sec. IV): replay the full graph (no pruning) and add the states, edges "
     "and weights met online; needs --out"},
    {"out", true, "GRAPH2", "with --learn: the learnt graph (written atomically)"},
    {"episodes", true, "N",
     "with --learn: replays in a row, each playing the graph learnt so far (default 1)"},
    learn_option::rule(),
    learn_option::cap(),
    sim_option::iterations(),
    sim_option::robot(),
    sim_option::package_path(),
};

// --learn, --out, --episodes, --learn-rule, --online-cap, checked before anything runs.
struct LearnInputs {
  bool learn = false;
  std::string out;
  int episodes = 1;
  double cap = kDefaultOnlineShareCap;
  LearnRule rule = LearnRule::Count;
};

LearnInputs parse_learn_options(const CliArgs& args) {
  const char* command = "sensegraph replay";
  LearnInputs in;
  in.learn = args.has("learn");
  if (!in.learn) {
    for (const char* o : {"out", "episodes", "learn-rule"})
      if (args.has(o)) throw InputError(command, 0, std::string("--") + o + " needs --learn");
  } else {
    if (!args.has("out")) throw InputError(command, 0, "--learn needs --out GRAPH2");
    in.out = args.get("out");
    if (in.out.empty()) throw InputError(command, 0, "--out: the file name is empty");
    for (const char* o : {"trace", "decisions", "json", "series"})
      if (args.has(o))
        throw InputError(command, 0, std::string("--") + o + " is not kept by --learn");
  }
  const std::uint64_t episodes = args.get_uint("episodes", 1);
  if (episodes < 1 || episodes > 1000) throw InputError(command, 0, "--episodes must be 1 to 1000");
  in.episodes = static_cast<int>(episodes);
  in.cap = parse_online_cap(args, command);
  in.rule = parse_learn_rule(args, command);
  return in;
}

// The learning replay: the full graph, episode after episode; the graph is written once,
// after the last.
int replay_and_learn(const SimInputs& in, const LearnInputs& learn, RunOptions options,
                     ReplayOptions replay) {
  replay.player.online_share_cap = learn.cap;
  MotionGraph graph = *in.graph;
  bool ok = true;
  for (int k = 0; k < learn.episodes; ++k) {
    ProgressBar bar("learn " + graph.metadata().motion_name + " episode " + std::to_string(k + 1));
    options.progress = [&bar](double f) { bar.update(f); };
    LearningReplay l =
        learning_replay(in.robot, graph, in.condition, in.config, options, replay, learn.rule);
    bar.finish();
    std::printf("episode %d: %s; %zu nodes, %zu edges played, +%ld nodes, +%ld edges\n", k + 1,
                l.replay.run.summary().c_str(), graph.node_count(), graph.edge_count(),
                l.nodes_added, l.edges_added);
    ok = ok && l.replay.run.ok;
    graph = std::move(l.learned);
  }
  save_graph(graph, learn.out);
  std::printf("learnt graph: %zu nodes, %zu edges, %d online episodes -> %s\n", graph.node_count(),
              graph.edge_count(), graph.metadata().online_episodes, learn.out.c_str());
  return ok ? 0 : 1;
}

// Servo noise is allowed: --noise or 'noise' in --condition.
const SimOptionRules kRules = {"replay", /*graph=*/true, /*duration=*/true, ""};
}  // namespace

int cmd_replay(const Arguments& argv) {
  CliArgs args("replay", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s",
        format_help(
            "sensegraph replay --graph GRAPH [--condition C] [--duration S] [--seed N] "
            "[--noise] [--json OUT] [--decisions OUT.csv] [--learn --out GRAPH2 [--episodes N]]",
            "Replays a motion through its sensory state-transition graph (paper Sec. II-B):\n"
            "inside Delta of a known node the heaviest edge is taken, otherwise the nearest\n"
            "node later than the virtual time is reached over T_C = 50 ms. The graph is\n"
            "pruned first; with --learn it is not, and what the replay meets is added to\n"
            "it (online learning, Sec. IV; docs/future_work.md).",
            kOptions)
            .c_str());
    return 0;
  }
  const SimInputs in = parse_sim_options(args, kRules);
  const LearnInputs learn = parse_learn_options(args);
  const MotionGraph& loaded = *in.graph;
  RunOptions options;
  options.duration = in.duration;
  options.keep_trajectory = args.has("series");
  ReplayOptions replay;
  replay.noise_seed = in.config.seed;
  replay.record_decisions = args.has("decisions");
  replay.player.online_share_cap = learn.cap;
  if (learn.learn && loaded.metadata().online_episodes > 0 &&
      loaded.metadata().online_rule != learn.rule)
    throw InputError("sensegraph replay", 0,
                     std::string("--learn-rule: the graph was learnt with rule ") +
                         std::string(learn_rule_name(loaded.metadata().online_rule)) +
                         "; its online counts cannot take another rule's");
  if (learn.learn) return replay_and_learn(in, learn, options, replay);
  ProgressBar bar("replay " + loaded.metadata().motion_name);
  options.progress = [&bar](double f) { bar.update(f); };
  // Pruning first, as the paper suggests: one out-edge per node, the mode of its histogram.
  const MotionGraph pruned = prune_unless_pruned(loaded);
  const ReplayResult r = replay_graph(in.robot, pruned, in.condition, in.config, options, replay);
  bar.finish();
  const GraphReplayStats& g = r.run.graph;
  std::printf("%s; visited %ld of %ld nodes, %ld new states, t_T %.1f ms\n",
              r.run.summary().c_str(), g.visited_offline_nodes, g.offline_nodes, g.new_states,
              1000 * g.mean_transition_time_s);
  const auto share = [&](std::size_t b) {
    std::int64_t total = 0;
    for (const std::int64_t n : g.decisions_per_branch) total += n;
    return total > 0
               ? 100.0 * static_cast<double>(g.decisions_per_branch[b]) / static_cast<double>(total)
               : 0.0;
  };
  std::printf(
      "decisions: edge %.0f %%, inside-no-edge %.0f %%, reach %.0f %%, hold %.0f %%; "
      "distance set by joints %lld, forces %lld, time %lld; tempo %.2f\n",
      share(0), share(1), share(2), share(3),
      static_cast<long long>(g.decisions_per_channel_kind[0]),
      static_cast<long long>(g.decisions_per_channel_kind[1]),
      static_cast<long long>(g.decisions_per_channel_kind[2]), r.run.tempo);
  if (args.has("json"))
    write_file_atomically(args.get("json"), r.run.to_json(args.has("series")).dump(2) + "\n");
  if (args.has("trace") && r.trace) save_graph(*r.trace, args.get("trace"));
  if (args.has("decisions"))
    write_file_atomically(args.get("decisions"), decisions_csv(r.decisions, pruned.metadata()));
  return r.run.ok ? 0 : 1;
}

}  // namespace sg
