// The `local` engine: this machine's threads, in this process (parallel_runs.h).
#include <cstdio>
#include <exception>

#include "core/experiment/job_engines.h"
#include "core/experiment/parallel_runs.h"
#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"

namespace sg {

namespace {

class LocalEngine final : public JobEngine {
 public:
  explicit LocalEngine(const EngineOptions& o) : options_(o) {}
  std::string name() const override { return "local"; }

  void run(const std::vector<JobStage>& pending, const JobLayout& layout,
           const JobProgress& progress) override {
    for (const JobStage& stage : pending) {
      if (stage.jobs.empty()) continue;
      if (options_.dry_run) {
        std::printf(
            "local: stage %s: %zu jobs on %d thread(s), e.g. sensegraph run-job %s --out %s\n",
            stage.name.c_str(), stage.jobs.size(), options_.jobs,
            layout.spec(stage.jobs[0].id).string().c_str(),
            layout.result(stage.jobs[0].id).string().c_str());
        continue;
      }
      std::vector<Job<int>> jobs;
      for (const JobSpec& spec : stage.jobs)
        jobs.push_back([&layout, spec] {
          // What run-job prints, as its log: the summary, or why it could not run.
          std::string log;
          try {
            const JobResult r = run_job(spec);
            write_job_result(r, layout.result(spec.id));
            log = spec.kind == JobKind::Record
                      ? (r.ok ? "recorded " + std::to_string(r.nodes) + " nodes, " +
                                    std::to_string(r.edges) + " edges\n"
                              : "recording failed: " + r.error + "\n")
                      : r.run.summary() + "\n";
          } catch (const InputError& e) {
            log = e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " +
                  e.reason() + "\n";
          } catch (const std::exception& e) {
            log = std::string("error: ") + e.what() + "\n";
          }
          write_file_atomically(layout.log(spec.id).string(), log);
          return 1;
        });
      run_in_parallel<int>(jobs, options_.jobs, [&](int done, int total) {
        if (progress) progress(stage.name, done, total);
      });
    }
  }

 private:
  EngineOptions options_;
};

}  // namespace

std::unique_ptr<JobEngine> make_local_engine(const EngineOptions& options) {
  return std::make_unique<LocalEngine>(options);
}

}  // namespace sg
