// Where an experiment's jobs run (issue 14): on this machine's threads (`local`), as Slurm job
// arrays through sbatch (`slurm`), or through GNU parallel, also over SSH (`parallel`). No
// scheduler of our own: an engine hands the jobs to an existing one and waits for it.
//
// An experiment gives its work as stages, each a list of jobs that may run in any order once
// every job of the stages before has ended (a replay needs the graph its recording writes).
// run_job_stages() writes every spec to the work folder, skips the jobs whose result is
// already there (a restart), lets the engine run the rest, and reads the results back in the
// stages' order, so that the same work gives the same numbers on every engine, job count and
// order. A job that failed or was killed has no result: it is reported with its log, and the
// other jobs go on.
//
// The work folder (on a cluster: a folder every node sees at the same path):
//   DIR/specs/ID.json     the job's spec        DIR/results/ID.json   its result (job_run.h)
//   DIR/logs/ID.log       what it printed       DIR/engine/           the engine's own files
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/experiment/job_run.h"
#include "core/experiment/job_spec.h"

namespace sg {

struct JobStage {
  std::string name;  // "record", "conditions", ...: for progress, logs and the engine's files
  std::vector<JobSpec> jobs;
};

struct JobLayout {
  std::filesystem::path dir;
  std::filesystem::path spec(const std::string& id) const { return dir / "specs" / (id + ".json"); }
  std::filesystem::path result(const std::string& id) const {
    return dir / "results" / (id + ".json");
  }
  std::filesystem::path log(const std::string& id) const { return dir / "logs" / (id + ".log"); }
  std::filesystem::path engine_dir() const { return dir / "engine"; }
};

struct SlurmOptions {
  std::string partition;           // --partition ("" the cluster's default)
  std::string time = "1:00:00";    // --time per task
  std::string memory = "1G";       // --mem per task
  int throttle = 0;                // at most this many tasks of an array at once (0: no limit)
  std::vector<std::string> extra;  // more sbatch options, as given
};

struct ParallelOptions {
  std::string sshloginfile;  // --sshloginfile ("" this machine only)
};

struct EngineOptions {
  std::string name = "local";        // local, slurm, parallel
  int jobs = 1;                      // local and parallel: jobs at once per machine
  std::filesystem::path executable;  // sensegraph, for run-job (slurm, parallel)
  bool dry_run = false;              // print what would be submitted, run nothing
  SlurmOptions slurm;
  ParallelOptions parallel;
};

// A stage's jobs: done(finished, total) as they end.
using JobProgress = std::function<void(const std::string& stage, int done, int total)>;

class JobEngine {
 public:
  virtual ~JobEngine() = default;
  virtual std::string name() const = 0;
  // Runs the pending jobs of the stages (specs already written), each stage after the ones
  // before it have ended. Returns when every job has ended; failures show as missing results.
  // dry_run: prints the commands instead.
  virtual void run(const std::vector<JobStage>& pending, const JobLayout& layout,
                   const JobProgress& progress) = 0;
};

// Throws std::invalid_argument for an unknown engine name.
std::unique_ptr<JobEngine> make_job_engine(const EngineOptions& options);
const std::vector<std::string>& job_engine_names();

struct JobFailure {
  std::string id;
  std::filesystem::path log;
  std::string last_lines;  // the log's end, for the report
};

struct StagesOutcome {
  // results[s][j]: stage s's job j, as given; nullopt when it failed (see failures).
  std::vector<std::vector<std::optional<JobResult>>> results;
  std::vector<JobFailure> failures;
  int reused = 0;  // results found from an earlier invocation
  int ran = 0;     // jobs handed to the engine
  bool dry_run = false;
};

// Throws std::invalid_argument for two jobs with one id or an id that is not a file name.
StagesOutcome run_job_stages(JobEngine& engine, const std::vector<JobStage>& stages,
                             const JobLayout& layout, const JobProgress& progress = {},
                             bool dry_run = false);

// "DIR/results" files of the stage that exist now, for engines that poll for progress.
int finished_results(const JobStage& stage, const JobLayout& layout);

}  // namespace sg
