#include "app/gui/sim_worker.h"

#include <chrono>
#include <cmath>

#include "core/experiment/com_trail.h"
#include "core/experiment/graph_runs.h"
#include "core/experiment/metrics.h"
#include "core/experiment/open_loop_run.h"
#include "core/graph/graph_player.h"
#include "core/graph/graph_pruning.h"
#include "core/sim/simulation.h"

namespace sg {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kPublishPeriod = 0.01;   // s of simulated time between publications
constexpr double kGraphCopyPeriod = 0.1;  // s of wall time between graph copies
constexpr std::size_t kMaxTrail = 20000;  // points: 400 s of trail

const char* job_label(SimJobKind k) {
  return sim_job_names(k).label;
}

}  // namespace

SimJobNames sim_job_names(SimJobKind kind) {
  switch (kind) {
    case SimJobKind::Play:
      return {"play", "open-loop"};
    case SimJobKind::Record:
      return {"record", "recording"};
    case SimJobKind::Replay:
      return {"replay", "graph replay"};
    case SimJobKind::None:
      break;
  }
  return {"none", "idle"};
}

// Per-job bookkeeping on the worker thread (never touched by the UI), handed to the publishing
// observer explicitly.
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
  double time = 0;  // motion time published, s; goes on across the runs of a recording
  const MotionGraph* live_graph = nullptr;  // recording: the graph so far
  const GraphPlayer* player = nullptr;      // replay: current node and trace
  std::optional<NodeId> current_node;       // replay: published with the poses
};

// The app's observer of the run loop: publishes the job's state for the UI (poses, trail,
// v(t), the growing graph or the replay's trace and current node) and honours pause and stop.
class SimWorkerPublisher : public RunObserver {
 public:
  SimWorkerPublisher(SimWorker& worker, JobState& job, double dt)
      : worker_(worker), job_(job), dt_(dt) {}

  // A recording's runs follow each other on one clock.
  void begin(const Simulation& /*sim*/) override { run_start_ = job_.time; }

  bool after_step(const Simulation& sim, long steps_done) override {
    job_.time = run_start_ + static_cast<double>(steps_done) * dt_;
    if (job_.live_graph) worker_.offer_graph(job_, *job_.live_graph, false);
    if (job_.player) {
      if (const ReplayTrace* trace = job_.player->trace())
        worker_.offer_graph(job_, trace->graph(), false);
      job_.current_node = job_.player->command().nearest;
    }
    return worker_.publish_and_continue(job_, sim, job_.time);
  }

 private:
  SimWorker& worker_;
  JobState& job_;
  double dt_;
  double run_start_ = 0;
};

SimWorker::SimWorker(std::shared_ptr<const RobotModel> robot) : robot_(std::move(robot)) {
  thread_ = std::thread([this] { thread_main(); });
}

SimWorker::~SimWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
    pending_.reset();
    stop_ = true;
    paused_ = false;
  }
  changed_.notify_all();
  thread_.join();
}

void SimWorker::start(SimRequest request) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(request);
    stop_ = true;  // the running job (if any) ends at its next step; the thread then takes this
    paused_ = false;
  }
  changed_.notify_all();
}

void SimWorker::set_paused(bool paused) {
  {
    std::lock_guard lock(mutex_);
    paused_ = paused;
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
    stop_ = true;
    paused_ = false;
  }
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
  // The trail and the velocity series only grow during a job: copy what is new. A new job
  // (another id) starts them afresh.
  std::vector<Eigen::Vector3d> trail = std::move(view.com_trail);
  std::vector<float> velocity = std::move(view.velocity_cm_s);
  if (view.job_id != shared_.job_id || trail.size() > shared_.com_trail.size() ||
      velocity.size() > shared_.velocity_cm_s.size()) {
    trail.clear();
    velocity.clear();
  }
  trail.insert(trail.end(), shared_.com_trail.begin() + static_cast<long>(trail.size()),
               shared_.com_trail.end());
  velocity.insert(velocity.end(),
                  shared_.velocity_cm_s.begin() + static_cast<long>(velocity.size()),
                  shared_.velocity_cm_s.end());
  view.job = shared_.job;
  view.job_id = shared_.job_id;
  view.running = shared_.running;
  view.paused = shared_.paused;
  view.status = shared_.status;
  view.time = shared_.time;
  view.duration = shared_.duration;
  view.link_poses = shared_.link_poses;
  view.joint_angles = shared_.joint_angles;
  view.fsr_forces = shared_.fsr_forces;
  view.last_push = shared_.last_push;
  view.last_push_time = shared_.last_push_time;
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
      shared_.job_id = ++jobs_started_;
      shared_.running = true;
      shared_.paused = paused_;  // paused before the thread took it (Space twice in a frame)
      shared_.duration = request.kind == SimJobKind::Record
                             ? request.runs * (request.motion.loop ? request.motion.period
                                                                   : request.motion.duration())
                             : request.seconds;
      shared_.status =
          std::string(job_label(request.kind)) + " [" + request.condition.to_string() + "]";
    }
    speed_ = request.speed;
    run_job(request);
  }
}

