// The task files the process-based engines (slurm, parallel) hand to their scheduler.
#include <string>

#include "core/experiment/job_engines.h"
#include "keyframes/io/atomic_file.h"

namespace sg {

std::string task_line(const JobLayout& layout, const JobSpec& job) {
  return std::filesystem::absolute(layout.spec(job.id)).string();
}

std::filesystem::path write_task_file(const JobStage& stage, const JobLayout& layout) {
  std::string text;
  for (const JobSpec& j : stage.jobs) text += task_line(layout, j) + "\n";
  const std::filesystem::path path = layout.engine_dir() / (stage.name + ".tasks");
  write_file_atomically(path.string(), text);
  return path;
}

}  // namespace sg
