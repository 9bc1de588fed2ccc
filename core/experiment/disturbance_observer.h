// Recovery time and damage after a disturbance (issue 16, item 2; the paper's Sec. IV asks
// "the time required to bring the robot back to a known crawling state after encountering an
// obstacle"). Three parts:
//   RecoveryRuler   the distance from a sensory state to the graph's main cycle, the graph
//                   used only as a ruler (so open-loop runs are measured with it too);
//   RecoveryClock   when a stream of such distances is back within Delta for one period;
//   DisturbanceObserver  the RunObserver that finds the event (end of the push, first touch
//                   of the bar) and fills RunResult::disturbance: recovery, tip-over, peaks.
// Definitions in docs/interpretation.md ("Recovery time").
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "core/experiment/run_loop.h"
#include "core/experiment/run_result.h"
#include "core/graph/motion_graph.h"
#include "core/graph/sensory_state.h"
#include "core/sim/condition.h"

namespace sg {

class RecoveryRuler {
 public:
  // Which nodes are "known crawling states".
  enum class Nodes {
    // The heaviest route from node 0 (heaviest_route.h) once it repeats, i.e. the nodes from
    // where its closing edge comes back to the route's end; the whole route when it does not
    // repeat.
    MainCycle,
    AllOffline,  // every offline node
  };
  // Throws std::invalid_argument for an empty graph.
  explicit RecoveryRuler(const MotionGraph& graph, Nodes nodes = Nodes::MainCycle);

  // Infinity-norm distance, in the graph's normalised units, from the state's joint angles
  // and forces to the nearest main-cycle node's. The time coordinate is left out: an
  // open-loop run has no virtual time, and "back to a known crawling state" is a matter of
  // posture and contacts, whatever the clock says.
  double distance(const SensoryState& state) const;

  double Delta() const { return Delta_; }
  double period() const { return period_; }  // the motion's period (0: not periodic)
  const std::vector<NodeId>& cycle() const { return cycle_; }

 private:
  const Normaliser& normaliser_;
  std::vector<NodeId> cycle_;
  Eigen::MatrixXd centres_;  // one column per cycle node, without the time coordinate
  double Delta_ = 2.0, period_ = 0.0;
};

// Recovery from a stream of (motion time, distance) samples taken at a fixed spacing: the first
// time t_r at or after the event such that, of the samples in [t_r, t_r + hold], at least
// min_fraction are within Delta, the first of them included (min_fraction 1: every one).
// recovery_time = t_r - event. Before the event the clock only keeps the share of samples
// within Delta over the last hold: the undisturbed motion's own (known_fraction_before).
class RecoveryClock {
 public:
  RecoveryClock(double event_time, double Delta, double hold, double min_fraction = 1.0);
  void add(double time, double distance);
  bool recovered() const { return recovered_; }
  double recovery_time() const { return recovered_ ? recovered_at_ - event_ : -1.0; }
  double max_distance() const { return max_distance_; }
  double known_fraction_before() const;

 private:
  double event_, Delta_, hold_, min_fraction_;
  std::deque<std::pair<double, bool>> window_;  // (time, within Delta), after the event
  std::deque<std::pair<double, bool>> before_;  // the same over the last hold before it
  bool recovered_ = false;
  double recovered_at_ = -1;
  double max_distance_ = 0;
};

class DisturbanceObserver : public RunObserver {
 public:
  static constexpr double kPeakWindow = 1.0;             // s after (and before) the event
  static constexpr double kTipRoll = 60.0 * M_PI / 180;  // as RunResult::fall_time_s
  // The share of a period's samples within Delta that counts as back on the cycle
  // (docs/interpretation.md, "Recovery time": a majority, fixed before the reported seeds).
  static constexpr double kKnownFraction = 0.5;
  // ruler may be null (then recovery is not measured); out must outlive the run.
  // sample_every: steps between the ruler's distance samples.
  DisturbanceObserver(const Condition& condition, const RecoveryRuler* ruler, int sample_every,
                      DisturbanceStats& out);
  void begin(const Simulation& sim) override;
  bool after_step(const Simulation& sim, long steps_done) override;
  void finish(const Simulation& sim) override;

 private:
  Condition condition_;
  const RecoveryRuler* ruler_;
  int sample_every_;
  DisturbanceStats& out_;
  std::optional<RecoveryClock> clock_;
  std::deque<std::pair<double, double>> recent_;  // (time, distance) over the last period
  // Per step of the last kPeakWindow before the event: the peaks, in a ring.
  std::vector<double> force_ring_, torque_ring_;
  std::size_t ring_next_ = 0;
  Eigen::VectorXd per_fsr_;
};

// Whether the condition has a disturbance this observer measures.
bool has_disturbance(const Condition& condition);

}  // namespace sg
