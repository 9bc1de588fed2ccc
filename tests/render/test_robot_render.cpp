// Headless pixel checks of the 3D renderer through the offscreen (OSMesa) context: the robot is
// drawn where the camera projects it, a changed posture changes the image where the moved
// links are and nowhere else, FSR colouring reddens a loaded shape, terrain kinds differ,
// posture thumbnails stand on the ground, a frame drawn straight into a framebuffer with depth
// is the one copied from the renderer's own target, and one shadow lookup per fragment casts
// the shadow of four. No display, no GPU. Set SG_TEST_IMAGE_DIR to keep
// the images for a look.
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

#include "core/robot/kinematics.h"
#include "core/robot/robot_loader.h"
#include "core/sim/terrain.h"
#include "render/osmesa_context.h"
#include "render/png_io.h"
#include "render/posture_image.h"
#include "render/robot_camera.h"
#include "render/robot_renderer.h"
#include "render/scene_colors.h"
#include "render/shape_bounds.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

constexpr int kWidth = 320, kHeight = 240;

const RobotModel& humanoid() {
  static const RobotModel robot =
      load_robot(std::string(SG_SOURCE_DIR) + "/assets/robot/humanoid22.urdf");
  return robot;
}

Eigen::VectorXd zero_posture() {
  return Eigen::VectorXd::Zero(static_cast<Eigen::Index>(humanoid().joints.size()));
}

void keep(const Image& image, const std::string& name) {
  if (const char* dir = std::getenv("SG_TEST_IMAGE_DIR"))
    write_png(image, std::string(dir) + "/" + name + ".png");
}

int channel_difference(const std::array<std::uint8_t, 4>& a, const std::array<std::uint8_t, 4>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

std::array<std::uint8_t, 4> pixel_at(const Image& image, const Eigen::Vector2d& p) {
  return image.at(static_cast<int>(p.x()), static_cast<int>(p.y()));
}

int redness(const std::array<std::uint8_t, 4>& c) {
  return c[0] - (c[1] + c[2]) / 2;
}

// One context and renderer for the whole suite: creating them (shader compilation) is most of
// the cost of a frame.
class RobotRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = std::make_unique<OsMesaContext>(kWidth, kHeight);
    renderer_ = std::make_unique<RobotRenderer>();
  }
  static void TearDownTestSuite() {
    renderer_.reset();
    context_.reset();
  }

  Image render(const Scene& scene, const OrbitCamera& camera) {
    context_->make_current();
    renderer_->draw(scene, camera, kWidth, kHeight);
    return context_->read_pixels();
  }

  // The robot standing in posture q on flat ground (or with no ground).
  Scene standing(const Eigen::VectorXd& q, const Terrain* terrain) {
    Scene scene;
    scene.robot = &humanoid();
    scene.link_poses = grounded_posture(humanoid(), q, Eigen::Vector3d::Zero());
    scene.terrain = terrain;
    return scene;
  }

  // The ground alone, seen three-quarter from `distance` metres at `target`.
  static OrbitCamera ground_camera(const Eigen::Vector3d& target, double distance) {
    OrbitCamera camera = camera_from_preset(CameraPreset::ThreeQuarter);
    camera.target = target;
    camera.distance = distance;
    return camera;
  }
  Image ground_image(const Terrain& terrain, const OrbitCamera& camera) {
    Scene scene;
    scene.terrain = &terrain;
    return render(scene, camera);
  }

  OrbitCamera camera_for(const Scene& scene, CameraPreset preset = CameraPreset::ThreeQuarter) {
    return camera_on_robot(preset, *scene.robot, scene.link_poses,
                           robot_box_center(*scene.robot, scene.link_poses), kWidth, kHeight);
  }

  static std::unique_ptr<OsMesaContext> context_;
  static std::unique_ptr<RobotRenderer> renderer_;
  Terrain flat_ = make_terrain(Condition{}, 1);
};

std::unique_ptr<OsMesaContext> RobotRender::context_;
std::unique_ptr<RobotRenderer> RobotRender::renderer_;

