// The engines behind make_job_engine (job_engine.h), one file each.
#pragma once

#include <memory>

#include "core/experiment/job_engine.h"

namespace sg {

std::unique_ptr<JobEngine> make_local_engine(const EngineOptions& options);
std::unique_ptr<JobEngine> make_slurm_engine(const EngineOptions& options);
std::unique_ptr<JobEngine> make_parallel_engine(const EngineOptions& options);

// The line of a stage's task file for a job: its spec's path (what run-job reads; the result
// and log paths follow from it: DIR/specs/ID.json -> DIR/results/ID.json, DIR/logs/ID.log).
std::string task_line(const JobLayout& layout, const JobSpec& job);
// Writes DIR/engine/STAGE.tasks, one task_line per pending job; returns its path.
std::filesystem::path write_task_file(const JobStage& stage, const JobLayout& layout);

}  // namespace sg
