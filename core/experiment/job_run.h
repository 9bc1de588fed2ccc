// Executing one job (job_spec.h) and its result file: what `sensegraph run-job SPEC --out
// RESULT` does, and what every engine's jobs leave behind for the experiment to merge.
//
//   {"format": "sensegraph-job-result", "version": 1, "spec": {...the spec...},
//    "ok": true, "wall_time_s": 12.3, "run": {...RunResult::to_json...}}          open-loop, replay
//   {..., "ok": true, "nodes": 50, "edges": 190}                                   record
//
// A run that blows up is a result (run.ok = false), as everywhere; a record job whose
// recording blew up has ok = false and the error. A job that cannot run at all (a robot,
// motion or graph file that does not load) writes no result: run-job exits 2 with the file's
// `file:line: reason`, and the engine reports the job as failed with its log.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "core/experiment/job_spec.h"
#include "core/experiment/run_result.h"

namespace sg {

struct JobResult {
  JobSpec spec;
  bool ok = true;  // record: the recording completed; open-loop, replay: always (see run.ok)
  std::string error;
  RunResult run;                     // open-loop, replay
  std::size_t nodes = 0, edges = 0;  // record
  double wall_time_s = 0;            // the whole job, loading included
};

// Runs the job: a record job writes its graph (atomically) to spec.graph, a replay with a
// trace writes it to spec.trace. Throws InputError when a file the spec names does not load.
JobResult run_job(const JobSpec& spec);

std::string job_result_text(const JobResult& result);
// Writes the result atomically: the file is either absent or complete.
void write_job_result(const JobResult& result, const std::filesystem::path& path);
// The result at path if it is a complete result of exactly this spec; nullopt when it is
// missing, cut short, unreadable or of another spec (then the job must run again).
std::optional<JobResult> read_job_result(const std::filesystem::path& path, const JobSpec& spec);

}  // namespace sg
