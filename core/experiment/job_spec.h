// One independent run of an experiment, as a small JSON file (issue 14): what `sensegraph
// run-job SPEC --out RESULT` executes on whichever machine an engine (job_engine.h) sends it
// to. `paper`, `sweep` and `tune-noise` describe their work as lists of these.
//
//   {"format": "sensegraph-job", "version": 1, "id": "conditions__graph__flat__seed101",
//    "kind": "replay", "robot": "/abs/humanoid22.urdf", "motion": "/abs/crawl.json",
//    "graph": "/abs/work/graphs/graph.json", "condition": "flat", "seed": 101,
//    "duration": 240, "parameters": {"player.T_C": 0.05}, "transition_time": 0.045,
//    "velocity_series": true, "trace": "/abs/work/traces/flat.json"}
//
// kind: "record" writes the graph of `motion` to `graph`; "open-loop" plays `motion`;
// "replay" replays `graph` (pruned unless player.pruned = 0); "reflex" plays `motion` with the
// torso reflexes of the sensory-feedback baseline (torso_reflex_source.h; gains reflex.*, no
// servo noise). parameters: any of `sensegraph
// sweep --list`, applied to the defaults. Paths are as the machines that run the job see them:
// on a cluster, on the filesystem the nodes share.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

namespace sg {

inline constexpr std::string_view kJobFileFormat = "sensegraph-job";
inline constexpr int kJobFileVersion = 1;

enum class JobKind { Record, OpenLoop, Replay, Reflex };
const char* to_string(JobKind kind);

struct JobSpec {
  std::string id;  // unique within its experiment; letters, digits and . - _ = only (a file name)
  JobKind kind = JobKind::OpenLoop;
  std::string robot;   // URDF
  std::string motion;  // record, open-loop, reflex
  std::string graph;   // record: the graph it writes; replay: the graph it replays
  std::string condition = "flat";
  std::uint64_t seed = 1;                    // the simulation's seed; also the servo noise stream's
  double duration = 240;                     // s of motion (open-loop, replay, reflex)
  std::map<std::string, double> parameters;  // sweep parameters, by name
  // Open-loop under servo noise: the linear transitions' time t_T (RunOptions::transition_time).
  std::optional<double> transition_time;
  bool velocity_series = true;  // keep v(t) in the result (the paper's figures need it)
  std::string trace;            // replay: also write the Fig. 4 trace graph there ("" no)

  bool operator==(const JobSpec&) const = default;
};

// Deterministic: the same spec gives the same text.
nlohmann::json job_spec_json(const JobSpec& spec);
std::string job_spec_text(const JobSpec& spec);

// Parses and checks a spec file's text: InputError(file_label, line, reason) for malformed JSON,
// another format, missing, unknown or mistyped fields, an unknown kind or sweep parameter, a
// parameter value outside its range, a condition that does not parse, or a field the kind
// needs that is missing.
JobSpec job_spec_from_json(std::string_view text, const std::string& file_label);
JobSpec load_job_spec(const std::string& path);

// Whether an id can be a file name: non-empty; letters, digits and . - _ = only.
bool valid_job_id(std::string_view id);

}  // namespace sg
