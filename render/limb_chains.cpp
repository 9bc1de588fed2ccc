#include "render/limb_chains.h"

namespace sg {

std::vector<LimbPosition> limb_positions(const RobotModel& robot) {
  const size_t n = robot.links.size();
  std::vector<int> parent(n, -1), children(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const int j = robot.links[i].parent_joint;
    if (j >= 0) parent[i] = robot.joints[j].parent_link;
    if (parent[i] >= 0) ++children[parent[i]];
  }
  // Links are stored parents first: a child continues its parent's limb when it is the only
  // child, and starts a new limb at a branch point. Links without shapes (servo brackets)
  // do not count as segments: the alternation is about what one sees.
  std::vector<LimbPosition> out(n);
  int limbs = 0;
  for (size_t i = 0; i < n; ++i) {
    const int p = parent[i];
    if (p < 0) continue;  // the root's chain
    if (children[p] == 1) {
      out[i].limb = out[p].limb;
      out[i].segment = out[p].segment + (robot.links[p].shapes.empty() ? 0 : 1);
    } else {
      out[i].limb = limbs++;
    }
  }
  return out;
}

}  // namespace sg
