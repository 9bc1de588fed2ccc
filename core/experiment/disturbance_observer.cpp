#include "core/experiment/disturbance_observer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/graph/heaviest_route.h"

namespace sg {

bool has_disturbance(const Condition& condition) {
  return condition.push.has_value() || condition.obstacle.has_value();
}

RecoveryRuler::RecoveryRuler(const MotionGraph& graph, Nodes nodes)
    : normaliser_(graph.normaliser()),
      Delta_(graph.metadata().Delta),
      period_(graph.metadata().period) {
  if (graph.node_count() == 0) throw std::invalid_argument("recovery ruler: the graph is empty");
  if (nodes == Nodes::AllOffline) {
    for (const Node& n : graph.nodes())
      if (n.origin == Origin::Offline) cycle_.push_back(n.id);
  } else {
    const HeaviestRoute route = heaviest_route(graph, 0, graph.node_count());
    std::size_t first = 0;
    if (route.end == HeaviestRoute::End::Repeats && route.closing_edge) {
      const NodeId back_to = graph.edge(*route.closing_edge).to;
      first = static_cast<std::size_t>(std::find(route.nodes.begin(), route.nodes.end(), back_to) -
                                       route.nodes.begin());
      if (first >= route.nodes.size()) first = 0;
    }
    cycle_.assign(route.nodes.begin() + static_cast<std::ptrdiff_t>(first), route.nodes.end());
  }
  const Eigen::Index d = static_cast<Eigen::Index>(normaliser_.dimension()) - 1;  // no time
  centres_.resize(d, static_cast<Eigen::Index>(cycle_.size()));
  for (std::size_t i = 0; i < cycle_.size(); ++i)
    centres_.col(static_cast<Eigen::Index>(i)) = graph.node(cycle_[i]).centre.head(d);
}

double RecoveryRuler::distance(const SensoryState& state) const {
  const Eigen::VectorXd p = normaliser_.normalise(state);
  const Eigen::Index d = centres_.rows();
  double best = INFINITY;
  for (Eigen::Index c = 0; c < centres_.cols(); ++c)
    best = std::min(best, (centres_.col(c) - p.head(d)).cwiseAbs().maxCoeff());
  return best;
}

RecoveryClock::RecoveryClock(double event_time, double Delta, double hold, double min_fraction)
    : event_(event_time), Delta_(Delta), hold_(hold), min_fraction_(min_fraction) {}

double RecoveryClock::known_fraction_before() const {
  if (before_.empty()) return NAN;
  double in = 0;
  for (const auto& [t, ok] : before_) in += ok ? 1 : 0;
  return in / static_cast<double>(before_.size());
}

void RecoveryClock::add(double time, double distance) {
  const bool within = distance <= Delta_;
  // A hair of slack: sample times add up in floating point.
  constexpr double kSlack = 1e-9;
  if (time < event_) {
    before_.emplace_back(time, within);
    while (!before_.empty() && before_.front().first < time - hold_ - kSlack) before_.pop_front();
    return;
  }
  if (recovered_) return;
  max_distance_ = std::max(max_distance_, distance);
  window_.emplace_back(time, within);
  // The window starts at a sample within Delta.
  while (!window_.empty() && !window_.front().second) window_.pop_front();
  while (!window_.empty() && window_.back().first - window_.front().first >= hold_ - kSlack) {
    // [front, back] spans a hold: is it mostly within?
    double in = 0;
    for (const auto& [t, ok] : window_) in += ok ? 1 : 0;
    if (in >= min_fraction_ * static_cast<double>(window_.size()) - kSlack) {
      recovered_ = true;
      recovered_at_ = window_.front().first;
      return;
    }
    window_.pop_front();
    while (!window_.empty() && !window_.front().second) window_.pop_front();
  }
}

DisturbanceObserver::DisturbanceObserver(const Condition& condition, const RecoveryRuler* ruler,
                                         int sample_every, DisturbanceStats& out)
    : condition_(condition), ruler_(ruler), sample_every_(std::max(1, sample_every)), out_(out) {}

void DisturbanceObserver::begin(const Simulation& sim) {
  out_ = DisturbanceStats{};
  out_.present = true;
  out_.recovery_measured = ruler_ != nullptr;
  const auto ring = static_cast<std::size_t>(std::lround(kPeakWindow / sim.config().dt));
  force_ring_.assign(ring, 0.0);
  torque_ring_.assign(ring, 0.0);
  ring_next_ = 0;
  per_fsr_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(sim.robot().fsr_count()));
}

bool DisturbanceObserver::after_step(const Simulation& sim, long steps_done) {
  const double t = sim.motion_time();
  // This step's peaks: the physical contact force per FSR, the servos' torque.
  per_fsr_.setZero();
  for (const ContactPoint& c : sim.contacts()) per_fsr_[c.fsr] += c.normal_force;
  const double force = per_fsr_.size() > 0 ? per_fsr_.maxCoeff() : 0.0;
  const Eigen::VectorXd tau = sim.servo_torques();
  const double torque = tau.size() > 0 ? tau.cwiseAbs().maxCoeff() : 0.0;

  if (out_.event_time_s < 0) {
    const bool push_over =
        condition_.push &&
        t >= condition_.push->start_s + Condition::kPushSeconds - 0.5 * sim.config().dt;
    if (push_over || (condition_.obstacle && sim.touching_obstacle())) {
      out_.event_time_s = t;
      out_.peak_fsr_force_before_n = *std::max_element(force_ring_.begin(), force_ring_.end());
      out_.peak_joint_torque_before_nm =
          *std::max_element(torque_ring_.begin(), torque_ring_.end());
      if (ruler_) {
        clock_.emplace(t, ruler_->Delta(), ruler_->period() > 0 ? ruler_->period() : 1.0,
                       kKnownFraction);
        for (const auto& [time, distance] : recent_) clock_->add(time, distance);
      }
    } else {
      // The undisturbed crawl's distances over the last period, for known_fraction_before.
      if (ruler_ && steps_done % sample_every_ == 0) {
        recent_.emplace_back(
            t, ruler_->distance(SensoryState{sim.joint_angles(), sim.fsr_forces(), t}));
        const double hold = ruler_->period() > 0 ? ruler_->period() : 1.0;
        while (recent_.front().first < t - hold - 1e-9) recent_.pop_front();
      }
      if (!force_ring_.empty()) {
        force_ring_[ring_next_] = force;
        torque_ring_[ring_next_] = torque;
        ring_next_ = (ring_next_ + 1) % force_ring_.size();
      }
      return true;
    }
  }
  if (t <= out_.event_time_s + kPeakWindow + 1e-9) {
    out_.peak_fsr_force_n = std::max(out_.peak_fsr_force_n, force);
    out_.peak_joint_torque_nm = std::max(out_.peak_joint_torque_nm, torque);
  }
  if (!out_.tipped_over && (std::abs(sim.torso_roll()) > kTipRoll || sim.torso_front_z() > 0)) {
    out_.tipped_over = true;
    out_.tip_time_s = t;
  }
  if (clock_ && steps_done % sample_every_ == 0)
    clock_->add(t, ruler_->distance(SensoryState{sim.joint_angles(), sim.fsr_forces(), t}));
  return true;
}

void DisturbanceObserver::finish(const Simulation& sim) {
  (void)sim;
  if (clock_) {
    out_.recovered = clock_->recovered();
    out_.recovery_time_s = clock_->recovery_time();
    out_.max_distance = clock_->max_distance();
    out_.known_fraction_before = clock_->known_fraction_before();
  }
}

}  // namespace sg
