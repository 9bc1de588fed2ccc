#include "core/experiment/decision_log.h"

#include <cstdio>

#include "core/graph/virtual_time_rule.h"

namespace sg {

std::string decisions_csv(const std::vector<Decision>& decisions, const GraphMetadata& metadata) {
  // The forward advance of t* around the cycle, as the player measures its tempo.
  const VirtualTimeRule rule(metadata);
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
                  d.t_star_after, d.target ? rule.time_ahead(d.t_star_after, d.t_star_before) : 0.0,
                  d.duration);
    out += buf;
  }
  return out;
}

}  // namespace sg
