#include "core/experiment/job_engine.h"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/experiment/job_engines.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

namespace fs = std::filesystem;

const std::vector<std::string>& job_engine_names() {
  static const std::vector<std::string> names = {"local", "slurm", "parallel"};
  return names;
}

std::unique_ptr<JobEngine> make_job_engine(const EngineOptions& options) {
  if (options.name == "local") return make_local_engine(options);
  if (options.name == "slurm") return make_slurm_engine(options);
  if (options.name == "parallel") return make_parallel_engine(options);
  throw std::invalid_argument("unknown engine '" + options.name + "' (local, slurm or parallel)");
}

int finished_results(const JobStage& stage, const JobLayout& layout) {
  int n = 0;
  for (const JobSpec& j : stage.jobs) n += fs::exists(layout.result(j.id)) ? 1 : 0;
  return n;
}

namespace {

// The last lines of a log, for the report of a failed job.
std::string tail_of(const fs::path& log, int lines) {
  std::ifstream in(log);
  if (!in) return "(no log: the job never started, or its log is elsewhere)";
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) all.push_back(line);
  std::string out;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0;
       i < all.size(); ++i)
    out += all[i] + "\n";
  return out.empty() ? "(the log is empty)\n" : out;
}

}  // namespace

StagesOutcome run_job_stages(JobEngine& engine, const std::vector<JobStage>& stages,
                             const JobLayout& layout, const JobProgress& progress, bool dry_run) {
  std::set<std::string> ids;
  for (const JobStage& s : stages)
    for (const JobSpec& j : s.jobs) {
      if (!valid_job_id(j.id))
        throw std::invalid_argument("job id '" + j.id + "' is not a file name");
      if (!ids.insert(j.id).second)
        throw std::invalid_argument("two jobs have the id '" + j.id + "'");
    }
  for (const char* sub : {"specs", "results", "logs", "engine"})
    fs::create_directories(layout.dir / sub);

  StagesOutcome out;
  out.dry_run = dry_run;
  std::vector<JobStage> pending;
  for (const JobStage& s : stages) {
    JobStage p{s.name, {}};
    for (const JobSpec& j : s.jobs) {
      if (read_job_result(layout.result(j.id), j)) {
        ++out.reused;
        continue;
      }
      // A result of other settings (or cut short) must not be mistaken for this job's.
      fs::remove(layout.result(j.id));
      write_file_atomically(layout.spec(j.id).string(), job_spec_text(j));
      p.jobs.push_back(j);
    }
    out.ran += static_cast<int>(p.jobs.size());
    pending.push_back(std::move(p));
  }
  bool any = false;
  for (const JobStage& p : pending) any = any || !p.jobs.empty();
  if (any) engine.run(pending, layout, progress);
  if (dry_run) return out;

  for (const JobStage& s : stages) {
    std::vector<std::optional<JobResult>> results;
    for (const JobSpec& j : s.jobs) {
      results.push_back(read_job_result(layout.result(j.id), j));
      if (!results.back())
        out.failures.push_back({j.id, layout.log(j.id), tail_of(layout.log(j.id), 5)});
    }
    out.results.push_back(std::move(results));
  }
  return out;
}

}  // namespace sg
