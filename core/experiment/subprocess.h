// Running another program and waiting for it (sbatch, GNU parallel): what the engines that
// hand jobs to an existing scheduler need, and nothing more.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sg {

struct CommandResult {
  int exit_code = -1;  // 128 + N when killed by signal N; 127 when it could not start
  std::string output;  // stdout and stderr, interleaved as they came
};

// Runs argv (argv[0] searched in PATH), capturing what it prints, and calls while_waiting about
// twice a second until it ends (progress). Never throws for a program that fails or is
// missing: that is its exit code and output.
CommandResult run_command(const std::vector<std::string>& argv,
                          const std::function<void()>& while_waiting = {});

// The command as a shell would read it: each word quoted when it needs to be (for logs and
// --dry-run).
std::string shell_words(const std::vector<std::string>& argv);
std::string shell_quoted(const std::string& word);

}  // namespace sg
