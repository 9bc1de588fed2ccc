#include "app/gui/experiment.h"

#include <stdexcept>

#include "keyframes/input_error.h"

namespace sg {

Experiment::Experiment(std::shared_ptr<const RobotModel> robot)
    : robot_(robot), worker_(std::move(robot)) {}

void Experiment::set_condition(const std::string& spec) {
  condition_text_ = spec;
  try {
    condition_ = Condition::parse(spec, "condition");
    condition_error_.clear();
  } catch (const InputError& e) {
    condition_error_ = e.reason();
  }
}

void Experiment::set_speed(double s) {
  speed = s;
  worker_.set_speed(s);
}

namespace {
void check_condition(const std::string& error) {
  if (!error.empty()) throw std::invalid_argument("condition: " + error);
}
}  // namespace

void Experiment::play(const Motion& motion, double seconds) {
  check_condition(condition_error_);
  if (condition_.servo_noise)
    throw std::invalid_argument(
        "the 'noise' condition applies to graph replay: an open-loop run has no servo noise");
  SimRequest r;
  r.kind = SimJobKind::Play;
  r.motion = motion;
  r.condition = condition_;
  r.seed = seed;
  r.seconds = seconds;
  r.speed = speed;
  worker_.start(std::move(r));
  job_base_ = 0;
  job_adopted_ = true;
}

void Experiment::record(const Motion& motion, int run_count) {
  check_condition(condition_error_);
  if (condition_.servo_noise)
    throw std::invalid_argument("the 'noise' condition applies to graph replay, not recording");
  SimRequest r;
  r.kind = SimJobKind::Record;
  r.motion = motion;
  r.condition = condition_;
  r.seed = seed;
  r.runs = run_count;
  r.speed = speed;
  worker_.start(std::move(r));
  job_base_ = next_base_++;
  job_adopted_ = false;
}

void Experiment::replay(double seconds) {
  check_condition(condition_error_);
  if (!graph_) throw std::invalid_argument("no graph to replay: record or open one first");
  SimRequest r;
  r.kind = SimJobKind::Replay;
  r.graph = graph_;
  r.condition = condition_;
  r.seed = seed;
  r.seconds = seconds;
  r.speed = speed;
  worker_.start(std::move(r));
  job_base_ = graph_base_;
  job_adopted_ = true;
}

void Experiment::sync() {
  worker_.sync(view_);
  if (!job_adopted_ && view_.job == SimJobKind::Record && !view_.running && !worker_.busy() &&
      view_.graph) {
    graph_ = view_.graph;
    graph_label_ = "recorded here (" + std::to_string(graph_->metadata().executions) + " runs, " +
                   view_.status + ")";
    graph_base_ = job_base_;
    job_adopted_ = true;
  }
}

void Experiment::set_graph(std::shared_ptr<const MotionGraph> graph, std::string label) {
  graph_ = std::move(graph);
  graph_label_ = std::move(label);
  graph_base_ = next_base_++;
  // A job's graph no longer takes over the view: show the one just opened.
  worker_.stop();
  job_base_ = 0;
  job_adopted_ = true;
  view_.graph.reset();
}

DisplayedGraph Experiment::displayed_graph() const {
  const bool job_graph = (view_.job == SimJobKind::Record || view_.job == SimJobKind::Replay) &&
                         view_.graph && job_base_ != 0;
  if (job_graph) return {view_.graph, job_base_, view_.job == SimJobKind::Replay};
  return {graph_, graph_base_, false};
}

}  // namespace sg
