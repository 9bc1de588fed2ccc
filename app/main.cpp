// sensegraph: humanoid motions as sensory state-transition graphs (DallaLibera et al.).
// One executable: the subcommands below, the desktop app among them (gui).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "app/commands.h"
#include "keyframes/io/input_error.h"

namespace {

struct Command {
  const char* name;
  int (*run)(const sg::Arguments&);
  const char* summary;
};

const Command kCommands[] = {
    {"play", sg::cmd_play, "play a key-frame motion open-loop in the simulation"},
    {"record", sg::cmd_record, "record a motion's sensory state-transition graph (Sec. II-A)"},
    {"replay", sg::cmd_replay, "replay a motion through its graph (Sec. II-B)"},
    {"paper", sg::cmd_paper, "the paper's experiments (Sec. III): table, JSON and graph"},
    {"figures", sg::cmd_figures, "the paper's Figs. 2-4 and velocity plots, as PNG and SVG"},
    {"snapshot", sg::cmd_snapshot, "render the robot at one moment of an open-loop run to PNG"},
    {"gui", sg::cmd_gui, "the desktop app (or, --headless, the same UI offscreen, scripted)"},
    {"inspect", sg::cmd_inspect, "print the joints, limits, masses and sensors of a robot file"},
    {"timestep-study", sg::cmd_timestep_study,
     "the convergence study behind the time step and solver iterations (docs/simulation.md)"},
    {"sweep", sg::cmd_sweep,
     "parameters x conditions x seeds, open-loop and graph replay, resumable (robustness study)"},
    {"tune-noise", sg::cmd_tune_noise,
     "the paper's genetic algorithm for the servo noise eta(v) (Sec. III-C), on the engines"},
    {"noise-study", sg::cmd_noise_study,
     "graph size and replay gain under real sensor noise (issue 16, item 3), table and figures"},
    {"run-job", sg::cmd_run_job,
     "one job of paper or sweep, as --engine slurm or parallel runs it (docs/scaling.md)"},
    {"convert", sg::cmd_convert,
     "convert a motion between JSON, Webots .motion and CSV of q(t), by file extension"},
    {"disturbance-study", sg::cmd_disturbance_study,
     "recovery time and damage after pushes and obstacles, open-loop vs graph (issue 16)"},
    {"learn-study", sg::cmd_learn_study,
     "online learning without forgetting (Sec. IV): episodes, table and figure"},
};

void print_usage(std::FILE* out) {
  std::fprintf(
      out, "usage: sensegraph <command> [options]   (sensegraph <command> --help)\n\ncommands:\n");
  for (const Command& c : kCommands) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    print_usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (const Command& c : kCommands) {
    if (name != c.name) continue;
    try {
      return c.run(sg::Arguments(argv + 2, argv + argc));
    } catch (const sg::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sensegraph %s: %s\n", c.name, e.what());
      return 1;
    }
  }
  // One line, like every other bad input.
  std::string known;
  for (const Command& c : kCommands) known += std::string(known.empty() ? "" : ", ") + c.name;
  std::fprintf(stderr, "sensegraph: unknown command '%s' (commands: %s)\n", name.c_str(),
               known.c_str());
  return 2;
}