TEST_F(RobotRender, RobotIsDrawnWhereTheCameraProjectsIt) {
  const Scene with_robot = standing(zero_posture(), &flat_);
  Scene ground_only = with_robot;
  ground_only.robot = nullptr;
  const OrbitCamera camera = camera_for(with_robot);
  const Image robot = render(with_robot, camera);
  const Image ground = render(ground_only, camera);
  keep(robot, "robot_standing");
  // The torso (root link) and the head, projected with the camera's own matrices.
  const RobotModel& r = humanoid();
  for (const char* link : {"torso", "head", "l_shin"}) {
    const int i = r.link_index(link);
    ASSERT_GE(i, 0) << link;
    const Eigen::Vector3d centre =
        shape_world_pose(r.links[i].shapes.at(0), with_robot.link_poses[i]).translation();
    const auto px = project_to_pixel(camera, kWidth, kHeight, centre);
    ASSERT_TRUE(px) << link;
    EXPECT_GT(channel_difference(pixel_at(robot, *px), pixel_at(ground, *px)), 30)
        << link << " at " << px->transpose();
  }
  // The corners show the ground (or sky), as without the robot.
  for (auto [x, y] : {std::pair{0, 0}, std::pair{kWidth - 1, 0}, std::pair{0, kHeight - 1},
                      std::pair{kWidth - 1, kHeight - 1}})
    EXPECT_EQ(robot.at(x, y), ground.at(x, y)) << x << "," << y;
}

TEST_F(RobotRender, EmptySceneIsTheBackgroundColour) {
  Scene scene;
  scene.background = {0.2f, 0.4f, 0.6f, 1.0f};
  const Image image = render(scene, OrbitCamera{});
  EXPECT_EQ(image.at(0, 0), (std::array<std::uint8_t, 4>{51, 102, 153, 255}));
  EXPECT_EQ(image.at(kWidth / 2, kHeight / 2), image.at(0, 0));
}

TEST_F(RobotRender, RaisingAnArmChangesTheImageOnlyAroundThatArm) {
  const RobotModel& r = humanoid();
  Eigen::VectorXd raised = zero_posture();
  raised[r.joint_index("r_shoulder_pitch")] = -M_PI / 2;  // arm forward
  // No ground and no shadows: the arm's shadow would move too. Same camera for both.
  Scene before = standing(zero_posture(), nullptr), after = standing(raised, nullptr);
  before.draw_shadow = after.draw_shadow = false;
  const OrbitCamera camera = camera_for(before);
  const Image a = render(before, camera), b = render(after, camera);
  keep(b, "robot_arm_raised");
  // Where the links that moved project to, in either posture (plus a margin for edges).
  Eigen::AlignedBox2d arm;
  for (size_t i = 0; i < r.links.size(); ++i) {
    if (before.link_poses[i].isApprox(after.link_poses[i], 1e-9)) continue;
    for (const auto* poses : {&before.link_poses, &after.link_poses}) {
      std::vector<Eigen::Isometry3d> only(poses->size(), Eigen::Isometry3d::Identity());
      only[i] = (*poses)[i];
      RobotModel one_link = r;
      for (size_t k = 0; k < one_link.links.size(); ++k)
        if (k != i) one_link.links[k].shapes.clear();
      for (const auto& p : shape_corner_points(one_link, only))
        arm.extend(*project_to_pixel(camera, kWidth, kHeight, p));
    }
  }
  ASSERT_FALSE(arm.isEmpty());
  arm.extend(arm.min() - Eigen::Vector2d(3, 3));
  arm.extend(arm.max() + Eigen::Vector2d(3, 3));
  int inside = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (channel_difference(a.at(x, y), b.at(x, y)) < 10) continue;
      (arm.contains(Eigen::Vector2d(x + 0.5, y + 0.5)) ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 200);
  EXPECT_EQ(outside, 0);
}

