#include "core/experiment/decision_log.h"

#include <cmath>
#include <cstdio>

namespace sg {

namespace {

// Forward advance of t* around the cycle (the player's own rule, without its horizon).
double advance(double before, double after, double period) {
  double d = after - before;
  if (period > 0.0) d = std::fmod(std::fmod(d, period) + period, period);
  return d;
}

}  // namespace

std::string decisions_csv(const std::vector<Decision>& decisions, const GraphMetadata& metadata) {
  std::string out =
      "clock_s,branch,nearest,distance,channel_kind,channel,target,t_star_before_s,"
      "t_star_after_s,t_star_advance_s,duration_s\n";
  char buf[256];
  for (const Decision& d : decisions) {
    const StateChannel c = state_channel(metadata, d.distance_axis);
    const std::string target = d.target ? std::to_string(*d.target) : "";
    std::snprintf(buf, sizeof buf, "%.3f,%s,%zu,%.4f,%s,", d.clock, to_string(d.branch),
                  static_cast<std::size_t>(d.nearest), d.distance, to_string(c.kind));
    out += buf;
    out += c.name;
    std::snprintf(buf, sizeof buf, ",%s,%.4f,%.4f,%.4f,%.4f\n", target.c_str(), d.t_star_before,
                  d.t_star_after,
                  d.target ? advance(d.t_star_before, d.t_star_after, metadata.period) : 0.0,
                  d.duration);
    out += buf;
  }
  return out;
}

}  // namespace sg