void SimWorker::offer_graph(JobState& job, const MotionGraph& g, bool force) {
  // Copies the graph for the UI when it changed, at most every kGraphCopyPeriod.
  if (!force && g.node_count() == job.copied_nodes && g.edge_count() == job.copied_edges) return;
  const auto now = Clock::now();
  if (!force && std::chrono::duration<double>(now - job.last_graph_copy).count() < kGraphCopyPeriod)
    return;
  job.last_graph_copy = now;
  job.copied_nodes = g.node_count();
  job.copied_edges = g.edge_count();
  auto copy = std::make_shared<const MotionGraph>(g);
  std::lock_guard lock(mutex_);
  shared_.graph = std::move(copy);
  ++shared_.graph_version;
}

bool SimWorker::publish_and_continue(JobState& job, const Simulation& sim, double time) {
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
    shared_.joint_angles = sim.joint_angles();
    shared_.fsr_forces = sim.fsr_forces();
    if (const Eigen::Vector3d push = sim.push_force(); push.squaredNorm() > 0) {
      shared_.last_push = push;
      shared_.last_push_time = time;
    }
    if (job.player) shared_.current_node = job.current_node;
    if (!shared_.terrain) shared_.terrain = std::make_shared<const Terrain>(sim.terrain());
    if (shared_.com_trail.size() + job.new_trail.size() <= kMaxTrail)
      shared_.com_trail.insert(shared_.com_trail.end(), job.new_trail.begin(), job.new_trail.end());
    job.new_trail.clear();
    shared_.velocity_cm_s.insert(shared_.velocity_cm_s.end(), job.new_velocity.begin(),
                                 job.new_velocity.end());
    job.new_velocity.clear();
  }
  // Pause: wait here, on the simulating thread, until resumed, stepped or stopped. The
  // predicate reads what start(), stop(), set_paused() and step() write under this mutex.
  if (paused_ && !(time < step_until_)) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !paused_ || stop_ || time < step_until_; });
    job.wall_start = Clock::now();
    job.sim_start = time;
  }
  return !stop_;
}

void SimWorker::publish_final_graph(std::shared_ptr<const MotionGraph> graph) {
  std::lock_guard lock(mutex_);
  shared_.graph = std::move(graph);
  ++shared_.graph_version;
}

void SimWorker::run_job(const SimRequest& request) {
  JobState job;
  job.kind = request.kind;
  job.speed = speed_.load();
  job.wall_start = Clock::now();
  job.last_graph_copy = Clock::now() - std::chrono::seconds(1);
  SimConfig config;
  config.seed = request.seed;
  SimWorkerPublisher publisher(*this, job, config.dt);
  std::string outcome;
  std::optional<RunResult> result;
  try {
    switch (request.kind) {
      case SimJobKind::Play: {
        RunOptions o;
        o.duration = request.seconds;
        o.observers = {&publisher};
        result = run_open_loop(*robot_, request.motion, request.condition, config, o);
        break;
      }
      case SimJobKind::Record: {
        RecordOptions o;
        o.executions = request.runs;
        o.observers = {&publisher};
        GraphRecording recording(*robot_, request.motion, request.condition, config, o);
        job.live_graph = &recording.graph();
        RecordResult r = recording.run();
        job.live_graph = nullptr;
        if (!r.ok) outcome = "recording failed: " + r.error;
        auto final_graph = std::shared_ptr<const MotionGraph>(std::move(r.graph));
        publish_final_graph(final_graph);
        if (outcome.empty())
          outcome = "recorded " + std::to_string(final_graph->node_count()) + " nodes, " +
                    std::to_string(final_graph->edge_count()) + " edges" +
                    (r.stopped ? " (stopped)" : "");
        break;
      }
      case SimJobKind::Replay: {
        if (!request.graph || request.graph->node_count() == 0)
          throw std::invalid_argument("no graph to replay: record or load one first");
        const MotionGraph pruned = prune_unless_pruned(*request.graph);
        RunOptions o;
        o.duration = request.seconds;
        o.observers = {&publisher};
        ReplayOptions r;
        r.noise_seed = request.seed;
        GraphReplay replay(*robot_, pruned, request.condition, config, o, r);
        job.player = &replay.player();
        ReplayResult rr = replay.run();
        job.player = nullptr;
        result = rr.run;
        if (rr.trace) publish_final_graph(std::shared_ptr<const MotionGraph>(std::move(rr.trace)));
        break;
      }
      case SimJobKind::None:
        break;
    }
    if (result) outcome = result->summary();
  } catch (const std::exception& e) {
    outcome = std::string(job_label(request.kind)) + " failed: " + e.what();
  }
  {
    std::lock_guard lock(mutex_);
    shared_.running = false;
    shared_.paused = false;
    shared_.status = outcome;
    if (result) shared_.result = std::make_shared<const RunResult>(std::move(*result));
  }
  changed_.notify_all();
}

}  // namespace sg