TEST_F(RobotRender, FsrColouringMakesALoadedShapeRedder) {
  const RobotModel& r = humanoid();
  Scene scene = standing(zero_posture(), nullptr);
  const OrbitCamera camera = camera_for(scene);
  Eigen::VectorXd forces = Eigen::VectorXd::Zero(r.fsr_count());
  scene.shape_colors = fsr_force_colors(r, forces, 10);
  const Image unloaded = render(scene, camera);
  const auto names = r.fsr_names();
  const int torso =
      static_cast<int>(std::find(names.begin(), names.end(), "torso_0") - names.begin());
  ASSERT_LT(torso, r.fsr_count());
  forces[torso] = 12;
  scene.shape_colors = fsr_force_colors(r, forces, 10);
  const Image loaded = render(scene, camera);
  keep(loaded, "robot_torso_loaded");
  const auto torso_px = project_to_pixel(camera, kWidth, kHeight,
                                         scene.link_poses[r.link_index("torso")].translation());
  const auto head_px = project_to_pixel(camera, kWidth, kHeight,
                                        shape_world_pose(r.links[r.link_index("head")].shapes[0],
                                                         scene.link_poses[r.link_index("head")])
                                            .translation());
  ASSERT_TRUE(torso_px && head_px);
  EXPECT_GT(redness(pixel_at(loaded, *torso_px)), redness(pixel_at(unloaded, *torso_px)) + 60);
  EXPECT_GT(redness(pixel_at(loaded, *torso_px)), redness(pixel_at(loaded, *head_px)) + 60);
  EXPECT_EQ(pixel_at(loaded, *head_px), pixel_at(unloaded, *head_px));  // unloaded stays grey
}

TEST_F(RobotRender, SlopeAndRoughTerrainLookDifferentFromFlat) {
  const Terrain slope = make_terrain(Condition::parse("slope=20"), 1);
  const Terrain rough = make_terrain(Condition::parse("rough:3"), 1);
  const OrbitCamera camera = ground_camera(Eigen::Vector3d(0.5, 0, 0), 2.0);
  auto image_of = [&](const Terrain& t) { return ground_image(t, camera); };
  const Image f = image_of(flat_), s = image_of(slope), g = image_of(rough);
  keep(s, "terrain_slope");
  keep(g, "terrain_rough");
  auto changed_fraction = [](const Image& a, const Image& b) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
      for (int x = 0; x < a.width; ++x) n += channel_difference(a.at(x, y), b.at(x, y)) > 12;
    return static_cast<double>(n) / (a.width * a.height);
  };
  EXPECT_GT(changed_fraction(f, s), 0.3);
  EXPECT_GT(changed_fraction(f, g), 0.3);
  EXPECT_GT(changed_fraction(s, g), 0.3);
}

// A link is drawn as its <visual> geometry where it has one (RobotLink::visuals), not as its
// collision shapes: a head whose visual is a box twice the collision sphere's size covers
// pixels beside the sphere that the collision shape leaves to the ground.
TEST_F(RobotRender, ALinksVisualGeometryIsWhatIsDrawn) {
  RobotModel robot = humanoid();
  const int head = robot.link_index("head");
  ASSERT_GE(head, 0);
  CollisionShape box = robot.links[head].shapes.at(0);  // the 4 cm sphere
  box.kind = CollisionShape::Kind::Box;
  box.size = Eigen::Vector3d(0.16, 0.16, 0.16);
  robot.links[head].visuals = {box};
  Scene with_sphere = standing(zero_posture(), &flat_);
  Scene with_box = with_sphere;
  with_box.robot = &robot;
  const OrbitCamera camera = camera_for(with_sphere);
  const Image sphere = render(with_sphere, camera), cube = render(with_box, camera);
  keep(cube, "visual_box_head");
  const Eigen::Isometry3d centre =
      shape_world_pose(box, with_sphere.link_poses[static_cast<size_t>(head)]);
  // 6 cm up from the head's centre: beyond the 4 cm sphere, inside the 8 cm half-box.
  const auto px =
      project_to_pixel(camera, kWidth, kHeight, centre.translation() + Eigen::Vector3d(0, 0, 0.06));
  ASSERT_TRUE(px);
  EXPECT_GT(channel_difference(pixel_at(cube, *px), pixel_at(sphere, *px)), 30) << px->transpose();
  // The touch sensors are still the collision shapes: one per shape, unchanged.
  EXPECT_EQ(robot.fsr_count(), humanoid().fsr_count());
}

