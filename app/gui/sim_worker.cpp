#include "app/gui/sim_worker.h"

#include <chrono>
#include <cmath>

#include "core/graph/graph_player.h"
#include "core/graph/graph_pruning.h"
#include "core/experiment/graph_runs.h"
#include "core/experiment/metrics.h"
#include "core/experiment/open_loop_run.h"
#include "core/sim/simulation.h"

namespace sg {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kPublishPeriod = 0.01;   // s of simulated time between publications
constexpr double kTrailPeriod = 0.02;     // s between COM trail points
constexpr double kGraphCopyPeriod = 0.1;  // s of wall time between graph copies
constexpr std::size_t kMaxTrail = 20000;  // points: 400 s of trail

const char* job_name(SimJobKind k) {
  switch (k) {
    case SimJobKind::Play:
      return "open-loop";
    case SimJobKind::Record:
      return "recording";
    case SimJobKind::Replay:
      return "graph replay";
    case SimJobKind::None:
      break;
  }
  return "idle";
}

}  // namespace

// Per-job bookkeeping on the worker thread (never touched by the UI).
struct JobState {
  SimJobKind kind = SimJobKind::None;
  double speed = 1.0;
  Clock::time_point wall_start;
  double sim_start = 0;
  double last_publish = -1e9;
  double last_trail = -1e9;
  Clock::time_point last_graph_copy;
  std::size_t copied_nodes = 0, copied_edges = 0;
  VelocityMeter velocity{kPublishPeriod};
  std::vector<Eigen::Vector3d> new_trail;
  std::vector<float> new_velocity;
};

namespace {
thread_local JobState* current_job = nullptr;
}

SimWorker::SimWorker(std::shared_ptr<const RobotModel> robot) : robot_(std::move(robot)) {
  thread_ = std::thread([this] { thread_main(); });
}

SimWorker::~SimWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    pending_.reset();
  }
  stop_ = true;
  paused_ = false;
  changed_.notify_all();
  thread_.join();
}

void SimWorker::start(SimRequest request) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(request);
  }
  stop_ = true;  // the running job (if any) ends at its next hook; the thread then takes this
  paused_ = false;
  changed_.notify_all();
}

void SimWorker::set_paused(bool paused) {
  paused_ = paused;
  {
    std::lock_guard lock(mutex_);
    shared_.paused = paused;
  }
  changed_.notify_all();
}

void SimWorker::step(double seconds) {
  {
    std::lock_guard lock(mutex_);
    step_until_ = shared_.time + seconds;
  }
  changed_.notify_all();
}

void SimWorker::stop() {
  {
    std::lock_guard lock(mutex_);
    pending_.reset();
  }
  stop_ = true;
  paused_ = false;
  changed_.notify_all();
}

void SimWorker::set_speed(double speed) {
  speed_ = speed;
}

bool SimWorker::busy() const {
  std::lock_guard lock(mutex_);
  return shared_.running || pending_.has_value();
}

bool SimWorker::wait_idle(double timeout_s) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                           [&] { return !shared_.running && !pending_; });
}

void SimWorker::sync(SimView& view) const {
  std::lock_guard lock(mutex_);
  // The trail and the velocity series only grow during a job: copy what is new.
  const bool same_job = view.job == shared_.job &&
                        view.com_trail.size() <= shared_.com_trail.size() &&
                        view.duration == shared_.duration;
  std::vector<Eigen::Vector3d> trail = std::move(view.com_trail);
  std::vector<float> velocity = std::move(view.velocity_cm_s);
  if (!same_job) {
    trail.clear();
    velocity.clear();
  }
  trail.insert(trail.end(), shared_.com_trail.begin() + static_cast<long>(trail.size()),
               shared_.com_trail.end());
  if (velocity.size() <= shared_.velocity_cm_s.size())
    velocity.insert(velocity.end(),
                    shared_.velocity_cm_s.begin() + static_cast<long>(velocity.size()),
                    shared_.velocity_cm_s.end());
  view.job = shared_.job;
  view.running = shared_.running;
  view.paused = shared_.paused;
  view.status = shared_.status;
  view.time = shared_.time;
  view.duration = shared_.duration;
  view.link_poses = shared_.link_poses;
  view.fsr_forces = shared_.fsr_forces;
  view.com_trail = std::move(trail);
  view.velocity_cm_s = std::move(velocity);
  view.terrain = shared_.terrain;
  view.graph = shared_.graph;
  view.graph_version = shared_.graph_version;
  view.current_node = shared_.current_node;
  view.result = shared_.result;
}

void SimWorker::thread_main() {
  for (;;) {
    SimRequest request;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      request = std::move(*pending_);
      pending_.reset();
      stop_ = false;
      step_until_ = -1.0;
      shared_ = SimView{};
      shared_.job = request.kind;
      shared_.running = true;
      shared_.duration = request.kind == SimJobKind::Record
                             ? request.runs * (request.motion.loop ? request.motion.period
                                                                   : request.motion.duration())
                             : request.seconds;
      shared_.status =
          std::string(job_name(request.kind)) + " [" + request.condition.to_string() + "]";
    }
    speed_ = request.speed;
    run_job(request);
  }
}

