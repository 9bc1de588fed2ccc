#include "render/robot_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "render/gpu_mesh.h"
#include "render/limb_chains.h"
#include "render/render_target.h"
#include "render/renderer_shaders.h"
#include "render/scene_colors.h"
#include "render/shader_program.h"
#include "render/shadow_map.h"
#include "render/shape_bounds.h"
#include "render/terrain_geometry.h"

namespace sg {

namespace {

const Rgb kGroundColor{0.80, 0.79, 0.76};
const Rgb kTileColor{0.66, 0.57, 0.46};
const Eigen::Vector4f kMinorGridColor(0.38f, 0.40f, 0.44f, 0.35f);
const Eigen::Vector4f kMajorGridColor(0.30f, 0.32f, 0.36f, 0.75f);
constexpr double kGroundSize = 200;  // m: the "infinite" plane, well past the grid's fade
constexpr double kGridLift = 0.001;  // m above the plane, over the plane's depth
constexpr float kShadowStrength = 0.75f;
constexpr float kCatcherAlpha = 0.35f;  // shadow darkness without a drawn ground
constexpr double kShadowOffsetTexels = 3.5;

Eigen::Vector3f to_float(const Rgb& c) {
  return Eigen::Vector3f(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b));
}

Eigen::Matrix4d scaled(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale) {
  Eigen::Matrix4d m = pose.matrix();
  m.block<3, 3>(0, 0) = pose.linear() * scale.asDiagonal();
  return m;
}

// The unit mesh's scale for a shape (mesh_data.h: unit box, radius-1 sphere and cylinder).
Eigen::Vector3d mesh_scale(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      return s.size;
    case CollisionShape::Kind::Sphere:
      return Eigen::Vector3d::Constant(s.size.x());
    case CollisionShape::Kind::Cylinder:
      return Eigen::Vector3d(s.size.x(), s.size.x(), s.size.z());
  }
  return Eigen::Vector3d::Ones();
}

// A small, fixed variation per tile so neighbouring tiles of the rough field stay apart.
Rgb tile_color(size_t index) {
  std::uint32_t h = static_cast<std::uint32_t>(index) * 2654435761u;
  h ^= h >> 15;
  const double f = 0.80 + 0.40 * static_cast<double>(h % 1000) / 999.0;
  return {std::min(1.0, kTileColor.r * f), std::min(1.0, kTileColor.g * f),
          std::min(1.0, kTileColor.b * f)};
}

// Texture coordinates from clip space: [-1, 1] to [0, 1] on every axis.
Eigen::Matrix4d clip_to_texture() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity() * 0.5;
  m(3, 3) = 1;
  m.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(0.5);
  return m;
}

}  // namespace

Eigen::Vector3d sun_direction() {
  return Eigen::Vector3d(0.35, -0.45, 1.0).normalized();
}

struct RobotRenderer::Impl {
  ShaderProgram lit{shaders::kLitVertex, shaders::kLitFragment, "lit"};
  ShaderProgram flat{shaders::kFlatVertex, shaders::kFlatFragment, "flat"};
  ShaderProgram depth{shaders::kDepthVertex, shaders::kDepthFragment, "depth"};
  GpuMesh box{make_unit_box()};
  GpuMesh sphere{make_unit_sphere()};
  GpuMesh cylinder{make_unit_cylinder()};
  GpuMesh quad{make_unit_quad()};
  StreamedGeometry lines;
  RenderTarget target;
  ShadowMap shadow_map;
  std::vector<std::pair<double, size_t>> tile_order;  // reused every frame

  explicit Impl(const RendererOptions& options)
      : target(options.msaa_samples), shadow_map(options.shadow_map_size) {}

  const GpuMesh& mesh_of(const CollisionShape& s) const {
    switch (s.kind) {
      case CollisionShape::Kind::Sphere:
        return sphere;
      case CollisionShape::Kind::Cylinder:
        return cylinder;
      case CollisionShape::Kind::Box:
        break;
    }
    return box;
  }

  void draw_lit(const GpuMesh& mesh, const Eigen::Matrix4d& model, const Rgb& color) const {
    const Eigen::Matrix3d normal_matrix = model.block<3, 3>(0, 0).inverse().transpose();
    lit.set("u_model", Eigen::Matrix4f(model.cast<float>()));
    lit.set("u_normal_matrix", Eigen::Matrix3f(normal_matrix.cast<float>()));
    lit.set("u_color", to_float(color));
    mesh.draw();
  }

