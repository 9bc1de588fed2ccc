#include "app/gui/viewport_posing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/experiment/open_loop_run.h"
#include "core/robot/chain_ik.h"
#include "core/robot/kinematics.h"
#include "render/link_pick.h"
#include "render/posture_image.h"

namespace sg {

namespace {

constexpr double kOnPlayhead = 1e-9;  // s: a key this close to the playhead is the one shown
const Rgb kGhostBefore{0.15, 0.40, 1.00};
const Rgb kGhostAfter{1.00, 0.45, 0.05};
constexpr float kGhostAlpha = 0.38f;

Eigen::VectorXd pose_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

bool has_joint(const std::vector<int>& v, int x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

DragView drag_view(const ViewportState& v) {
  return DragView{v.camera, v.width, v.height};
}

// The drag, if it still belongs to the open document (another file opened meanwhile ends it).
PoseDrag* live_drag(GuiApp& app) {
  ViewportState& v = app.viewport;
  if (v.pose_drag && v.pose_drag->document != app.editor.document_id()) {
    v.pose_drag.reset();
    app.editor.set_dragged_angles({});
  }
  return v.pose_drag ? &*v.pose_drag : nullptr;
}

}  // namespace

std::vector<Eigen::Isometry3d> editor_link_poses(const GuiApp& app) {
  const ViewportState& v = app.viewport;
  if (v.pose_drag && v.pose_drag->document == app.editor.document_id())
    return forward_kinematics(*app.robot, v.pose_drag->q, v.pose_drag->root);
  return grounded_posture(*app.robot, pose_vector(app.editor.preview_pose()),
                          start_rpy(app.editor.motion()));
}

int highlighted_link(const GuiApp& app) {
  const ViewportState& v = app.viewport;
  if (!v.picked_link || v.picked_document != app.editor.document_id()) return -1;
  if (*v.picked_link < 0 || *v.picked_link >= static_cast<int>(app.robot->links.size())) return -1;
  if (!has_joint(link_joints(*app.robot, *v.picked_link), app.editor.selected_joint())) return -1;
  return *v.picked_link;
}

bool viewport_press(GuiApp& app, const Eigen::Vector2d& pixel, bool reach) {
  ViewportState& v = app.viewport;
  live_drag(app);
  if (v.source != ViewportSource::Editor || !v.camera_set || v.width < 2 || v.height < 2)
    return false;
  const RobotModel& robot = *app.robot;
  const std::vector<Eigen::Isometry3d> poses = editor_link_poses(app);
  const auto hit = pick_link(robot, poses, pixel_ray(v.camera, v.width, v.height, pixel));
  if (!hit) return false;
  const std::vector<int> joints = link_joints(robot, hit->link);
  if (joints.empty()) return false;

  PoseDrag d;
  d.link = hit->link;
  d.grab_world = hit->point;
  d.grab_in_link = poses[static_cast<std::size_t>(hit->link)].inverse() * hit->point;
  d.root = poses.front();
  d.start_q = d.q = pose_vector(app.editor.preview_pose());
  d.press_pixel = pixel;
  d.document = app.editor.document_id();
  d.was_picked = highlighted_link(app) == hit->link;
  const std::vector<int> chain = limb_chain_joints(robot, hit->link);
  if (reach && chain.size() >= 2) {
    d.kind = PoseDrag::Kind::Reach;
    d.chain = chain;
    d.joint = joints.front();
  } else {
    d.kind = PoseDrag::Kind::Turn;
    d.joint = d.was_picked ? app.editor.selected_joint() : joints.front();
  }
  app.editor.select_joint(d.joint);
  v.picked_link = hit->link;
  v.picked_document = d.document;
  v.pose_drag = std::move(d);
  return true;
}

void viewport_drag(GuiApp& app, const Eigen::Vector2d& pixel) {
  PoseDrag* d = live_drag(app);
  if (!d) return;
  d->drag_to(*app.robot, drag_view(app.viewport), pixel);
  if (d->moved) app.editor.set_dragged_angles(d->angles());
}

void viewport_release(GuiApp& app) {
  PoseDrag* live = live_drag(app);
  if (!live) return;
  const PoseDrag d = std::move(*live);
  app.viewport.pose_drag.reset();
  app.editor.set_dragged_angles({});
  const RobotModel& robot = *app.robot;
  if (!d.moved) {
    // A click on the link already picked: the next joint above it (a bracket's), round again.
    const std::vector<int> joints = link_joints(robot, d.link);
    if (d.was_picked && d.kind == PoseDrag::Kind::Turn && joints.size() > 1) {
      const auto at = std::find(joints.begin(), joints.end(), d.joint);
      const std::size_t next =
          at == joints.end() ? 0
                             : (static_cast<std::size_t>(at - joints.begin()) + 1) % joints.size();
      app.editor.select_joint(joints[next]);
    }
    return;
  }
  if (!d.changed()) return;
  std::string label;
  if (d.kind == PoseDrag::Kind::Turn) {
    label = "Turn ";
    label += robot.joints[static_cast<std::size_t>(d.joint)].name;
  } else {
    label = "Reach with ";
    label += robot.links[static_cast<std::size_t>(d.link)].name;
  }
  app.attempt("pose", [&] { app.editor.set_angles_at_playhead(d.angles(), label); });
}

void key_from_simulation(GuiApp& app) {
  const SimView& sim = app.experiment.view();
  const RobotModel& robot = *app.robot;
  if (sim.joint_angles.size() != static_cast<Eigen::Index>(robot.joints.size()))
    throw std::invalid_argument("no simulated posture yet: play the motion first");
  const Motion& m = app.editor.motion();
  std::vector<std::pair<std::size_t, double>> angles;
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const int r = robot.joint_index(m.joints[j]);
    if (r < 0) continue;
    const RobotJoint& rj = robot.joints[static_cast<std::size_t>(r)];
    double a = sim.joint_angles[r];
    if (rj.limited && rj.lower <= rj.upper) a = std::clamp(a, rj.lower, rj.upper);
    angles.emplace_back(j, a);
  }
  app.editor.set_angles_at_playhead(std::move(angles), "Key from simulation");
}

std::vector<GhostPosture> onion_ghosts(const GuiApp& app) {
  std::vector<GhostPosture> ghosts;
  if (!app.viewport.onion_skin) return ghosts;
  const Motion& m = app.editor.motion();
  const std::vector<Key>& keys = m.keys;
  const double t = app.editor.playhead();
  const auto n = static_cast<long>(keys.size());
  // The key shown at the playhead, if any, and its neighbours: the last key before and the
  // first after (round the seam in a loop).
  long on = -1, before = -1, after = -1;
  for (long k = 0; k < n; ++k) {
    const double kt = keys[static_cast<std::size_t>(k)].time;
    if (std::abs(kt - t) <= kOnPlayhead)
      on = k;
    else if (kt < t)
      before = k;
    else if (after < 0)
      after = k;
  }
  if (on >= 0) {
    before = on > 0 ? on - 1 : -1;
    after = on + 1 < n ? on + 1 : -1;
  }
  if (m.loop && n > 1) {
    if (before < 0) before = n - 1;
    if (after < 0) after = 0;
  }
  const auto add = [&](long k, const Rgb& color) {
    if (k < 0 || k == on) return;
    ghosts.push_back(
        {grounded_posture(*app.robot, pose_vector(keys[static_cast<std::size_t>(k)].angles),
                          start_rpy(m)),
         color, kGhostAlpha});
  };
  add(before, kGhostBefore);
  if (after != before) add(after, kGhostAfter);
  return ghosts;
}

}  // namespace sg