bool SimWorker::publish_and_continue(const Simulation& sim, double time) {
  JobState& job = *current_job;
  // Pacing: keep simulated time at speed x wall time (0: as fast as possible).
  const double speed = speed_.load();
  if (speed > 0) {
    const double ahead = (time - job.sim_start) / speed -
                         std::chrono::duration<double>(Clock::now() - job.wall_start).count();
    if (ahead > 0.002) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
  }
  if (speed != job.speed) {  // re-anchor the pacing clock when the speed changes
    job.speed = speed;
    job.wall_start = Clock::now();
    job.sim_start = time;
  }
  if (time - job.last_trail >= kTrailPeriod) {
    job.last_trail = time;
    job.new_trail.push_back(sim.center_of_mass());
  }
  if (time - job.last_publish >= kPublishPeriod - 1e-9) {
    job.last_publish = time;
    job.velocity.add(sim.center_of_mass());
    const double v = job.velocity.current();
    if (!std::isnan(v)) job.new_velocity.push_back(static_cast<float>(100.0 * v));
    std::lock_guard lock(mutex_);
    shared_.time = time;
    shared_.link_poses = sim.link_poses();
    shared_.fsr_forces = sim.fsr_forces();
    if (!shared_.terrain) shared_.terrain = std::make_shared<const Terrain>(sim.terrain());
    if (shared_.com_trail.size() + job.new_trail.size() <= kMaxTrail)
      shared_.com_trail.insert(shared_.com_trail.end(), job.new_trail.begin(), job.new_trail.end());
    job.new_trail.clear();
    shared_.velocity_cm_s.insert(shared_.velocity_cm_s.end(), job.new_velocity.begin(),
                                 job.new_velocity.end());
    job.new_velocity.clear();
  }
  // Pause: wait here, on the simulating thread, until resumed, stepped or stopped.
  if (paused_ && !(time < step_until_)) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !paused_ || stop_ || time < step_until_; });
    job.wall_start = Clock::now();
    job.sim_start = time;
  }
  return !stop_;
}

void SimWorker::run_job(const SimRequest& request) {
  JobState job;
  job.kind = request.kind;
  job.speed = speed_.load();
  job.wall_start = Clock::now();
  job.last_graph_copy = Clock::now() - std::chrono::seconds(1);
  current_job = &job;
  SimConfig config;
  config.seed = request.seed;
  std::string outcome;
  std::optional<RunResult> result;
  std::shared_ptr<const MotionGraph> final_graph;
  // Copies the graph for the UI when it changed, at most every kGraphCopyPeriod.
  auto offer_graph = [&](const MotionGraph& g, bool force) {
    const auto now = Clock::now();
    if (!force && (g.node_count() == job.copied_nodes && g.edge_count() == job.copied_edges))
      return;
    if (!force &&
        std::chrono::duration<double>(now - job.last_graph_copy).count() < kGraphCopyPeriod)
      return;
    job.last_graph_copy = now;
    job.copied_nodes = g.node_count();
    job.copied_edges = g.edge_count();
    auto copy = std::make_shared<const MotionGraph>(g);
    std::lock_guard lock(mutex_);
    shared_.graph = std::move(copy);
    ++shared_.graph_version;
  };
  try {
    switch (request.kind) {
      case SimJobKind::Play: {
        RunOptions o;
        o.duration = request.seconds;
        o.on_step = [&](const Simulation& sim, double t) { return publish_and_continue(sim, t); };
        result = run_open_loop(*robot_, request.motion, request.condition, config, o);
        break;
      }
      case SimJobKind::Record: {
        RecordOptions o;
        o.executions = request.runs;
        double t = 0;
        o.on_sample = [&](const MotionGraph& g, const Simulation& sim) {
          t += o.sample_period;
          offer_graph(g, false);
          return publish_and_continue(sim, t);
        };
        RecordResult r = record_graph(*robot_, request.motion, request.condition, config, o);
        if (!r.ok) outcome = "recording failed: " + r.error;
        final_graph = std::shared_ptr<const MotionGraph>(std::move(r.graph));
        {
          std::lock_guard lock(mutex_);
          shared_.graph = final_graph;
          ++shared_.graph_version;
        }
        if (outcome.empty())
          outcome = "recorded " + std::to_string(final_graph->node_count()) + " nodes, " +
                    std::to_string(final_graph->edge_count()) + " edges" +
                    (r.stopped ? " (stopped)" : "");
        break;
      }
      case SimJobKind::Replay: {
        if (!request.graph || request.graph->node_count() == 0)
          throw std::invalid_argument("no graph to replay: record or load one first");
        const MotionGraph pruned =
            request.graph->metadata().pruned ? *request.graph : prune(*request.graph);
        RunOptions o;
        o.duration = request.seconds;
        ReplayOptions r;
        r.noise_seed = request.seed;
        double t = 0;
        r.on_sample = [&](const Simulation& sim, const GraphPlayer& player) {
          t += pruned.metadata().sample_period;
          if (const ReplayTrace* trace = player.trace()) offer_graph(trace->graph(), false);
          {
            std::lock_guard lock(mutex_);
            shared_.current_node = player.command().nearest;
          }
          return publish_and_continue(sim, t);
        };
        ReplayResult rr = replay_graph(*robot_, pruned, request.condition, config, o, r);
        result = rr.run;
        if (rr.trace) {
          std::lock_guard lock(mutex_);
          shared_.graph = std::shared_ptr<const MotionGraph>(std::move(rr.trace));
          ++shared_.graph_version;
        }
        break;
      }
      case SimJobKind::None:
        break;
    }
    if (result) outcome = result->summary();
  } catch (const std::exception& e) {
    outcome = std::string(job_name(request.kind)) + " failed: " + e.what();
  }
  current_job = nullptr;
  {
    std::lock_guard lock(mutex_);
    shared_.running = false;
    shared_.paused = false;
    shared_.status = outcome;
    shared_.result = result;
  }
  changed_.notify_all();
}

}  // namespace sg