  // The robot's depth as the sun sees it. Sets the lit shader's shadow uniforms.
  void draw_shadow_casters(const Scene& scene) const {
    const std::vector<Eigen::Vector3d> points = shape_corner_points(*scene.robot, scene.link_poses);
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : points) box.extend(p);
    const Eigen::Vector3d center = box.center();
    double radius = 0.05;
    for (const Eigen::Vector3d& p : points) radius = std::max(radius, (p - center).norm());
    radius *= 1.05;
    const Eigen::Matrix4d sun = sun_view_projection(sun_direction(), center, radius);
    shadow_map.begin_casters();
    depth.use();
    depth.set("u_view_projection", Eigen::Matrix4f(sun.cast<float>()));
    // Slope-scaled bias against shadow acne; both faces cast, so thin plates shadow too.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    glDisable(GL_CULL_FACE);
    const RobotModel& robot = *scene.robot;
    for (size_t i = 0; i < robot.links.size(); ++i) {
      for (const CollisionShape& s : robot.links[i].shapes) {
        const Eigen::Matrix4d model =
            scaled(shape_world_pose(s, scene.link_poses[i]), mesh_scale(s));
        depth.set("u_model", Eigen::Matrix4f(model.cast<float>()));
        mesh_of(s).draw();
      }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glEnable(GL_CULL_FACE);
    lit.use();
    lit.set("u_shadow_matrix", Eigen::Matrix4f((clip_to_texture() * sun).cast<float>()));
    lit.set("u_shadow_texel", 1.0f / static_cast<float>(shadow_map.size()));
    const double texel_m = 2 * radius / shadow_map.size();
    lit.set("u_shadow_offset", static_cast<float>(kShadowOffsetTexels * texel_m));
    lit.set("u_shadow_strength", kShadowStrength);
  }

