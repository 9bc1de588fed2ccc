// Fuzzes the URDF loader, parse_robot_urdf(): the structure check (tinyxml2), urdfdom's parse
// and the conversion to a RobotModel. Bad input must end in sg::InputError; a model it
// accepts must be one the simulation and the renderer can index without checking.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/robot/robot_loader.h"
#include "keyframes/io/input_error.h"

namespace {

bool valid_link(const sg::RobotModel& model, int index) {
  return index >= 0 && static_cast<std::size_t>(index) < model.links.size();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sg::RobotModel model;
  try {
    model = sg::parse_robot_urdf(text, "fuzz.urdf");
  } catch (const sg::InputError&) {
    return 0;
  }
  if (model.links.empty() || model.joints.empty() || model.links[0].parent_joint != -1) {
    std::abort();
  }
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const sg::RobotJoint& j = model.joints[i];
    if (!valid_link(model, j.parent_link) || !valid_link(model, j.child_link)) std::abort();
    if (model.links[j.child_link].parent_joint != static_cast<int>(i)) std::abort();
    if (std::abs(j.axis.norm() - 1.0) > 1e-9) std::abort();
    if (j.limited && !(j.lower < j.upper && std::isfinite(j.lower) && std::isfinite(j.upper))) {
      std::abort();
    }
    if (!j.origin.matrix().allFinite()) std::abort();
  }
  // A non-finite number anywhere in the model becomes a NaN body in ODE on the first step.
  for (const sg::RobotLink& l : model.links) {
    if (!(l.mass > 0) || !std::isfinite(l.mass) || !l.inertia.allFinite() || !l.com.allFinite()) {
      std::abort();
    }
    for (const sg::CollisionShape& c : l.shapes) {
      if (!c.size.allFinite() || !c.origin.matrix().allFinite()) std::abort();
    }
  }
  // What the editor and the graph recorder ask of every robot.
  if (model.joint_limits().size() != model.joints.size()) std::abort();
  if (model.fsr_names().size() != static_cast<std::size_t>(model.fsr_count())) std::abort();
  return 0;
}
