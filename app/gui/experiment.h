// The experiment panel's state without any drawing: the condition, seed and run counts, the
// simulation thread (SimWorker) and the graph the app works with — loaded from a file or
// recorded here — plus which graph the graph view should show. sync() is the frame's one sync
// point with the simulation thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "app/gui/sim_worker.h"

namespace sg {

// The graph the graph view shows, and the layout family it belongs to: a recording and the
// graph it ends with share a base, and a replay's trace shares the base of the graph it
// replays, so that the trace is drawn on the offline layout (render/online_placement.h).
struct DisplayedGraph {
  std::shared_ptr<const MotionGraph> graph;  // null: nothing to show
  std::uint64_t base = 0;
  bool trace = false;  // a replay's trace: visited / unvisited / online-only are shown
};

class Experiment {
 public:
  explicit Experiment(std::shared_ptr<const RobotModel> robot);

  // Condition text as typed; an unparsable one is kept with its error and not used.
  void set_condition(const std::string& spec);
  const std::string& condition_text() const { return condition_text_; }
  const std::string& condition_error() const { return condition_error_; }
  const Condition& condition() const { return condition_; }

  std::uint64_t seed = 1;
  int runs = 5;
  double play_seconds = 10;
  double replay_seconds = 10;
  double speed = 1.0;  // 0 = as fast as possible (headless)

  // Jobs; each stops the running one. Throw std::invalid_argument for what cannot start (a
  // bad condition, no graph to replay) without touching the running job.
  void play(const Motion& motion, double seconds);
  void record(const Motion& motion, int runs);
  void replay(double seconds);
  void pause(bool paused) { worker_.set_paused(paused); }
  // A job runs or has been asked for and not yet taken by the simulation thread (view() says
  // so only after the next sync), and whether it is paused, as of now.
  bool job_active() const { return worker_.busy(); }
  bool paused() const { return worker_.paused(); }
  void stop() { worker_.stop(); }
  // While paused: advance `seconds` of simulated time, then pause again.
  void step(double seconds) { worker_.step(seconds); }
  void set_speed(double s);
  bool wait_idle(double timeout_s) const { return worker_.wait_idle(timeout_s); }

  // The frame's sync point. When a recording has finished, its graph becomes the app's graph.
  void sync();
  const SimView& view() const { return view_; }

  // The graph to replay: the last one recorded or loaded.
  const std::shared_ptr<const MotionGraph>& graph() const { return graph_; }
  const std::string& graph_label() const { return graph_label_; }
  // Tells one graph() from the next (0 while there is none): what the graph's Save as belongs to.
  std::uint64_t graph_id() const { return graph_ ? graph_base_ : 0; }
  void set_graph(std::shared_ptr<const MotionGraph> graph, std::string label);
  DisplayedGraph displayed_graph() const;

 private:
  // A request of this kind with the panel's condition, seed and speed (throws on a bad
  // condition), and starting it with the graph base its view will use.
  SimRequest request(SimJobKind kind) const;
  void start(SimRequest r, std::uint64_t job_base, bool adopted);

  std::shared_ptr<const RobotModel> robot_;
  SimWorker worker_;
  SimView view_;
  std::string condition_text_ = "flat";
  std::string condition_error_;
  Condition condition_;
  std::shared_ptr<const MotionGraph> graph_;
  std::string graph_label_;
  std::uint64_t graph_base_ = 0;
  std::uint64_t next_base_ = 1;
  std::uint64_t job_base_ = 0;  // base of the running (or last) job's graph
  bool job_adopted_ = true;     // a finished recording's graph has become graph_
};

}  // namespace sg
