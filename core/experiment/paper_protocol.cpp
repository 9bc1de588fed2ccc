#include "core/experiment/paper_protocol.h"

#include <cctype>
#include <chrono>
#include <cmath>

#include "core/experiment/torso_reflex_source.h"
#include "core/graph/graph_file.h"
#include "core/graph/graph_pruning.h"

namespace sg {

const std::vector<PaperReference>& paper_references() {
  static const std::vector<PaperReference> refs = {
      {"flat", "identical conditions", 5.25, 7.86}, {"friction=0.1", "friction 10 %", 4.84, 8.12},
      {"mass=0.5", "half weight", 4.62, 7.22},      {"slope=20", "20 deg slope", 2.81, 5.79},
      {"rough", "rough terrain", 0.54, 1.37},
  };
  return refs;
}

namespace {

namespace fs = std::filesystem;

// "friction_0.1": a condition as part of a job id or file name.
std::string id_part(const std::string& condition) {
  std::string s = condition;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return s;
}

// What every job of the protocol shares.
JobSpec base_job(const PaperInputs& in, const PaperProtocol& protocol, JobKind kind, std::string id,
                 const std::string& condition, std::uint64_t seed) {
  JobSpec j;
  j.id = std::move(id);
  j.kind = kind;
  j.robot = in.robot_path;
  j.motion = in.motion_path;
  j.condition = condition;
  j.seed = seed;
  j.duration = protocol.duration;
  return j;
}

fs::path graph_path(const PaperInputs& in) {
  return fs::absolute(in.work_dir / "graphs" / "graph.json");
}
fs::path trace_path(const PaperInputs& in, const std::string& condition) {
  return fs::absolute(in.work_dir / "traces" / (id_part(condition) + ".json"));
}

// 1. The graph: open-loop executions on flat ground (Sec. III), SimConfig's default seed.
JobStage record_stage(const PaperInputs& in, const PaperProtocol& protocol) {
  JobSpec j = base_job(in, protocol, JobKind::Record, "record", "flat", SimConfig{}.seed);
  j.graph = graph_path(in).string();
  j.parameters = {{"record.executions", protocol.record_executions},
                  {"state.Delta", protocol.Delta}};
  return {"record", {j}};
}

std::string seed_part(std::uint64_t seed) {
  return "seed" + std::to_string(seed);
}
constexpr std::uint64_t kNoiseSeedBase = 1000;  // the noise row's runs: seeds 1001, 1002, ...

// 2. Everything that needs only the graph: open-loop and graph replay in each condition, seeds
// protocol.seed(0..S-1) (Sec. III-A, III-B), the first seed's replay with its Fig. 4 trace;
// and the noise row's graph replays (Sec. III-C), each run its own tiles.
JobStage runs_stage(const PaperInputs& in, const PaperProtocol& protocol) {
  JobStage stage{"runs", {}};
  for (const PaperReference& ref : paper_references())
    for (int s = 0; s < protocol.seeds; ++s) {
      const std::uint64_t seed = protocol.seed(s);
      const std::string tail = id_part(ref.condition) + "__" + seed_part(seed);
      stage.jobs.push_back(
          base_job(in, protocol, JobKind::OpenLoop, "open-loop__" + tail, ref.condition, seed));
      JobSpec g = base_job(in, protocol, JobKind::Replay, "graph__" + tail, ref.condition, seed);
      g.graph = graph_path(in).string();
      if (s == 0) g.trace = trace_path(in, ref.condition).string();
      stage.jobs.push_back(std::move(g));
    }
  const std::string noisy = Condition::parse("rough,noise").to_string();
  for (int s = 1; s <= protocol.noise_runs; ++s) {
    const std::uint64_t seed = kNoiseSeedBase + static_cast<std::uint64_t>(s);
    JobSpec g =
        base_job(in, protocol, JobKind::Replay, "noise__graph__" + seed_part(seed), noisy, seed);
    g.graph = graph_path(in).string();
    stage.jobs.push_back(std::move(g));
  }
  // The reflex baseline (after the rest, so that the other jobs keep their places), its gains
  // written out: the setting chosen on seeds 1-5.
  const ReflexGains gains = chosen_reflex_gains();
  for (const PaperReference& ref : paper_references())
    for (int s = 0; s < protocol.seeds; ++s) {
      const std::uint64_t seed = protocol.seed(s);
      JobSpec j = base_job(in, protocol, JobKind::Reflex,
                           "reflex__" + id_part(ref.condition) + "__" + seed_part(seed),
                           ref.condition, seed);
      j.parameters = {{"reflex.roll_kp", gains.roll_kp},
                      {"reflex.roll_kd", gains.roll_kd},
                      {"reflex.pitch_kp", gains.pitch_kp},
                      {"reflex.pitch_kd", gains.pitch_kd},
                      {"reflex.pitch_time_constant", gains.pitch_time_constant}};
      stage.jobs.push_back(std::move(j));
    }
  return stage;
}

// 3. What needs the flat replays' numbers: open-loop at the graph's tempo in every condition
// and seed (the baseline that separates tempo from correction), and the noise row's open-loop,
// linear transitions over the measured t_T (Sec. III-C).
JobStage baselines_stage(const PaperInputs& in, const PaperProtocol& protocol,
                         const PaperResults& out) {
  JobStage stage{"baselines", {}};
  for (const PaperReference& ref : paper_references())
    for (int s = 0; s < protocol.seeds; ++s) {
      const std::uint64_t seed = protocol.seed(s);
      JobSpec j = base_job(in, protocol, JobKind::OpenLoop,
                           "tempo__" + id_part(ref.condition) + "__" + seed_part(seed),
                           ref.condition, seed);
      j.parameters = {{"open_loop.tempo", out.graph_tempo}};
      stage.jobs.push_back(std::move(j));
    }
  const std::string noisy = Condition::parse("rough,noise").to_string();
  for (int s = 1; s <= protocol.noise_runs; ++s) {
    const std::uint64_t seed = kNoiseSeedBase + static_cast<std::uint64_t>(s);
    JobSpec j = base_job(in, protocol, JobKind::OpenLoop, "noise__open-loop__" + seed_part(seed),
                         noisy, seed);
    j.transition_time = out.transition_time_s;
    stage.jobs.push_back(std::move(j));
  }
  return stage;
}

// A job's run, or a failed run when the job left no result (its log is in the failures).
RunResult run_of(const std::optional<JobResult>& r, const JobSpec& spec) {
  if (r) return r->run;
  RunResult failed;
  failed.ok = false;
  failed.error = "job " + spec.id + " left no result (see its log)";
  failed.mode = spec.kind == JobKind::Replay   ? "graph"
                : spec.kind == JobKind::Reflex ? "reflex"
                                               : "open-loop";
  failed.condition = spec.condition;
  failed.seed = spec.seed;
  return failed;
}

// t_T: the mean state-transition time of the graph replays in identical conditions; when none
// completed a transition (every replay blew up), the paper's 45 ms stands in, and the results
// say so. And the graph's tempo there, at which the tempo baselines play.
void measure_flat_replays(PaperResults& out) {
  double t_sum = 0, tempo_sum = 0;
  int t_n = 0, tempo_n = 0;
  for (const RunResult& r : out.conditions[0].graph) {
    if (r.ok && r.graph.mean_transition_time_s > 0) t_sum += r.graph.mean_transition_time_s, ++t_n;
    if (r.ok && r.tempo > 0) tempo_sum += r.tempo, ++tempo_n;
  }
  out.transition_time_measured = t_n > 0;
  out.transition_time_s = t_n ? t_sum / t_n : kPaperTransitionTime;
  out.graph_tempo_measured = tempo_n > 0;
  out.graph_tempo = tempo_n ? tempo_sum / tempo_n : 1.0;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void note(PaperResults& out, const StagesOutcome& o) {
  out.jobs_ran += o.ran;
  out.jobs_reused += o.reused;
  out.failures.insert(out.failures.end(), o.failures.begin(), o.failures.end());
}

}  // namespace

PaperResults run_paper_protocol(const PaperInputs& in, const PaperProtocol& protocol,
                                JobEngine& engine, int jobs, const JobProgress& progress,
                                bool dry_run) {
  const auto wall_start = std::chrono::steady_clock::now();
  PaperResults out;
  out.protocol = protocol;
  out.engine = engine.name();
  out.jobs = jobs;
  out.dry_run = dry_run;
  const JobLayout layout{in.work_dir};
  fs::create_directories(in.work_dir / "graphs");
  fs::create_directories(in.work_dir / "traces");

  // Stages 1 and 2 go to the engine together: on Slurm the runs wait for the recording
  // through a dependency, not through this process.
  const JobStage record = record_stage(in, protocol);
  const JobStage runs = runs_stage(in, protocol);
  const StagesOutcome first = run_job_stages(engine, {record, runs}, layout, progress, dry_run);
  note(out, first);
  if (dry_run) return out;
  const std::optional<JobResult>& rec = first.results[0][0];
  out.record_ok = rec && rec->ok;
  out.record_error = !rec ? "the record job left no result (see its log)" : rec->error;
  out.record_wall_s = rec ? rec->wall_time_s : 0;
  if (!out.record_ok) {
    out.wall_time_s = seconds_since(wall_start);
    return out;
  }
  out.graph = std::make_unique<MotionGraph>(load_graph(record.jobs[0].graph));
  out.graph_nodes = out.graph->node_count();
  out.graph_edges = out.graph->edge_count();
  out.pruned = std::make_unique<MotionGraph>(prune(*out.graph));
  out.runs_wall_s = seconds_since(wall_start) - out.record_wall_s;

  std::size_t k = 0;
  for (const PaperReference& ref : paper_references()) {
    ConditionRuns cr{ref.condition, ref.label, {}, {}, {}, {}};
    for (int s = 0; s < protocol.seeds; ++s) {
      cr.open_loop.push_back(run_of(first.results[1][k], runs.jobs[k]));
      ++k;
      const JobSpec& g = runs.jobs[k];
      cr.graph.push_back(run_of(first.results[1][k], g));
      ++k;
      if (!g.trace.empty()) {
        std::unique_ptr<MotionGraph> trace;
        if (fs::exists(g.trace)) trace = std::make_unique<MotionGraph>(load_graph(g.trace));
        out.traces.push_back(std::move(trace));
      }
    }
    out.conditions.push_back(std::move(cr));
  }
  out.noise = {
      Condition::parse("rough,noise").to_string(), "rough terrain + servo noise", {}, {}, {}, {}};
  for (int s = 0; s < protocol.noise_runs; ++s, ++k)
    out.noise.graph.push_back(run_of(first.results[1][k], runs.jobs[k]));
  for (ConditionRuns& cr : out.conditions)
    for (int s = 0; s < protocol.seeds; ++s, ++k)
      cr.reflex.push_back(run_of(first.results[1][k], runs.jobs[k]));

  measure_flat_replays(out);
  const auto baselines_start = std::chrono::steady_clock::now();
  const JobStage baselines = baselines_stage(in, protocol, out);
  const StagesOutcome second = run_job_stages(engine, {baselines}, layout, progress);
  note(out, second);
  out.baselines_wall_s = seconds_since(baselines_start);
  k = 0;
  for (ConditionRuns& cr : out.conditions)
    for (int s = 0; s < protocol.seeds; ++s, ++k)
      cr.open_loop_at_graph_tempo.push_back(run_of(second.results[0][k], baselines.jobs[k]));
  for (; k < baselines.jobs.size(); ++k)
    out.noise.open_loop.push_back(run_of(second.results[0][k], baselines.jobs[k]));
  out.wall_time_s = seconds_since(wall_start);
  return out;
}

}  // namespace sg