// The bar of obstacle=H@X (issue 16) is drawn where the simulation puts it: the pixel its top
// face's centre projects to changes from the bare ground, the sky above it does not.
TEST_F(RobotRender, AnObstacleBarIsDrawnWhereItStands) {
  Terrain with_bar = flat_;
  with_bar.obstacles.push_back(
      obstacle_bar(Condition::Obstacle{0.04, 0.3}, with_bar, Eigen::Vector3d::Zero()));
  const OrbitCamera camera = ground_camera(Eigen::Vector3d(0.3, 0, 0), 1.5);
  auto image_of = [&](const Terrain& t) { return ground_image(t, camera); };
  const Image bare = image_of(flat_), bar = image_of(with_bar);
  keep(bar, "terrain_obstacle");
  const TerrainBox& box = with_bar.obstacles.front();
  const Eigen::Vector3d top = box.center + box.rotation * Eigen::Vector3d(0, 0, box.size.z() / 2);
  const auto px = project_to_pixel(camera, kWidth, kHeight, top);
  ASSERT_TRUE(px);
  EXPECT_GT(channel_difference(pixel_at(bar, *px), pixel_at(bare, *px)), 12) << px->transpose();
  EXPECT_EQ(bar.at(kWidth / 2, 0), bare.at(kWidth / 2, 0));  // the sky at the top
}

TEST_F(RobotRender, APushIsDrawnAsAnArrowOntoThePointItActsOn) {
  const OrbitCamera camera = ground_camera(Eigen::Vector3d(0, 0, 0.1), 1.2);
  const Eigen::Vector3d torso(0, 0, 0.12), force(0, 40, 0);  // 40 N to the left
  Scene bare;
  bare.terrain = &flat_;
  Scene pushed = bare;
  pushed.forces.push_back({torso, force});
  const Image a = render(bare, camera), b = render(pushed, camera);
  keep(b, "push_arrow");
  // Along the shaft, behind the tip: the arrow's colour (magenta: red and blue over green).
  const double length = force_arrow_length(40);
  for (const double at : {0.3, 0.6}) {
    const auto px =
        project_to_pixel(camera, kWidth, kHeight, torso - force.normalized() * length * at);
    ASSERT_TRUE(px);
    const auto c = pixel_at(b, *px);
    EXPECT_GT(channel_difference(c, pixel_at(a, *px)), 40) << at;
    EXPECT_GT(int(c[0]), int(c[1]) + 40) << at;
    EXPECT_GT(int(c[2]), int(c[1]) + 10) << at;
  }
  // Nothing beyond the tip: the point itself is past the head's apex by nothing, a little
  // further is ground.
  const auto beyond = project_to_pixel(camera, kWidth, kHeight, torso + force.normalized() * 0.05);
  ASSERT_TRUE(beyond);
  EXPECT_LT(channel_difference(pixel_at(b, *beyond), pixel_at(a, *beyond)), 12);
  // A force of zero draws nothing.
  Scene zero = bare;
  zero.forces.push_back({torso, Eigen::Vector3d::Zero()});
  const Image z = render(zero, camera);
  int differing = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) differing += channel_difference(z.at(x, y), a.at(x, y)) > 0;
  EXPECT_EQ(differing, 0);
}

TEST_F(RobotRender, GridAndShadowAreDrawnOnTheGround) {
  const Scene full = standing(zero_posture(), &flat_);
  Scene no_grid = full, no_shadow = full;
  no_grid.draw_grid = false;
  no_shadow.draw_shadow = false;
  const OrbitCamera camera = camera_for(full);
  const Image a = render(full, camera), b = render(no_grid, camera), c = render(no_shadow, camera);
  int grid_pixels = 0, darker_with_shadow = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      grid_pixels += channel_difference(a.at(x, y), b.at(x, y)) > 20;
      darker_with_shadow += a.at(x, y)[1] + 20 < c.at(x, y)[1];
    }
  }
  EXPECT_GT(grid_pixels, 500);
  EXPECT_GT(darker_with_shadow, 300);
}

// A frame drawn into a framebuffer of our own, with a colour texture and, if asked, a depth
// buffer like the renderer's own target's (24 bits and stencil).
Image render_into_framebuffer(RobotRenderer& renderer, const Scene& scene,
                              const OrbitCamera& camera, bool with_depth) {
  GLuint texture = 0, depth = 0, framebuffer = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kWidth, kHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  if (with_depth) {
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, kWidth, kHeight);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
  }
  EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  renderer.draw(scene, camera, kWidth, kHeight);
  Image image(kWidth, kHeight);
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  image.flip_rows();  // glReadPixels rows run bottom-up
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  if (depth) glDeleteRenderbuffers(1, &depth);
  glDeleteTextures(1, &texture);
  return image;
}

