// The subcommands of the sensegraph executable. Each takes its arguments after the command
// name, returns the process exit code (0 success, 1 a run failed, 2 bad input), and throws
// InputError for bad input (main prints "file:line: reason" and exits with 2).
#pragma once

#include <string>
#include <vector>

namespace sg {

using Arguments = std::vector<std::string>;

int cmd_play(const Arguments& args);
int cmd_inspect(const Arguments& args);
int cmd_record(const Arguments& args);
int cmd_replay(const Arguments& args);
int cmd_paper(const Arguments& args);
int cmd_figures(const Arguments& args);
int cmd_snapshot(const Arguments& args);
int cmd_gui(const Arguments& args);
int cmd_timestep_study(const Arguments& args);
int cmd_learn_study(const Arguments& args);
int cmd_sweep(const Arguments& args);
int cmd_run_job(const Arguments& args);
int cmd_tune_noise(const Arguments& args);
int cmd_convert(const Arguments& args);
int cmd_noise_study(const Arguments& args);
int cmd_disturbance_study(const Arguments& args);

}  // namespace sg
