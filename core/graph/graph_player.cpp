#include "core/graph/graph_player.h"

#include "core/graph/node_centre_index.h"
#include "core/graph/virtual_time_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sg {

namespace {

// Clocks accumulated as k * dt drift by far less than this; it keeps a command of exactly
// n samples from lasting n + 1 because of rounding.
constexpr double kClockTolerance = 1e-9;

}  // namespace

GraphPlayer::GraphPlayer(const MotionGraph& graph, PlayerParams params)
    : graph_(graph),
      params_(params),
      time_rule_(graph.metadata(), params.Theta),
      sample_period_(params.sample_period > 0.0 ? params.sample_period
                                                : graph.metadata().sample_period),
      index_(index_node_centres(graph, params.index)) {
  if (graph_.node_count() == 0) throw std::invalid_argument("GraphPlayer: the graph is empty");
  if (!(params_.T_C > 0.0) || !std::isfinite(params_.T_C)) {
    throw std::invalid_argument("GraphPlayer: T_C must be finite and > 0");
  }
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
  stats_.decisions = DecisionCounts(graph_.normaliser().dimension());
  decisions_.clear();
  begun_at_ = now;
  started_ = true;
  if (trace_) trace_->begin(sensed, now, params_.trace_commands ? targets_ : Eigen::VectorXd());
}

// No node within the horizon of the time rule (a gap in the recorded times longer than the
// horizon): the node that comes next in motion time, so the motion goes on instead of
// holding for ever. None for a motion that is not periodic and has run past its last node.
std::optional<NodeId> GraphPlayer::next_node_in_time(double t_star) const {
  std::optional<NodeId> best;
  double best_ahead = 0.0;
  for (const Node& n : graph_.nodes()) {
    const double ahead = time_rule_.time_ahead(n.time, t_star);
    if (!(ahead > 0.0)) continue;
    if (!best || ahead < best_ahead) {
      best = n.id;
      best_ahead = ahead;
    }
  }
  return best;
}

const Eigen::VectorXd& GraphPlayer::command_angles(NodeId id) const {
  return params_.command_recorded_targets ? graph_.commanded_or_sensed(id) : graph_.node(id).angles;
}

bool GraphPlayer::command_finished(double now) const {
  return now - command_.issued_at + kClockTolerance >= command_.duration;
}

