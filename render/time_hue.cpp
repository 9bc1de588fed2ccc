#include "render/time_hue.h"

#include <algorithm>

#include "render/hsv_color.h"

namespace sg {

namespace {
constexpr double kLastHue = 0.85;  // the end of hue_of_time's range
}

TimeHue::TimeHue(const MotionGraph& graph) : period_(graph.metadata().period) {
  for (const Node& n : graph.nodes()) span_ = std::max(span_, n.time);
}

TimeHue::TimeHue(double period, double span) : period_(period), span_(span) {}

double TimeHue::hue(double time) const {
  if (periodic()) return hue_of_time(time, period_);
  if (!(span_ > 0)) return 0.0;
  return kLastHue * std::clamp(time / span_, 0.0, 1.0);
}

}  // namespace sg
