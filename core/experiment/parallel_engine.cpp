// The `parallel` engine: GNU parallel runs `sensegraph run-job` for every task of a stage, on
// this machine or, with --sshloginfile, on a set of machines that see the work folder and the
// executable at the same paths.
#include <cstdio>
#include <stdexcept>

#include "core/experiment/job_engines.h"
#include "core/experiment/subprocess.h"

namespace sg {

namespace {

class ParallelEngine final : public JobEngine {
 public:
  explicit ParallelEngine(const EngineOptions& o) : options_(o) {}
  std::string name() const override { return "parallel"; }

  // parallel [--sshloginfile F] ... 'EXE run-job {} --out RESULTS/{/.}.json > LOGS/{/.}.log 2>&1'
  //   :::: STAGE.tasks
  std::vector<std::string> command(const JobStage& stage, const JobLayout& layout) const {
    const std::string dir = std::filesystem::absolute(layout.dir).string();
    std::vector<std::string> argv = {"parallel", "--will-cite",
                                     "--halt",   "never",
                                     "--jobs",   std::to_string(options_.jobs),
                                     "--joblog", dir + "/engine/" + stage.name + ".joblog"};
    if (!options_.parallel.sshloginfile.empty()) {
      argv.push_back("--sshloginfile");
      argv.push_back(options_.parallel.sshloginfile);
    }
    // One shell command per task; {} is the spec's path (parallel quotes it), {/.} its name.
    argv.push_back(shell_quoted(options_.executable.string()) + " run-job {} --out " +
                   shell_quoted(dir + "/results") + "/{/.}.json > " + shell_quoted(dir + "/logs") +
                   "/{/.}.log 2>&1");
    argv.push_back("::::");
    argv.push_back(
        (std::filesystem::absolute(layout.engine_dir()) / (stage.name + ".tasks")).string());
    return argv;
  }

  void run(const std::vector<JobStage>& pending, const JobLayout& layout,
           const JobProgress& progress) override {
    for (const JobStage& stage : pending) {
      if (stage.jobs.empty()) continue;
      write_task_file(stage, layout);
      const std::vector<std::string> argv = command(stage, layout);
      if (options_.dry_run) {
        std::printf("parallel: stage %s, %zu jobs:\n  %s\n", stage.name.c_str(), stage.jobs.size(),
                    shell_words(argv).c_str());
        continue;
      }
      const int before = finished_results(stage, layout);
      const CommandResult r = run_command(argv, [&] {
        if (progress)
          progress(stage.name, finished_results(stage, layout) - before,
                   static_cast<int>(stage.jobs.size()));
      });
      // parallel's exit code counts the failed jobs, which show as missing results; it could
      // not run at all when it is missing or refuses its options.
      if (r.exit_code == 127 || r.exit_code == 255)
        throw std::runtime_error("GNU parallel failed (exit " + std::to_string(r.exit_code) +
                                 "): " + r.output + " (Debian: apt-get install parallel)");
    }
  }

 private:
  EngineOptions options_;
};

}  // namespace

std::unique_ptr<JobEngine> make_parallel_engine(const EngineOptions& options) {
  return std::make_unique<ParallelEngine>(options);
}

}  // namespace sg
