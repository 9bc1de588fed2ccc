// The `slurm` engine: each stage is one job array submitted with sbatch; a stage waits for the
// one before it through a Slurm dependency (afterany: a failed task leaves its result missing,
// and the rest go on). Then squeue is asked once a second whether the last array is still
// queued or running (sbatch --wait polls too, but at intervals that grow to 10 s and more).
// The work folder and the executable must be at the same paths on every node.
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "core/experiment/job_engines.h"
#include "core/experiment/subprocess.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

namespace {

class SlurmEngine final : public JobEngine {
 public:
  explicit SlurmEngine(const EngineOptions& o) : options_(o) {}
  std::string name() const override { return "slurm"; }

  // The array's batch script: task i runs the job on line i + 1 of the stage's task file, its
  // output into DIR/logs/ID.log; Slurm's own output of the task (the script's errors) goes to
  // DIR/logs/slurm-STAGE-ARRAYID_TASK.out.
  std::string script(const JobStage& stage, const JobLayout& layout,
                     const std::filesystem::path& tasks) const {
    const std::string dir = std::filesystem::absolute(layout.dir).string();
    const SlurmOptions& s = options_.slurm;
    std::string text = "#!/bin/bash\n";
    text += "#SBATCH --job-name=sensegraph-" + stage.name + "\n";
    text += "#SBATCH --array=0-";
    text += std::to_string(stage.jobs.size() - 1);
    if (s.throttle > 0) {
      text += '%';
      text += std::to_string(s.throttle);
    }
    text += '\n';
    text += "#SBATCH --output=" + dir + "/logs/slurm-" + stage.name + "-%A_%a.out\n";
    text += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    if (!s.time.empty()) text += "#SBATCH --time=" + s.time + "\n";
    if (!s.memory.empty()) text += "#SBATCH --mem=" + s.memory + "\n";
    if (!s.partition.empty()) text += "#SBATCH --partition=" + s.partition + "\n";
    text += "set -eu\n";
    text +=
        "spec=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + shell_quoted(tasks.string()) + ")\n";
    text += "id=$(basename \"$spec\" .json)\n";
    text += "exec " + shell_quoted(options_.executable.string()) + " run-job \"$spec\" --out " +
            shell_quoted(dir + "/results") + "/\"$id\".json > " + shell_quoted(dir + "/logs") +
            "/\"$id\".log 2>&1\n";
    return text;
  }

  void run(const std::vector<JobStage>& pending, const JobLayout& layout,
           const JobProgress& progress) override {
    std::vector<const JobStage*> stages;
    for (const JobStage& s : pending)
      if (!s.jobs.empty()) stages.push_back(&s);
    std::string previous;  // the array the next one depends on
    for (std::size_t i = 0; i < stages.size(); ++i) {
      const JobStage& stage = *stages[i];
      const bool last = i + 1 == stages.size();
      const std::filesystem::path tasks = write_task_file(stage, layout);
      const std::filesystem::path sbatch_file = layout.engine_dir() / (stage.name + ".sbatch");
      write_file_atomically(sbatch_file.string(), script(stage, layout, tasks));
      std::vector<std::string> argv = {"sbatch", "--parsable"};
      if (!previous.empty()) argv.push_back("--dependency=afterany:" + previous);
      for (const std::string& e : options_.slurm.extra) argv.push_back(e);
      argv.push_back(std::filesystem::absolute(sbatch_file).string());
      if (options_.dry_run) {
        std::printf("slurm: stage %s, an array of %zu tasks (%s):\n  %s\n", stage.name.c_str(),
                    stage.jobs.size(), sbatch_file.string().c_str(), shell_words(argv).c_str());
        previous = "<" + stage.name + ">";
        continue;
      }
      const CommandResult r = run_command(argv);
      // --parsable prints "ID" or "ID;CLUSTER".
      const std::string first_line = r.output.substr(0, r.output.find('\n'));
      const std::string id = first_line.substr(0, first_line.find(';'));
      if (r.exit_code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw std::runtime_error("sbatch did not submit the " + stage.name + " array (exit " +
                                 std::to_string(r.exit_code) + "): " + r.output);
      previous = id;
      if (last) wait_for(id, stages, layout, progress);
    }
  }

  // Until squeue no longer lists the array (every task ended, or was cancelled), with the
  // progress of every stage submitted.
  void wait_for(const std::string& id, const std::vector<const JobStage*>& stages,
                const JobLayout& layout, const JobProgress& progress) const {
    int unknown = 0;
    for (;;) {
      if (progress)
        for (const JobStage* s : stages)
          progress(s->name, finished_results(*s, layout), static_cast<int>(s->jobs.size()));
      const CommandResult q = run_command({"squeue", "-h", "-r", "-j", id, "-o", "%i"});
      if (q.exit_code == 0 && q.output.find_first_not_of(" \n") == std::string::npos) return;
      // squeue fails for a job it has already forgotten (MinJobAge): ended too. A few failures
      // in a row, not one: the controller may be busy for a moment.
      unknown = q.exit_code == 0 ? 0 : unknown + 1;
      if (unknown >= 5) return;
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
  }

 private:
  EngineOptions options_;
};

}  // namespace

std::unique_ptr<JobEngine> make_slurm_engine(const EngineOptions& options) {
  return std::make_unique<SlurmEngine>(options);
}

}  // namespace sg
