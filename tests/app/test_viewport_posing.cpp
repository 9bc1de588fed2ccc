// Posing in the 3D viewport (app/gui/viewport_posing.h), in the headless app, through the
// functions the viewport's mouse input calls: a press on a link selects its joint and
// highlights it, a drag turns the joint (or, with Shift, moves the limb by IK) within its
// limits, the release is one undoable edit; the simulated posture becomes a key; the onion
// skin draws the neighbouring keys as translucent ghosts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "app/gui/viewport_posing.h"
#include "core/robot/kinematics.h"
#include "render/image.h"
#include "render/link_pick.h"
#include "render/png_io.h"
#include "render/shape_bounds.h"
#include "tests/app/headless_app.h"

namespace sg {
namespace {

struct App : test::HeadlessApp {
  App() : HeadlessApp(1280, 800) {
    frame();
    frame();  // the viewport's size and camera are known from the first render on
  }

  const RobotModel& robot() const { return *app.robot; }
  int link(const char* name) const { return robot().link_index(name); }
  int joint(const char* name) const { return robot().joint_index(name); }

  DragView view() const {
    return DragView{app.viewport.camera, app.viewport.width, app.viewport.height};
  }
  // Where a point lands in the viewport picture.
  Eigen::Vector2d pixel_of(const Eigen::Vector3d& world) const {
    return *project_to_pixel(app.viewport.camera, app.viewport.width, app.viewport.height, world);
  }
  // The centre of a link's first shape as the viewport shows it now.
  Eigen::Vector3d centre_of(int l) const {
    return shape_world_pose(robot().links[static_cast<std::size_t>(l)].shapes.at(0),
                            editor_link_poses(app)[static_cast<std::size_t>(l)])
        .translation();
  }
  // The link the viewport would pick at a pixel (-1: none).
  int picked_at(const Eigen::Vector2d& px) const {
    const auto hit = pick_link(robot(), editor_link_poses(app),
                               pixel_ray(view().camera, view().width, view().height, px));
    return hit ? hit->link : -1;
  }
  // A pixel on the link where no other link is in front of it: its centre, else the first of
  // a few points along its shape that picks it.
  Eigen::Vector2d visible_pixel(int l) const {
    const CollisionShape& s = robot().links[static_cast<std::size_t>(l)].shapes.at(0);
    const Eigen::Isometry3d pose =
        shape_world_pose(s, editor_link_poses(app)[static_cast<std::size_t>(l)]);
    for (double f : {0.0, 0.3, -0.3, 0.45, -0.45}) {
      const Eigen::Vector2d px = pixel_of(pose * Eigen::Vector3d(0, 0, f * s.size.z()));
      if (picked_at(px) == l) return px;
    }
    ADD_FAILURE() << robot().links[static_cast<std::size_t>(l)].name << " is hidden";
    return pixel_of(pose.translation());
  }
  // A drag of the mouse from `from` by `by` pixels in `steps` frames, then the release.
  void drag(const Eigen::Vector2d& from, const Eigen::Vector2d& by, bool reach = false,
            int steps = 8) {
    ASSERT_TRUE(viewport_press(app, from, reach));
    for (int i = 1; i <= steps; ++i) {
      viewport_drag(app, from + by * (static_cast<double>(i) / steps));
      frame();
    }
    viewport_release(app);
    frame();
  }
  double key_angle(std::size_t key, int j) const {
    return app.editor.motion().keys[key].angles[static_cast<std::size_t>(j)];
  }
};

void expect_within_limits(const Motion& m, const RobotModel& robot) {
  for (const Key& k : m.keys)
    for (std::size_t j = 0; j < robot.joints.size(); ++j) {
      EXPECT_GE(k.angles[j], robot.joints[j].lower) << robot.joints[j].name;
      EXPECT_LE(k.angles[j], robot.joints[j].upper) << robot.joints[j].name;
    }
}

std::array<std::uint8_t, 4> viewport_pixel(App& a, const Eigen::Vector2d& px) {
  const Image im = a.platform.context().read_pixels();
  const PanelRect& v = a.app.frame_info.viewport;
  return im.at(static_cast<int>(v.x + px.x()), static_cast<int>(v.y + px.y()));
}

// SG_TEST_IMAGE_DIR keeps the pictures for a look.
void keep(const Image& image, const char* name) {
  if (const char* dir = std::getenv("SG_TEST_IMAGE_DIR")) {
    std::string path = dir;
    path += '/';
    path += name;
    path += ".png";
    write_png(image, path);
  }
}

int difference(const std::array<std::uint8_t, 4>& a, const std::array<std::uint8_t, 4>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

TEST(ViewportPosing, DraggingALinkTurnsItsJointAsOneUndoableEdit) {
  App a;
  a.app.editor.select("l_elbow_pitch", 3);
  a.frame();
  const Motion before = a.app.editor.motion();
  const std::size_t undo_before = a.app.editor.document().history().undo_count();
  const int forearm = a.link("l_forearm"), elbow = a.joint("l_elbow_pitch");
  const Eigen::Vector2d px = a.visible_pixel(forearm);
  const auto unlit = viewport_pixel(a, px);

  ASSERT_TRUE(viewport_press(a.app, px, false));
  EXPECT_EQ(a.app.editor.selected_joint(), elbow);
  a.frame();
  EXPECT_GT(difference(viewport_pixel(a, px), unlit), 60) << "the picked link is not lit up";
  keep(a.platform.context().read_pixels(), "posing_picked");
  for (int i = 1; i <= 6; ++i) {
    viewport_drag(a.app, px + Eigen::Vector2d(0, 12.0 * i));
    a.frame();
  }
  keep(a.platform.context().read_pixels(), "posing_dragged");
  // Previewed, not yet an edit.
  EXPECT_EQ(a.app.editor.motion(), before);
  EXPECT_NE(a.app.editor.preview_pose()[static_cast<std::size_t>(elbow)],
            before.keys[3].angles[static_cast<std::size_t>(elbow)]);
  viewport_release(a.app);
  a.frame();

  const Motion& after = a.app.editor.motion();
  EXPECT_EQ(a.app.editor.document().history().undo_count(), undo_before + 1);
  EXPECT_EQ(a.app.editor.document().history().undo_label(), "Turn l_elbow_pitch");
  EXPECT_GT(
      std::abs(a.key_angle(3, elbow) - before.keys[3].angles[static_cast<std::size_t>(elbow)]),
      0.05);
  for (std::size_t j = 0; j < after.joints.size(); ++j) {
    if (static_cast<int>(j) != elbow) {
      EXPECT_EQ(after.keys[3].angles[j], before.keys[3].angles[j]);
    }
  }
  for (std::size_t k = 0; k < after.keys.size(); ++k) {
    if (k != 3) {
      EXPECT_EQ(after.keys[k], before.keys[k]);
    }
  }
  expect_within_limits(after, a.robot());
  EXPECT_TRUE(a.app.editor.dragged_angles().empty());
  ASSERT_TRUE(a.app.editor.undo());
  EXPECT_EQ(a.app.editor.motion(), before);
}

// The grabbed point follows the mouse: dragged along the way the forearm's end can move on
// screen, it ends up under the mouse.
TEST(ViewportPosing, TheGrabbedPointFollowsTheMouse) {
  App a;
  a.app.editor.select("l_elbow_pitch", 3);
  a.frame();
  const int forearm = a.link("l_forearm"), elbow = a.joint("l_elbow_pitch");
  const Eigen::Vector2d px = a.visible_pixel(forearm);
  ASSERT_TRUE(viewport_press(a.app, px, false));
  const PoseDrag& d = *a.app.viewport.pose_drag;
  // Where the grabbed point goes on screen when the elbow turns by 0.3 rad (within limits).
  Eigen::VectorXd q = d.q;
  q[elbow] = std::clamp(q[elbow] + (q[elbow] < -1.0 ? 0.3 : -0.3),
                        a.robot().joints[static_cast<std::size_t>(elbow)].lower,
                        a.robot().joints[static_cast<std::size_t>(elbow)].upper);
  const Eigen::Vector2d goal = a.pixel_of(
      forward_kinematics(a.robot(), q, d.root)[static_cast<std::size_t>(forearm)] * d.grab_in_link);
  viewport_drag(a.app, goal);
  const PoseDrag& now = *a.app.viewport.pose_drag;
  const Eigen::Vector2d grabbed =
      a.pixel_of(forward_kinematics(a.robot(), now.q, now.root)[static_cast<std::size_t>(forearm)] *
                 now.grab_in_link);
  EXPECT_LT((grabbed - goal).norm(), 1.0)
      << "the point is at " << grabbed.transpose() << ", the mouse at " << goal.transpose();
  EXPECT_NEAR(now.q[elbow], q[elbow], 0.01);
  viewport_release(a.app);
}

TEST(ViewportPosing, ADragFarBeyondALimitStopsAtTheLimit) {
  App a;
  a.app.editor.select("l_knee_pitch", 2);
  a.frame();
  const int shin = a.link("l_shin"), knee = a.joint("l_knee_pitch");
  const RobotJoint& rj = a.robot().joints[static_cast<std::size_t>(knee)];
  const Eigen::Vector2d px = a.visible_pixel(shin);
  // Far in each direction across the screen: one of them turns the knee onto a limit.
  bool at_limit = false;
  for (const Eigen::Vector2d& by : {Eigen::Vector2d(900, 0), Eigen::Vector2d(-900, 0),
                                    Eigen::Vector2d(0, 700), Eigen::Vector2d(0, -700)}) {
    a.drag(px, by, false, 12);
    const double angle = a.key_angle(2, knee);
    EXPECT_GE(angle, rj.lower);
    EXPECT_LE(angle, rj.upper);
    at_limit = at_limit || angle == rj.lower || angle == rj.upper;
    expect_within_limits(a.app.editor.motion(), a.robot());
    ASSERT_TRUE(a.app.editor.undo());
    a.frame();
  }
  EXPECT_TRUE(at_limit);
}

TEST(ViewportPosing, ClickingAPickedLinkAgainSelectsTheJointAboveItsBracket) {
  App a;
  a.app.editor.select("l_elbow_pitch", 3);
  a.frame();
  const Motion before = a.app.editor.motion();
  const Eigen::Vector2d px = a.visible_pixel(a.link("r_upper_arm"));
  const auto click = [&] {
    ASSERT_TRUE(viewport_press(a.app, px, false));
    viewport_release(a.app);
    a.frame();
  };
  click();
  EXPECT_EQ(a.app.editor.selected_joint(), a.joint("r_shoulder_roll"));
  click();
  EXPECT_EQ(a.app.editor.selected_joint(), a.joint("r_shoulder_pitch"));
  click();
  EXPECT_EQ(a.app.editor.selected_joint(), a.joint("r_shoulder_roll"));
  EXPECT_EQ(a.app.editor.motion(), before);  // clicks edit nothing
  EXPECT_FALSE(a.app.editor.document().dirty());
}

TEST(ViewportPosing, APressOnEmptySpaceOrOffTheEditorIsTheCameras) {
  App a;
  const Motion before = a.app.editor.motion();
  const int joint_before = a.app.editor.selected_joint();
  EXPECT_FALSE(viewport_press(a.app, Eigen::Vector2d(3, 3), false));
  EXPECT_FALSE(a.app.viewport.pose_drag);
  EXPECT_EQ(a.app.editor.selected_joint(), joint_before);
  // The torso is the root: no joint turns it.
  EXPECT_FALSE(viewport_press(a.app, a.visible_pixel(a.link("torso")), false));
  // The viewport showing a graph node or the simulation: nothing to pose.
  const Eigen::Vector2d arm = a.visible_pixel(a.link("l_forearm"));
  a.app.viewport.source = ViewportSource::Simulation;
  EXPECT_FALSE(viewport_press(a.app, arm, false));
  EXPECT_EQ(a.app.editor.motion(), before);
}

TEST(ViewportPosing, BetweenKeysTheDragInsertsAKeyAtThePlayheadInOneEdit) {
  App a;
  a.app.editor.clear_selection();
  a.app.editor.set_playhead(0.31);
  a.frame();
  const Motion before = a.app.editor.motion();
  ASSERT_FALSE(a.app.editor.key_at_playhead());
  const int knee = a.joint("r_knee_pitch");
  const Eigen::VectorXd q = before.sample(0.31);
  a.drag(a.visible_pixel(a.link("r_shin")), Eigen::Vector2d(-40, -60));
  const Motion& after = a.app.editor.motion();
  ASSERT_EQ(after.keys.size(), before.keys.size() + 1);
  ASSERT_TRUE(a.app.editor.selected_key());
  const Key& k = after.keys[*a.app.editor.selected_key()];
  EXPECT_EQ(k.time, 0.31);
  for (std::size_t j = 0; j < k.angles.size(); ++j) {
    if (static_cast<int>(j) != knee) {
      EXPECT_NEAR(k.angles[j], q[static_cast<Eigen::Index>(j)], 1e-12) << after.joints[j];
    }
  }
  EXPECT_GT(std::abs(k.angles[static_cast<std::size_t>(knee)] - q[knee]), 0.02);
  expect_within_limits(after, a.robot());
  ASSERT_TRUE(a.app.editor.undo());
  EXPECT_EQ(a.app.editor.motion(), before);
}

// Shift + drag on a hand: its arm's joints move together towards the mouse, the rest of the
// body stays, the limits hold, and one undo takes it all back.
TEST(ViewportPosing, ReachingWithAHandMovesItsArmByIk) {
  App a;
  a.app.editor.select("l_elbow_pitch", 3);
  a.frame();
  const Motion before = a.app.editor.motion();
  const int hand = a.link("l_forearm");
  const Eigen::Vector2d px = a.visible_pixel(hand);
  ASSERT_TRUE(viewport_press(a.app, px, true));
  ASSERT_EQ(a.app.viewport.pose_drag->kind, PoseDrag::Kind::Reach);
  const Eigen::Vector3d grabbed = a.app.viewport.pose_drag->grab_world;
  const Eigen::Vector2d to = px + Eigen::Vector2d(-50, -45);
  for (int i = 1; i <= 10; ++i) {
    viewport_drag(a.app, px + (to - px) * (i / 10.0));
    a.frame();
  }
  const PoseDrag d = *a.app.viewport.pose_drag;
  const Eigen::Vector3d target = on_facing_plane(a.view(), to, grabbed);
  const Eigen::Vector3d reached =
      forward_kinematics(a.robot(), d.q, d.root)[static_cast<std::size_t>(hand)] * d.grab_in_link;
  EXPECT_LT((reached - target).norm(), 0.25 * (grabbed - target).norm());
  viewport_release(a.app);
  a.frame();

  const Motion& after = a.app.editor.motion();
  EXPECT_EQ(a.app.editor.document().history().undo_label(), "Reach with l_forearm");
  int moved = 0;
  for (std::size_t j = 0; j < after.joints.size(); ++j) {
    const bool in_arm = after.joints[j].rfind("l_shoulder", 0) == 0 ||
                        after.joints[j] == "l_arm_yaw" || after.joints[j] == "l_elbow_pitch";
    if (after.keys[3].angles[j] != before.keys[3].angles[j]) {
      ++moved;
      EXPECT_TRUE(in_arm) << after.joints[j] << " moved";
    }
  }
  EXPECT_GE(moved, 2);
  expect_within_limits(after, a.robot());
  ASSERT_TRUE(a.app.editor.undo());
  EXPECT_EQ(a.app.editor.motion(), before);
}

// Play a little, pause, key the simulated posture: the key at the playhead takes the encoders'
// angles (clamped into the limits), as one undoable edit.
TEST(KeyFromSimulation, TheKeyTakesTheSimulatedEncoderAngles) {
  App a;
  EXPECT_THROW(key_from_simulation(a.app), std::invalid_argument);  // nothing simulated yet
  a.app.start_play(600);
  for (int i = 0; i < 2000 && a.app.experiment.view().time < 0.4; ++i) a.frame();
  ASSERT_GE(a.app.experiment.view().time, 0.4);
  a.app.toggle_pause();
  for (int i = 0; i < 5; ++i) a.frame();
  ASSERT_TRUE(a.app.experiment.view().paused);
  a.app.editor.select("l_elbow_pitch", 4);
  const Motion before = a.app.editor.motion();
  const Eigen::VectorXd encoders = a.app.experiment.view().joint_angles;
  ASSERT_EQ(encoders.size(), static_cast<Eigen::Index>(a.robot().joints.size()));
  key_from_simulation(a.app);
  const Motion& after = a.app.editor.motion();
  ASSERT_EQ(after.keys.size(), before.keys.size());  // the key at the playhead, replaced
  double largest_change = 0;
  for (std::size_t j = 0; j < after.joints.size(); ++j) {
    const RobotJoint& rj = a.robot().joints[j];
    const double want = std::clamp(encoders[static_cast<Eigen::Index>(j)], rj.lower, rj.upper);
    EXPECT_NEAR(after.keys[4].angles[j], want, 1e-12) << rj.name;
    EXPECT_NEAR(after.keys[4].angles[j], encoders[static_cast<Eigen::Index>(j)], 0.02) << rj.name;
    largest_change = std::max(largest_change, std::abs(want - before.keys[4].angles[j]));
  }
  EXPECT_GT(largest_change, 0.01);  // the simulation was elsewhere than key 4
  EXPECT_EQ(a.app.editor.document().history().undo_label(), "Key from simulation");
  ASSERT_TRUE(a.app.editor.undo());
  EXPECT_EQ(a.app.editor.motion(), before);

  // Between keys: a new key there.
  a.app.editor.clear_selection();
  a.app.editor.set_playhead(0.77);
  key_from_simulation(a.app);
  EXPECT_EQ(a.app.editor.motion().keys.size(), before.keys.size() + 1);
  EXPECT_EQ(a.app.editor.motion().keys[*a.app.editor.selected_key()].time, 0.77);
  a.app.experiment.stop();
}

// With the onion skin on, the keys before and after the playhead show as translucent ghosts:
// where a neighbouring key's limb is and the robot is not, the picture is tinted blue (before)
// or orange (after) over what it showed without.
TEST(OnionSkin, TheNeighbouringKeysAreTranslucentGhosts) {
  App a;
  a.app.editor.select("l_elbow_pitch", 5);
  a.frame();
  a.frame();
  const Image plain = a.platform.context().read_pixels();
  a.app.viewport.onion_skin = true;
  a.frame();
  EXPECT_TRUE(a.app.frame_info.viewport_drawn);
  const Image ghosted = a.platform.context().read_pixels();
  keep(plain, "onion_off");
  keep(ghosted, "onion_on");
  const std::vector<GhostPosture> ghosts = onion_ghosts(a.app);
  ASSERT_EQ(ghosts.size(), 2u);
  const PanelRect& v = a.app.frame_info.viewport;
  std::size_t differing = 0;
  for (int y = static_cast<int>(v.y) + 20; y < static_cast<int>(v.y + v.h); ++y)
    for (int x = static_cast<int>(v.x); x < static_cast<int>(v.x + v.w); ++x)
      differing += difference(plain.at(x, y), ghosted.at(x, y)) > 12;
  EXPECT_GT(differing, 300u);

  // Over the picture, pixel by pixel (every third): where one ghost is and neither the other
  // nor the solid robot, the picture is tinted towards that ghost's colour — blue for the key
  // before, orange for the key after — and where neither a ghost nor the robot is, it is as it
  // was without the ghosts.
  const auto at = [&](const Image& im, int x, int y) {
    return im.at(static_cast<int>(v.x) + x, static_cast<int>(v.y) + y);
  };
  int seen[2] = {0, 0}, tinted[2] = {0, 0}, empty = 0, empty_same = 0;
  for (int y = 24; y < a.view().height - 2; y += 3)
    for (int x = 2; x < a.view().width - 2; x += 3) {
      const Ray ray = pixel_ray(a.view().camera, a.view().width, a.view().height,
                                Eigen::Vector2d(x + 0.5, y + 0.5));
      if (pick_link(a.robot(), editor_link_poses(a.app), ray)) continue;
      const auto before = pick_link(a.robot(), ghosts[0].link_poses, ray);
      const auto after = pick_link(a.robot(), ghosts[1].link_poses, ray);
      const auto p = at(plain, x, y), q = at(ghosted, x, y);
      if (!before && !after) {
        ++empty;
        empty_same += difference(p, q) == 0;
        continue;
      }
      if (before && after) continue;
      const int g = before ? 0 : 1;
      ++seen[g];
      const int shift = g == 0 ? (q[2] - q[0]) - (p[2] - p[0]) : (q[0] - q[2]) - (p[0] - p[2]);
      tinted[g] += difference(p, q) > 20 && shift > 15;
    }
  for (int g = 0; g < 2; ++g) {
    EXPECT_GE(seen[g], 15) << "ghost " << g << " hardly shows beside the robot";
    EXPECT_GE(tinted[g], 0.9 * seen[g]) << "ghost " << g << ": " << tinted[g] << " of " << seen[g];
  }
  EXPECT_GE(empty_same, 0.99 * empty) << empty_same << " of " << empty;
  // Off again: the picture without ghosts.
  a.app.viewport.onion_skin = false;
  a.frame();
  const Image off = a.platform.context().read_pixels();
  std::size_t still = 0;
  for (int y = static_cast<int>(v.y) + 20; y < static_cast<int>(v.y + v.h); ++y)
    for (int x = static_cast<int>(v.x); x < static_cast<int>(v.x + v.w); ++x)
      still += difference(plain.at(x, y), off.at(x, y)) > 0;
  EXPECT_EQ(still, 0u);
}

}  // namespace
}  // namespace sg
