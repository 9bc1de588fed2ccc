// sensegraph replay: the motion reproduced through its graph (Sec. II-B).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli_args.h"
#include "app/commands.h"
#include "app/progress_bar.h"
#include "app/sim_options.h"
#include "core/experiment/decision_log.h"
#include "core/experiment/graph_runs.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"
#include "keyframes/io/atomic_file.h"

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
    sim_option::robot(),
    sim_option::package_path(),
};

// Servo noise is allowed: --noise or 'noise' in --condition.
const SimOptionRules kRules = {"replay", /*graph=*/true, /*duration=*/true, ""};
}  // namespace

int cmd_replay(const Arguments& argv) {
  CliArgs args("replay", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s", format_help(
                  "sensegraph replay --graph GRAPH [--condition C] [--duration S] [--seed N] "
                  "[--noise] [--json OUT] [--decisions OUT.csv]",
                  "Replays a motion through its sensory state-transition graph (paper Sec. II-B):\n"
                  "inside Delta of a known node the heaviest edge is taken, otherwise the nearest\n"
                  "node later than the virtual time is reached over T_C = 50 ms.",
                  kOptions)
                  .c_str());
    return 0;
  }
  const SimInputs in = parse_sim_options(args, kRules);
  const MotionGraph& loaded = *in.graph;
  RunOptions options;
  options.duration = in.duration;
  options.keep_trajectory = args.has("series");
  ReplayOptions replay;
  replay.noise_seed = in.config.seed;
  replay.record_decisions = args.has("decisions");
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
