// The hue scale of the graph figures (Figs. 2-4) and their legends: a node's colour is its
// motion time n_i^t, the "execution time (of the feed forward motion) for which the node was
// created" of the Fig. 2 caption. For Fig. 4 the caption says "creation time"; we read it the
// same way, because every node (offline or online) stores the motion time at which it was
// made, while the recorder's wall clock (Node::created_at) grows over 100 executions and would
// paint the same posture in different colours. See docs/figures.md.
//
// Periodic motions use render/hsv_color.h's hue_of_time (0 = red at the start of the cycle
// up to 0.85 = magenta at its end, so start and end stay distinguishable); a motion that does
// not repeat spreads its time span, from 0 to its latest node, over the same hues.
#pragma once

#include "core/graph/motion_graph.h"

namespace sg {

class TimeHue {
 public:
  explicit TimeHue(const MotionGraph& graph);
  // period > 0: periodic over it; otherwise span is the latest time (0: everything red).
  TimeHue(double period, double span);

  bool periodic() const { return period_ > 0; }
  // The time the scale covers: the period, or the latest node time.
  double span() const { return periodic() ? period_ : span_; }
  double hue(double time) const;
  double hue(const Node& node) const { return hue(node.time); }

 private:
  double period_ = 0;
  double span_ = 0;
};

}  // namespace sg