// Without multisampling the renderer draws straight into a destination that has a depth
// buffer; into one without (an ImGui texture may have none) it draws into its own target and
// copies the frame over. Both must give the same picture, pixel for pixel.
TEST_F(RobotRender, DrawingStraightIntoTheDestinationGivesTheCopiedFrame) {
  Terrain rough = make_terrain(Condition::parse("rough:3"), 1);
  const Scene scene = standing(zero_posture(), &rough);
  const OrbitCamera camera = camera_for(scene);
  context_->make_current();
  const Image direct = render_into_framebuffer(*renderer_, scene, camera, true);
  const Image copied = render_into_framebuffer(*renderer_, scene, camera, false);
  keep(direct, "direct");
  int different = 0, robot = 0;
  Scene ground_only = scene;
  ground_only.robot = nullptr;
  const Image ground = render(ground_only, camera);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      different += copied.at(x, y) != direct.at(x, y);
      robot += channel_difference(direct.at(x, y), ground.at(x, y)) > 30;
    }
  EXPECT_EQ(different, 0);
  EXPECT_GT(robot, 1000);  // the robot is in the picture, in front of the tiles
}

// The interactive frame looks the shadow map up once per fragment (a 2x2 filter), still images
// four times: the same shadow, only its edge a little sharper.
TEST_F(RobotRender, OneShadowLookupCastsTheShadowOfFour) {
  RendererOptions four;
  four.shadow_taps = kStillImageShadowTaps;
  RobotRenderer still(four);
  const Scene scene = standing(zero_posture(), &flat_);
  Scene unshadowed = scene;
  unshadowed.draw_shadow = false;
  const OrbitCamera camera = camera_for(scene);
  const Image one = render(scene, camera), none = render(unshadowed, camera);
  context_->make_current();
  still.draw(scene, camera, kWidth, kHeight);
  const Image four_taps = context_->read_pixels();
  int shadowed_one = 0, shadowed_four = 0, apart = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      shadowed_one += one.at(x, y)[1] + 20 < none.at(x, y)[1];
      shadowed_four += four_taps.at(x, y)[1] + 20 < none.at(x, y)[1];
      apart += channel_difference(one.at(x, y), four_taps.at(x, y)) > 30;
    }
  EXPECT_GT(shadowed_four, 300);
  EXPECT_NEAR(shadowed_one, shadowed_four, 0.1 * shadowed_four);
  EXPECT_LT(apart, 0.1 * shadowed_four);  // the edge only
  EXPECT_THROW(RobotRenderer(RendererOptions{0, 1024, 2}), std::invalid_argument);
}

TEST_F(RobotRender, TrailIsDrawnInItsColour) {
  Scene scene;
  scene.terrain = &flat_;
  scene.com_trail = {{-0.3, 0, 0.1}, {0, 0, 0.1}, {0.3, 0, 0.1}};
  scene.trail_color = {0, 0, 1};
  OrbitCamera camera = camera_from_preset(CameraPreset::Side);
  camera.target = Eigen::Vector3d(0, 0, 0.1);
  camera.distance = 1;
  const Image image = render(scene, camera);
  const auto px = project_to_pixel(camera, kWidth, kHeight, Eigen::Vector3d(0.1, 0, 0.1));
  ASSERT_TRUE(px);
  const auto c = pixel_at(image, *px);
  EXPECT_GT(c[2], 200);
  EXPECT_LT(c[0], 60);
}

// An onion-skin ghost (Scene::ghosts) of the robot with its right arm forward: where the arm
// sticks out, the ground shows through a blue tint (neither the ground nor the solid arm);
// where the ghost's head coincides with the solid one, the solid robot is untouched.
TEST_F(RobotRender, AGhostIsATranslucentTintDepthTestedAgainstTheRobot) {
  const RobotModel& r = humanoid();
  Eigen::VectorXd raised = zero_posture();
  raised[r.joint_index("r_shoulder_pitch")] = -M_PI / 2;
  const Scene plain = standing(zero_posture(), &flat_);
  Scene ghosted = plain;
  const Rgb blue{0.1, 0.3, 1.0};
  ghosted.ghosts.push_back({standing(raised, nullptr).link_poses, blue, 0.4f});
  const Scene solid_raised = standing(raised, &flat_);
  const OrbitCamera camera = camera_for(plain);
  const Image a = render(plain, camera), g = render(ghosted, camera),
              s = render(solid_raised, camera);
  keep(g, "robot_ghost");
  const auto centre_of = [&](const char* link, const std::vector<Eigen::Isometry3d>& poses) {
    const int i = r.link_index(link);
    return *project_to_pixel(camera, kWidth, kHeight,
                             shape_world_pose(r.links[i].shapes.at(0), poses[i]).translation());
  };
  const Eigen::Vector2d forearm = centre_of("r_forearm", ghosted.ghosts[0].link_poses);
  const auto tinted = pixel_at(g, forearm), under = pixel_at(a, forearm);
  EXPECT_GT(channel_difference(tinted, under), 25) << "no ghost where its arm is";
  EXPECT_GT(channel_difference(tinted, pixel_at(s, forearm)), 25) << "the ghost is opaque";
  EXPECT_GT(tinted[2] - tinted[0], under[2] - under[0] + 10) << "not tinted blue";
  const Eigen::Vector2d head = centre_of("head", plain.link_poses);
  EXPECT_EQ(pixel_at(g, head), pixel_at(a, head)) << "a ghost drew over the solid robot";
  // Far from the robot nothing changes.
  EXPECT_EQ(g.at(2, 2), a.at(2, 2));
}

