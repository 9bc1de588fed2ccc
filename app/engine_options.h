// The options every command that runs an experiment's jobs shares (paper, sweep, tune-noise):
// which engine, and its settings (core/experiment/job_engine.h, docs/scaling.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/cli_args.h"
#include "core/experiment/job_engine.h"

namespace sg {

// --engine, --dry-run, --partition, --time, --mem, --array-throttle, --sbatch-option,
// --sshloginfile.
std::vector<OptionSpec> engine_option_specs();
// A command's own options followed by the engine's.
std::vector<OptionSpec> with_engine_options(std::vector<OptionSpec> own);

// jobs: --jobs as parsed. Throws InputError(command, 0, reason) for an unknown engine, a bad
// throttle, or an engine's option given to another engine.
EngineOptions parse_engine_options(const CliArgs& args, const std::string& command, int jobs);

// After a study's jobs ran on the engine (sweep, noise-study): a dry run is said (its specs are
// in OUT/jobs/specs) and true is returned, nothing being left to write; otherwise the jobs that
// left no result are listed on stderr, and false.
bool report_dry_run_or_failures(bool dry_run, const std::vector<std::string>& failed_jobs,
                                const std::filesystem::path& out);

}  // namespace sg
