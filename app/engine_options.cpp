#include "app/engine_options.h"

#include <cstdio>

#include <unistd.h>

#include <climits>
#include <filesystem>

#include "keyframes/io/input_error.h"

namespace sg {

std::vector<OptionSpec> engine_option_specs() {
  return {
      {"engine", true, "local|slurm|parallel",
       "where the jobs run: this machine's threads (default), Slurm job arrays (sbatch), or GNU "
       "parallel (docs/scaling.md)"},
      {"dry-run", false, "", "print what would be submitted and run nothing"},
      {"partition", true, "P", "slurm: the partition (default: the cluster's)"},
      {"time", true, "T", "slurm: time limit per task (default 1:00:00)"},
      {"mem", true, "M", "slurm: memory per task (default 1G)"},
      {"array-throttle", true, "N", "slurm: at most N tasks of an array at once"},
      {"sbatch-option", true, "OPT", "slurm: one more sbatch option, as given (repeatable)", true},
      {"sshloginfile", true, "F", "parallel: GNU parallel's --sshloginfile, the machines to use"},
  };
}

std::vector<OptionSpec> with_engine_options(std::vector<OptionSpec> own) {
  for (OptionSpec& e : engine_option_specs()) own.push_back(std::move(e));
  return own;
}

namespace {

// This executable, which the other machines' tasks run as `run-job`.
std::filesystem::path this_executable() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "sensegraph";
  return std::string(buf, static_cast<std::size_t>(n));
}

}  // namespace

EngineOptions parse_engine_options(const CliArgs& args, const std::string& command, int jobs) {
  EngineOptions o;
  o.name = args.get("engine", "local");
  bool known = false;
  for (const std::string& n : job_engine_names()) known = known || n == o.name;
  if (!known)
    throw InputError(command, 0, "--engine: '" + o.name + "' is not local, slurm or parallel");
  o.jobs = jobs;
  o.executable = this_executable();
  o.dry_run = args.has("dry-run");
  for (const char* slurm_only : {"partition", "time", "mem", "array-throttle", "sbatch-option"})
    if (args.has(slurm_only) && o.name != "slurm")
      throw InputError(command, 0, std::string("--") + slurm_only + " is for --engine slurm");
  if (args.has("sshloginfile") && o.name != "parallel")
    throw InputError(command, 0, "--sshloginfile is for --engine parallel");
  o.slurm.partition = args.get("partition");
  o.slurm.time = args.get("time", o.slurm.time);
  o.slurm.memory = args.get("mem", o.slurm.memory);
  const std::uint64_t throttle = args.get_uint("array-throttle", 0);
  if (throttle > 1000000)
    throw InputError(command, 0, "--array-throttle: at most 1000000 tasks at once");
  o.slurm.throttle = static_cast<int>(throttle);
  o.slurm.extra = args.all("sbatch-option");
  o.parallel.sshloginfile = args.get("sshloginfile");
  if (!o.parallel.sshloginfile.empty() && !std::filesystem::exists(o.parallel.sshloginfile))
    throw InputError(o.parallel.sshloginfile, 0, "cannot open file (--sshloginfile)");
  return o;
}

bool report_dry_run_or_failures(bool dry_run, const std::vector<std::string>& failed_jobs,
                                const std::filesystem::path& out) {
  if (dry_run) {
    std::printf("dry run: nothing was run; the specs are in %s/jobs/specs\n", out.string().c_str());
    return true;
  }
  for (const std::string& f : failed_jobs)
    std::fprintf(stderr, "a job left no result: %s\n", f.c_str());
  return false;
}

}  // namespace sg
