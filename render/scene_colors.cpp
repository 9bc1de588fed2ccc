#include "render/scene_colors.h"

#include <algorithm>
#include <stdexcept>

#include "render/limb_chains.h"

namespace sg {

namespace {

// Muted, mutually distinct hues that read well under the renderer's lighting.
const Rgb kLimbPalette[] = {
    {0.30, 0.47, 0.75},  // blue
    {0.90, 0.55, 0.20},  // orange
    {0.25, 0.65, 0.55},  // teal
    {0.65, 0.42, 0.75},  // purple
    {0.75, 0.70, 0.25},  // ochre
    {0.85, 0.40, 0.50},  // rose
};
const Rgb kRootColor{0.78, 0.78, 0.80};
const Rgb kUnloaded{0.72, 0.72, 0.74};
const Rgb kFullyLoaded{0.92, 0.08, 0.05};

Rgb scaled(const Rgb& c, double f) {
  return {std::min(1.0, c.r * f), std::min(1.0, c.g * f), std::min(1.0, c.b * f)};
}

}  // namespace

std::vector<Rgb> link_colors(const RobotModel& robot) {
  const std::vector<LimbPosition> limbs = limb_positions(robot);
  std::vector<Rgb> colors;
  for (size_t i = 0; i < robot.links.size(); ++i) {
    const int limb = limbs[i].limb;
    const Rgb base = limb < 0 ? kRootColor : kLimbPalette[limb % std::size(kLimbPalette)];
    const Rgb c = scaled(base, limbs[i].segment % 2 ? 0.78 : 1.0);
    for (size_t s = 0; s < robot.links[i].shapes.size(); ++s) colors.push_back(c);
  }
  return colors;
}

Rgb fsr_force_color(double force, double max_force) {
  const double a = max_force > 0 ? std::clamp(force / max_force, 0.0, 1.0) : 0.0;
  return {kUnloaded.r + a * (kFullyLoaded.r - kUnloaded.r),
          kUnloaded.g + a * (kFullyLoaded.g - kUnloaded.g),
          kUnloaded.b + a * (kFullyLoaded.b - kUnloaded.b)};
}

std::vector<Rgb> fsr_force_colors(const RobotModel& robot, const Eigen::VectorXd& forces,
                                  double max_force) {
  if (forces.size() != robot.fsr_count())
    throw std::invalid_argument("fsr_force_colors: " + std::to_string(forces.size()) +
                                " forces for " + std::to_string(robot.fsr_count()) + " FSRs");
  std::vector<Rgb> colors;
  for (Eigen::Index i = 0; i < forces.size(); ++i)
    colors.push_back(fsr_force_color(forces[i], max_force));
  return colors;
}

}  // namespace sg
