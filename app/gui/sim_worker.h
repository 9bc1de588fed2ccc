// The desktop app's simulation thread. The UI never blocks on physics: it queues requests
// (play, record, replay, pause, stop) and, once per frame, copies the latest published state
// at one sync point (MuJoCo simulate's pattern: one mutex, pending requests applied in one
// place, rendering after the lock is released).
//
// The worker runs the same core functions as the command line (run_open_loop, GraphRecording,
// GraphReplay) with one more observer of the run loop that publishes, so what the app shows
// is exactly what `sensegraph play/record/replay` computes.
//
// Threading: every flag the simulating thread waits on (stop, pause, step) is written under
// mutex_, the mutex of that wait, so a notify cannot fall between its check and its wait.
// Each job has an id, so the UI tells a new job from the previous one (STYLE.md, 9).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/experiment/run_result.h"
#include "core/graph/motion_graph.h"
#include "core/robot/robot_model.h"
#include "core/sim/condition.h"
#include "core/sim/terrain.h"
#include "keyframes/motion.h"

namespace sg {

class Simulation;
struct JobState;

enum class SimJobKind { None, Play, Record, Replay };

// The one name table of job kinds: a short name (frame info, scripts) and what the status line
// says ("open-loop [flat]").
struct SimJobNames {
  const char* name;
  const char* label;
};
SimJobNames sim_job_names(SimJobKind kind);

// What the UI draws, as of the last publication.
struct SimView {
  SimJobKind job = SimJobKind::None;
  std::uint64_t job_id = 0;  // 0 before the first job; each start() makes a new one
  bool running = false;
  bool paused = false;
  std::string status;  // one line: what runs, or how the last job ended
  double time = 0;     // simulated motion time of the job, s
  double duration = 0;
  std::vector<Eigen::Isometry3d> link_poses;  // empty before the first job
  Eigen::VectorXd joint_angles;               // the encoders' readings, rad (empty likewise)
  Eigen::VectorXd fsr_forces;
  std::vector<Eigen::Vector3d> com_trail;  // one point per 20 ms
  // The last push=F@T push seen (world force, N) and the motion time it was last acting; the
  // viewport draws it a little longer than its 100 ms (kPushShownSeconds) so that it is seen.
  Eigen::Vector3d last_push = Eigen::Vector3d::Zero();
  double last_push_time = -1;
  std::vector<float> velocity_cm_s;  // v(t) per 10 ms from 2T on (plot)
  std::shared_ptr<const Terrain> terrain;
  // Recording: the graph so far (nodes and edges appear as they are made). Replay: the
  // trace (offline nodes with online visits, online-only states). version changes whenever
  // the pointer does.
  std::shared_ptr<const MotionGraph> graph;
  std::uint64_t graph_version = 0;
  std::optional<NodeId> current_node;  // replay: nearest node of the last decision
  // The finished job's metrics; shared, so that a frame's sync copies a pointer and not the
  // result's v(t) series.
  std::shared_ptr<const RunResult> result;
};

struct SimRequest {
  SimJobKind kind = SimJobKind::Play;
  Motion motion;                             // Play, Record
  std::shared_ptr<const MotionGraph> graph;  // Replay (pruned or not)
  Condition condition;
  std::uint64_t seed = 1;
  double seconds = 10;  // Play, Replay
  int runs = 5;         // Record: executions
  double speed = 1.0;   // simulated seconds per wall second; 0 = as fast as possible
};

class SimWorker {
 public:
  explicit SimWorker(std::shared_ptr<const RobotModel> robot);
  ~SimWorker();  // stops the job and joins the thread
  SimWorker(const SimWorker&) = delete;
  SimWorker& operator=(const SimWorker&) = delete;

  // Starts a job; a job already running is stopped first. Returns at once.
  void start(SimRequest request);
  void set_paused(bool paused);
  // While paused: runs `seconds` more of simulated time, then holds again (the transport's
  // step button).
  void step(double seconds);
  void stop();
  void set_speed(double speed);
  bool busy() const;
  bool paused() const { return paused_; }
  // Blocks until no job runs (the headless script's `wait`); false after timeout_s.
  bool wait_idle(double timeout_s) const;

  // The sync point: copies the published state into view (cheap: poses, new trail points,
  // the graph pointer). Called once per UI frame.
  void sync(SimView& view) const;

 private:
  void thread_main();
  void run_job(const SimRequest& request);
  friend class SimWorkerPublisher;
  void offer_graph(JobState& job, const MotionGraph& graph, bool force);
  void publish_final_graph(std::shared_ptr<const MotionGraph> graph);
  // Called from the job's observer: publish, honour pause, report whether to go on.
  bool publish_and_continue(JobState& job, const Simulation& sim, double time);

  std::shared_ptr<const RobotModel> robot_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<SimRequest> pending_;  // the next job, taken by the thread
  SimView shared_;                     // published state, under mutex_
  std::uint64_t jobs_started_ = 0;     // under mutex_: the id of the last job taken
  bool quit_ = false;                  // under mutex_
  // Written under mutex_ (the pause wait's); atomics so that the simulating thread can read
  // them at every step without the lock.
  std::atomic<bool> stop_{false};
  std::atomic<bool> paused_{false};
  std::atomic<double> step_until_{-1.0};  // paused jobs run while their time is below this
  std::atomic<double> speed_{1.0};
  std::thread thread_;
};

}  // namespace sg
