// sensegraph run-job: one job of an experiment (core/experiment/job_spec.h), as an engine
// runs it on some machine: reads SPEC, runs it, writes RESULT atomically.
#include <cstdio>

#include "app/cli_args.h"
#include "app/commands.h"
#include "core/experiment/job_run.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {
const std::vector<OptionSpec> kOptions = {
    {"out", true, "RESULT", "the result file to write (JSON, atomically)"},
};
}  // namespace

int cmd_run_job(const Arguments& argv) {
  CliArgs args("run-job", argv, kOptions);
  if (args.help_requested()) {
    std::printf(
        "%s", format_help("sensegraph run-job SPEC --out RESULT",
                          "Runs one job of `paper`, `sweep` or `tune-noise` (a JSON spec that an\n"
                          "engine wrote: a recording, an open-loop run or a graph replay) and\n"
                          "writes its result. Engines (--engine slurm, parallel) run this on\n"
                          "each task; docs/scaling.md.",
                          kOptions)
                  .c_str());
    return 0;
  }
  if (args.positional().size() != 1)
    throw InputError("sensegraph run-job", 0,
                     "expected one SPEC file, got " + std::to_string(args.positional().size()));
  const std::string out = args.require("out");
  const JobSpec spec = load_job_spec(args.positional()[0]);
  const JobResult r = run_job(spec);
  write_job_result(r, out);
  if (spec.kind == JobKind::Record) {
    std::printf("%s: recorded %zu nodes, %zu edges -> %s%s\n", spec.id.c_str(), r.nodes, r.edges,
                spec.graph.c_str(), r.ok ? "" : (" (FAILED: " + r.error + ")").c_str());
    return r.ok ? 0 : 1;
  }
  std::printf("%s: %s\n", spec.id.c_str(), r.run.summary().c_str());
  return r.run.ok ? 0 : 1;
}

}  // namespace sg
