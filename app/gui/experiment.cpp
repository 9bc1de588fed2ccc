#include "app/gui/experiment.h"

#include <stdexcept>

#include "keyframes/io/input_error.h"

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

SimRequest Experiment::request(SimJobKind kind) const {
  check_condition(condition_error_);
  SimRequest r;
  r.kind = kind;
  r.condition = condition_;
  r.seed = seed;
  r.speed = speed;
  return r;
}

void Experiment::start(SimRequest r, std::uint64_t job_base, bool adopted) {
  worker_.start(std::move(r));
  job_base_ = job_base;
  job_adopted_ = adopted;
}

void Experiment::play(const Motion& motion, double seconds) {
  SimRequest r = request(SimJobKind::Play);
  if (condition_.servo_noise)
    throw std::invalid_argument(
        "the 'noise' condition applies to graph replay: an open-loop run has no servo noise");
  r.motion = motion;
  r.seconds = seconds;
  start(std::move(r), 0, true);
}

void Experiment::record(const Motion& motion, int run_count) {
  SimRequest r = request(SimJobKind::Record);
  if (condition_.servo_noise)
    throw std::invalid_argument("the 'noise' condition applies to graph replay, not recording");
  r.motion = motion;
  r.runs = run_count;
  // Its graph takes over the view once the recording ends (sync()).
  start(std::move(r), next_base_++, false);
}

void Experiment::replay(double seconds) {
  SimRequest r = request(SimJobKind::Replay);
  if (!graph_) throw std::invalid_argument("no graph to replay: record or open one first");
  r.graph = graph_;
  r.seconds = seconds;
  start(std::move(r), graph_base_, true);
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
