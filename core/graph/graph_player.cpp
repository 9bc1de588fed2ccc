#include "core/graph/graph_player.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sg {

namespace {

// Clocks accumulated as k * dt drift by far less than this; it keeps a command of exactly
// n samples from lasting n + 1 because of rounding.
constexpr double kClockTolerance = 1e-9;

double default_Theta(const MotionGraph& graph) {
  const double period = graph.metadata().period;
  return period > 0.0 ? 0.9 * period : std::numeric_limits<double>::infinity();
}

}  // namespace

GraphPlayer::GraphPlayer(const MotionGraph& graph, PlayerParams params)
    : graph_(graph),
      params_(params),
      Theta_(params.Theta >= 0.0 ? params.Theta : default_Theta(graph)),
      sample_period_(params.sample_period > 0.0 ? params.sample_period
                                                : graph.metadata().sample_period),
      index_(make_nearest_node_index(params.index, graph.normaliser().metric())) {
  if (graph_.node_count() == 0) throw std::invalid_argument("GraphPlayer: the graph is empty");
  if (!(params_.T_C > 0.0) || !std::isfinite(params_.T_C)) {
    throw std::invalid_argument("GraphPlayer: T_C must be finite and > 0");
  }
  std::vector<double> centres;
  centres.reserve(graph_.node_count() * graph_.normaliser().dimension());
  for (const Node& n : graph_.nodes())
    centres.insert(centres.end(), n.centre.begin(), n.centre.end());
  index_->add_many(centres);
  if (params_.record_trace) trace_ = std::make_unique<ReplayTrace>(graph_, params_.index);
}

GraphPlayer::~GraphPlayer() = default;

void GraphPlayer::begin(const Eigen::VectorXd& angles, const Eigen::VectorXd& forces, double now,
                        double virtual_time) {
  const SensoryState sensed{angles, forces, graph_.normaliser().cycle_time(virtual_time)};
  graph_.normaliser().normalise(sensed);  // checks the sizes before anything changes
  virtual_time_ = sensed.time;
  targets_ = angles;
  has_command_ = false;
  command_ = MotorCommand{};
  stats_ = PlayerStats{};
  started_ = true;
  if (trace_) trace_->begin(sensed, now);
}

bool GraphPlayer::command_finished(double now) const {
  return now - command_.issued_at + kClockTolerance >= command_.duration;
}

const Eigen::VectorXd& GraphPlayer::step(const Eigen::VectorXd& angles,
                                         const Eigen::VectorXd& forces, double now) {
  if (!started_) throw std::logic_error("GraphPlayer::step before begin");
  const SensoryState sensed{angles, forces, virtual_time_};
  if (trace_) trace_->observe(sensed, now);
  if (!has_command_ || command_finished(now)) {
    if (has_command_ && command_.kind != CommandKind::Hold) {
      ++stats_.transitions;
      stats_.transition_time_sum += now - command_.issued_at;
    }
    decide(sensed, now);
  }
  const double end_of_hold = now - command_.issued_at + sample_period_;
  targets_ = end_of_hold + kClockTolerance >= command_.duration
                 ? command_.to
                 : command_.at_fraction(end_of_hold / command_.duration);
  return targets_;
}

void GraphPlayer::decide(const SensoryState& sensed, double now) {
  const Eigen::VectorXd s = graph_.normaliser().normalise(sensed);
  const auto c = index_->nearest(s);  // the graph is not empty, so there is one
  MotorCommand cmd;
  cmd.issued_at = now;
  cmd.nearest = c->index;
  cmd.nearest_distance = c->distance;
  cmd.inside_delta = c->distance <= graph_.metadata().Delta;

  // A transition that failed: the last command took an edge out of this very node and the
  // robot is still in it. Taking the same edge again could repeat for ever (the time
  // component is t* = the head's time, which is within Delta of the tail), so the state is
  // treated as unknown and the virtual-time rule moves the motion on, the loop-avoidance the
  // paper gives its else-branch (docs/interpretation.md, (3b)).
  const bool stalled = cmd.inside_delta && has_command_ && command_.kind == CommandKind::Edge &&
                       command_.edge && graph_.edge(*command_.edge).from == c->index;
  if (stalled) ++stats_.stalled_edges;
  const std::optional<EdgeId> h =
      cmd.inside_delta && !stalled ? graph_.heaviest_out_edge(c->index) : std::nullopt;
  if (h) {
    const Edge& edge = graph_.edge(*h);
    cmd.kind = CommandKind::Edge;
    cmd.edge = h;
    cmd.target = edge.to;
    cmd.from = graph_.node(edge.from).angles;
    cmd.to = graph_.node(edge.to).angles;
    cmd.duration = std::max(edge.dwell.mode(), sample_period_);
    ++stats_.edge_commands;
  } else {
    const double t_star = virtual_time_;
    const double Theta = Theta_;
    const auto& nodes = graph_.nodes();
    const auto d = index_->nearest(s, [&](std::size_t i) {
      return nodes[i].time > t_star || nodes[i].time - t_star < -Theta;
    });
    if (d) {
      cmd.kind = CommandKind::Reach;
      cmd.target = d->index;
      cmd.from = sensed.angles;
      cmd.to = graph_.node(d->index).angles;
      ++stats_.reach_commands;
    } else {
      cmd.kind = CommandKind::Hold;
      cmd.from = targets_;
      cmd.to = targets_;
      ++stats_.hold_commands;
    }
    cmd.duration = std::max(params_.T_C, sample_period_);
  }
  if (cmd.target) {
    // "When a motor command is issued the current time is assumed to be the time of the
    // target node, whether the target state was actually reached or not."
    virtual_time_ = graph_.node(*cmd.target).time;
    if (hook_) hook_(cmd.to);
  }
  command_ = std::move(cmd);
  has_command_ = true;
}

}  // namespace sg