const Eigen::VectorXd& GraphPlayer::step(const Eigen::VectorXd& angles,
                                         const Eigen::VectorXd& forces, double now) {
  if (!started_) throw std::logic_error("GraphPlayer::step before begin");
  const double state_time =
      params_.advancing_state_time && has_command_
          ? graph_.normaliser().cycle_time(virtual_time_ + now - command_.issued_at)
          : virtual_time_;
  const SensoryState sensed{angles, forces, state_time};
  if (trace_) trace_->observe(sensed, now, params_.trace_commands ? targets_ : Eigen::VectorXd());
  stats_.elapsed = now + sample_period_ - begun_at_;  // this sample's targets hold one period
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
  auto c = index_->nearest(s);  // the graph is not empty, so there is one
  // The protection rule of online learning: inside the hypercube of an Offline node, the
  // Offline node decides, so Online nodes only extend the graph where the recording's does
  // not reach (online_learning.h).
  if (graph_.node(c->index).origin == Origin::Online) {
    const auto& nodes = graph_.nodes();
    const auto offline =
        index_->nearest(s, [&](std::size_t i) { return nodes[i].origin == Origin::Offline; });
    if (offline && offline->distance <= graph_.metadata().Delta) c = offline;
  }
  MotorCommand cmd;
  cmd.issued_at = now;
  cmd.nearest = c->index;
  cmd.nearest_distance = c->distance;
  cmd.inside_delta = c->distance <= graph_.metadata().Delta;
  cmd.distance_axis = distance_axis(s, c->index);

  // Inside Delta, the heaviest out-edge whose head is later than t* (the virtual-time rule,
  // virtual_time_rule.h). This also covers a transition that failed: after an edge c -> b,
  // t* is b's time, so if the robot is still in c the same edge is not taken again and the
  // else-branch moves the motion on (docs/interpretation.md, (3b) and (10)).
  const bool stalled = cmd.inside_delta && has_command_ && command_.kind == CommandKind::Edge &&
                       command_.edge && graph_.edge(*command_.edge).from == c->index;
  if (stalled) ++stats_.stalled_edges;
  const std::optional<EdgeId> h =
      cmd.inside_delta ? protected_later_out_edge(graph_, c->index, virtual_time_, time_rule_,
                                                  params_.online_share_cap)
                       : std::nullopt;
  if (h) {
    const Edge& edge = graph_.edge(*h);
    cmd.kind = CommandKind::Edge;
    cmd.edge = h;
    cmd.target = edge.to;
    cmd.from = command_angles(edge.from);
    cmd.to = command_angles(edge.to);
    cmd.duration = std::max(edge.dwell.mode(), sample_period_);
    if (params_.edge_shape) cmd.shape = edge.shape;
    ++stats_.edge_commands;
  } else {
    const double t_star = virtual_time_;
    const auto& nodes = graph_.nodes();
    std::optional<NodeId> d;
    if (const auto found = index_->nearest(
            s, [&](std::size_t i) { return time_rule_.is_later(nodes[i].time, t_star); }))
      d = found->index;
    else
      d = next_node_in_time(t_star);
    if (d) {
      cmd.kind = CommandKind::Reach;
      cmd.target = *d;
      cmd.from = params_.reach_from_targets ? targets_ : sensed.angles;
      cmd.to = command_angles(*d);
      ++stats_.reach_commands;
    } else {
      cmd.kind = CommandKind::Hold;
      cmd.from = targets_;
      cmd.to = targets_;
      ++stats_.hold_commands;
    }
    cmd.duration = std::max(params_.T_C, sample_period_);
    if (d && params_.reach_takes_time_ahead)
      cmd.duration = std::clamp(time_rule_.time_ahead(graph_.node(*d).time, t_star), sample_period_,
                                cmd.duration);
  }
  const double t_star_before = virtual_time_;
  if (cmd.target) {
    // "When a motor command is issued the current time is assumed to be the time of the
    // target node, whether the target state was actually reached or not."
    virtual_time_ = graph_.node(*cmd.target).time;
    if (hook_) hook_(cmd.to);
  }
  note_decision(cmd, t_star_before);
  command_ = std::move(cmd);
  has_command_ = true;
}

// The coordinate where ||s_c - s||_inf is reached (the first, on ties).
std::size_t GraphPlayer::distance_axis(const Eigen::VectorXd& s, NodeId c) const {
  const StateMetric& metric = index_->metric();
  const Eigen::VectorXd& centre = graph_.node(c).centre;
  std::size_t best = 0;
  double best_distance = -1.0;
  for (std::size_t k = 0; k < metric.dimension(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double d = metric.axis_distance(k, s[i], centre[i]);
    if (d > best_distance) best = k, best_distance = d;
  }
  return best;
}

void GraphPlayer::note_decision(const MotorCommand& cmd, double t_star_before) {
  Decision d;
  d.clock = cmd.issued_at;
  d.branch = cmd.kind == CommandKind::Edge   ? DecisionBranch::Edge
             : cmd.kind == CommandKind::Hold ? DecisionBranch::Hold
             : cmd.inside_delta              ? DecisionBranch::InsideNoEdge
                                             : DecisionBranch::OutsideReach;
  d.nearest = cmd.nearest;
  d.distance = cmd.nearest_distance;
  d.distance_axis = cmd.distance_axis;
  d.target = cmd.target;
  d.t_star_before = t_star_before;
  d.t_star_after = virtual_time_;
  d.duration = cmd.duration;
  stats_.decisions.add(d);
  if (cmd.target)
    stats_.virtual_time_advance += time_rule_.time_ahead(d.t_star_after, t_star_before);
  if (params_.record_decisions) decisions_.push_back(d);
}

}  // namespace sg