TEST(PostureImage, StandsOnTheGround) {
  const auto poses = grounded_posture(humanoid(), zero_posture(), Eigen::Vector3d(0, 0.3, 0));
  EXPECT_NEAR(lowest_point_z(humanoid(), poses), 0, 1e-12);
}

TEST(PostureImage, TransparentThumbnailHasTheRobotInTheMiddle) {
  PostureImageOptions options;
  options.transparent = true;
  const Image image =
      render_posture(humanoid(), zero_posture(), Eigen::Vector3d::Zero(), 96, 128, options);
  keep(image, "posture_thumbnail");
  ASSERT_EQ(image.width, 96);
  ASSERT_EQ(image.height, 128);
  EXPECT_EQ(image.at(0, 0)[3], 0);
  EXPECT_EQ(image.at(95, 127)[3], 0);
  EXPECT_EQ(image.at(48, 64)[3], 255);
  // The shadow: translucent black pixels under the robot.
  int shadow = 0;
  for (int y = 64; y < 128; ++y)
    for (int x = 0; x < 96; ++x) {
      const auto c = image.at(x, y);
      shadow += c[3] > 20 && c[3] < 200 && c[0] < 10;
    }
  EXPECT_GT(shadow, 20);
}

TEST(PostureImage, KneelingThumbnailOnWhiteShowsItsShadow) {
  PostureRenderer renderer;
  const Eigen::VectorXd q = test::kneeling_pose(humanoid());
  const Image image = renderer.render(humanoid(), q, test::kneeling_rpy(), 160, 120);
  PostureImageOptions no_shadow;
  no_shadow.shadow = false;
  const Image bare = renderer.render(humanoid(), q, test::kneeling_rpy(), 160, 120, no_shadow);
  keep(image, "posture_kneeling");
  int robot = 0, shadow = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto c = image.at(x, y), b = bare.at(x, y);
      if (b != std::array<std::uint8_t, 4>{255, 255, 255, 255}) ++robot;
      // Background without the shadow, grey with it: the shadow on the undrawn ground.
      if (b == std::array<std::uint8_t, 4>{255, 255, 255, 255} && c[0] < 220 &&
          std::abs(c[0] - c[2]) < 3)
        ++shadow;
    }
  }
  EXPECT_GT(robot, 1500);
  EXPECT_GT(shadow, 100);
}

TEST(PostureImage, OneRendererServesManyPostures) {
  PostureRenderer renderer;
  const Image white = renderer.render(humanoid(), zero_posture(), Eigen::Vector3d::Zero(), 64, 64);
  EXPECT_EQ(white.at(0, 0), (std::array<std::uint8_t, 4>{255, 255, 255, 255}));
  Eigen::VectorXd crouch = zero_posture();
  crouch[humanoid().joint_index("l_knee_pitch")] = 1.2;
  crouch[humanoid().joint_index("r_knee_pitch")] = 1.2;
  const Image other = renderer.render(humanoid(), crouch, Eigen::Vector3d::Zero(), 80, 60);
  EXPECT_EQ(other.width, 80);
  EXPECT_NE(white.rgba, renderer.render(humanoid(), crouch, Eigen::Vector3d::Zero(), 64, 64).rgba);
}

}  // namespace
}  // namespace sg