  Eigen::Isometry3d ground_pose(const Terrain& terrain, const OrbitCamera& camera) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = plane_rotation(terrain.plane_normal);
    pose.translation() = project_onto_plane(terrain.plane_normal, camera.target);
    return pose;
  }

  // Tiles nearest first, then the plane: on llvmpipe shading fragments is the cost of a
  // frame, and front to back the depth test rejects hidden ones before they are shaded.
  void draw_ground(const Scene& scene, const OrbitCamera& camera) {
    const Terrain& terrain = *scene.terrain;
    const Eigen::Vector3d eye = camera.eye();
    tile_order.resize(terrain.tiles.size());
    for (size_t i = 0; i < tile_order.size(); ++i)
      tile_order[i] = {(terrain.tiles[i].center - eye).squaredNorm(), i};
    std::sort(tile_order.begin(), tile_order.end());
    for (const auto& [distance, i] : tile_order) {
      const TerrainBox& t = terrain.tiles[i];
      Eigen::Isometry3d tile = Eigen::Isometry3d::Identity();
      tile.linear() = t.rotation;
      tile.translation() = t.center;
      draw_lit(box, scaled(tile, t.size), tile_color(i));
    }
    if (scene.draw_ground_plane) {
      // Pushed back in depth so the grid, lifted a millimetre, wins over it.
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 1.0f);
      draw_lit(quad,
               scaled(ground_pose(terrain, camera), Eigen::Vector3d(kGroundSize, kGroundSize, 1)),
               kGroundColor);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
  }

  void draw_robot(const Scene& scene) const {
    const RobotModel& robot = *scene.robot;
    const std::vector<Rgb> palette =
        scene.shape_colors.empty() ? link_colors(robot) : std::vector<Rgb>{};
    const std::vector<Rgb>& colors = scene.shape_colors.empty() ? palette : scene.shape_colors;
    const std::vector<LimbPosition> limbs = limb_positions(robot);
    size_t k = 0;
    for (size_t i = 0; i < robot.links.size(); ++i) {
      // Neighbouring boxes of a limb overlap at their joint with coplanar side faces: pull
      // every other segment forward by a few depth units so one face wins, not a dither.
      if (limbs[i].segment % 2) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1.0f, -4.0f);
      }
      for (const CollisionShape& s : robot.links[i].shapes) {
        const Rgb color = k < colors.size() ? colors[k] : Rgb{0.7, 0.7, 0.7};
        ++k;
        draw_lit(mesh_of(s), scaled(shape_world_pose(s, scene.link_poses[i]), mesh_scale(s)),
                 color);
      }
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
  }

  // Only the shadow, on a ground plane that is not drawn (thumbnails on white or clear).
  void draw_shadow_catcher(const Scene& scene, const OrbitCamera& camera) const {
    lit.set("u_shadow_catcher", kCatcherAlpha);
    draw_lit(
        quad,
        scaled(ground_pose(*scene.terrain, camera), Eigen::Vector3d(kGroundSize, kGroundSize, 1)),
        kGroundColor);
    lit.set("u_shadow_catcher", 0.0f);
  }

  // Minor lines fade out sooner than major ones: far away, where the ground is seen at a
  // grazing angle, dense one-pixel lines would merge into a dark band.
  void draw_grid(const Scene& scene, const OrbitCamera& camera) {
    const Eigen::Vector3d& n = scene.terrain->plane_normal;
    const double major_radius = std::max(1.5, 2.5 * camera.distance);
    const double minor_radius = std::max(0.8, 1.2 * camera.distance);
    const GridLines grid =
        make_grid_lines(n, camera.target, scene.grid_spacing, major_radius, 5, kGridLift);
    flat.set("u_model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    flat.set("u_fade_center", Eigen::Vector3f(project_onto_plane(n, camera.target).cast<float>()));
    flat.set("u_fade_normal", Eigen::Vector3f(n.normalized().cast<float>()));
    flat.set("u_eye", Eigen::Vector3f(camera.eye().cast<float>()));
    flat.set("u_fade_radius", static_cast<float>(minor_radius));
    flat.set("u_color", kMinorGridColor);
    lines.draw(grid.minor, StreamedGeometry::Primitive::Lines);
    flat.set("u_fade_radius", static_cast<float>(major_radius));
    flat.set("u_color", kMajorGridColor);
    lines.draw(grid.major, StreamedGeometry::Primitive::Lines);
  }

  void draw_trail(const Scene& scene, const OrbitCamera& camera) {
    const auto strip = ribbon_strip(scene.com_trail, camera.eye(), 0.006 * camera.distance);
    glDisable(GL_CULL_FACE);
    flat.set("u_model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    flat.set("u_fade_radius", 0.0f);
    flat.set("u_color", Eigen::Vector4f(to_float(scene.trail_color).homogeneous()));
    lines.draw(strip, StreamedGeometry::Primitive::TriangleStrip);
    glEnable(GL_CULL_FACE);
  }
};

RobotRenderer::RobotRenderer(const RendererOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}

RobotRenderer::~RobotRenderer() = default;

int RobotRenderer::msaa_samples() const {
  return impl_->target.samples();
}

void RobotRenderer::draw(const Scene& scene, const OrbitCamera& camera, int width, int height) {
  if (scene.robot && scene.link_poses.size() != scene.robot->links.size())
    throw std::invalid_argument("RobotRenderer: " + std::to_string(scene.link_poses.size()) +
                                " link poses for " + std::to_string(scene.robot->links.size()) +
                                " links");
  Impl& r = *impl_;
  GLint destination = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &destination);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);

  const bool shadows = scene.robot && scene.draw_shadow;
  if (shadows) {
    r.draw_shadow_casters(scene);
  } else {
    r.lit.use();
    r.lit.set("u_shadow_strength", 0.0f);
  }

  r.target.bind(width, height);
  glViewport(0, 0, width, height);
  glClearColor(scene.background[0], scene.background[1], scene.background[2], scene.background[3]);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Eigen::Matrix4f view_projection = camera.view_projection(width, height).cast<float>();

  // Solid geometry.
  r.lit.use();
  r.lit.set("u_view_projection", view_projection);
  r.lit.set("u_eye", Eigen::Vector3f(camera.eye().cast<float>()));
  r.lit.set("u_light_direction", Eigen::Vector3f(sun_direction().cast<float>()));
  r.shadow_map.bind_texture(0);
  r.lit.set_sampler("u_shadow_map", 0);
  r.lit.set("u_shadow_catcher", 0.0f);
  if (scene.robot) r.draw_robot(scene);  // in front of the ground: drawn first
  if (scene.terrain) r.draw_ground(scene, camera);

  // Translucent overlays: they test depth but do not write it. Alpha is blended so that a
  // transparent background stays transparent where nothing is drawn.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  if (scene.terrain && !scene.draw_ground_plane && shadows) r.draw_shadow_catcher(scene, camera);
  r.flat.use();
  r.flat.set("u_view_projection", view_projection);
  if (scene.terrain && scene.draw_ground_plane && scene.draw_grid) r.draw_grid(scene, camera);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  if (scene.com_trail.size() >= 2) r.draw_trail(scene, camera);

  r.target.resolve_into(static_cast<unsigned>(destination));
}

}  // namespace sg
