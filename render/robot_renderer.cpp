#include "render/robot_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "render/gpu_mesh.h"
#include "render/limb_chains.h"
#include "render/render_target.h"
#include "render/renderer_shaders.h"
#include "render/scene_colors.h"
#include "render/screen_rect.h"
#include "render/shader_program.h"
#include "render/shadow_footprint.h"
#include "render/shadow_map.h"
#include "render/shape_bounds.h"
#include "render/terrain_geometry.h"
#include "render/tile_batch.h"

namespace sg {

namespace {

const Rgb kGroundColor{0.80, 0.79, 0.76};
const Eigen::Vector4f kMinorGridColor(0.38f, 0.40f, 0.44f, 0.35f);
const Eigen::Vector4f kMajorGridColor(0.30f, 0.32f, 0.36f, 0.75f);
constexpr double kGroundSize = 200;  // m: the "infinite" plane, well past the grid's fade
constexpr double kGridLift = 0.001;  // m above the plane, over the plane's depth
constexpr float kShadowStrength = 0.75f;
constexpr float kCatcherAlpha = 0.35f;  // shadow darkness without a drawn ground
constexpr double kShadowOffsetTexels = 3.5;
// Texels around the casters' extent where a lookup can still see them: the offset along the
// normal plus the filter taps (0.75 texel out, each a bilinear 2x2), rounded up.
constexpr double kFootprintMarginTexels = 8;
constexpr GLuint kColorAttribute = 2;  // the lit shader's a_color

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
    case CollisionShape::Kind::Mesh:  // its bounding box, centred by shape_world_pose
      return s.size;
    case CollisionShape::Kind::Sphere:
      return Eigen::Vector3d::Constant(s.size.x());
    case CollisionShape::Kind::Cylinder:
      return Eigen::Vector3d(s.size.x(), s.size.x(), s.size.z());
  }
  return Eigen::Vector3d::Ones();
}

// What a link is drawn as: its visual geometry (the URDF's <visual>, RobotLink::visuals) or,
// for a model without one, its collision shapes. Shadows and ghosts use the same, so a finer
// visual mesh is not shadowed by the coarser collision hull around it.
const std::vector<CollisionShape>& drawn_shapes(const RobotLink& link) {
  return link.visuals.empty() ? link.shapes : link.visuals;
}

// The model matrix a shape is drawn with: a mesh's own triangles in its frame, the unit meshes
// scaled to the shape.
Eigen::Matrix4d shape_model(const CollisionShape& s, const Eigen::Isometry3d& link_pose) {
  if (s.kind == CollisionShape::Kind::Mesh && s.mesh) return (link_pose * s.origin).matrix();
  return scaled(shape_world_pose(s, link_pose), mesh_scale(s));
}

// Texture coordinates from clip space: [-1, 1] to [0, 1] on every axis.
Eigen::Matrix4d clip_to_texture() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity() * 0.5;
  m(3, 3) = 1;
  m.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(0.5);
  return m;
}

// Whether the bound draw framebuffer (`destination`) has a depth buffer of at least 24 bits (the
// renderer's own target's), so that a frame without multisampling can be drawn into it directly. On
// llvmpipe the copy from the renderer's target is a full-screen draw, a sixth of a frame.
bool destination_has_depth(GLint destination) {
  const GLenum attachment = destination == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint type = GL_NONE;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type == GL_NONE) return false;
  GLint bits = 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                        GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  return bits >= 24;
}

}  // namespace

Eigen::Vector3d sun_direction() {
  return Eigen::Vector3d(0.35, -0.45, 1.0).normalized();
}

struct RobotRenderer::Impl {
  // What the robot's shadow can fall on, and the rest (shadow_footprint.h).
  ShaderProgram lit_shadowed;
  ShaderProgram lit_plain{shaders::lit_vertex_source(false, 0).c_str(),
                          shaders::lit_fragment_source(false, 0).c_str(), "lit"};
  ShaderProgram flat{shaders::kFlatVertex, shaders::kFlatFragment, "flat"};
  ShaderProgram depth{shaders::kDepthVertex, shaders::kDepthFragment, "depth"};
  GpuMesh box{make_unit_box()};
  GpuMesh sphere{make_unit_sphere()};
  GpuMesh cylinder{make_unit_cylinder()};
  GpuMesh quad{make_unit_quad()};
  GpuMesh cone{make_unit_cone()};
  StreamedGeometry lines;
  TileBatch tiles;
  RenderTarget target;
  ShadowMap shadow_map;
  // This frame's shadow: none, or where it can fall (the footprint, the tiles it may reach);
  // where it can be seen on the ground: a rectangle of pixels and the rest of the viewport
  // around it, or no rectangle for everywhere.
  std::optional<ShadowFootprint> footprint;
  std::vector<char> tile_shadowed;
  std::optional<PixelRect> shadow_rect;
  std::vector<PixelRect> around_shadow;

  explicit Impl(const RendererOptions& options)
      : lit_shadowed(shaders::lit_vertex_source(true, shadow_taps(options)).c_str(),
                     shaders::lit_fragment_source(true, shadow_taps(options)).c_str(),
                     "lit (shadowed)"),
        target(options.msaa_samples),
        shadow_map(options.shadow_map_size) {}

  static int shadow_taps(const RendererOptions& options) {
    if (options.shadow_taps != 1 && options.shadow_taps != 4)
      throw std::invalid_argument("RendererOptions: shadow_taps must be 1 or 4, not " +
                                  std::to_string(options.shadow_taps));
    return options.shadow_taps;
  }

  // A mesh shape's triangles on the GPU, uploaded when first drawn (a context is current then)
  // and kept while the renderer lives; keyed by the shared mesh, which the key keeps alive.
  mutable std::map<std::shared_ptr<const TriangleMesh>, std::unique_ptr<GpuMesh>> shape_meshes;

  const GpuMesh& mesh_of(const CollisionShape& s) const {
    if (s.kind == CollisionShape::Kind::Mesh && s.mesh) {
      std::unique_ptr<GpuMesh>& m = shape_meshes[s.mesh];
      if (!m) m = std::make_unique<GpuMesh>(make_two_sided_mesh(*s.mesh));
      return *m;
    }
    switch (s.kind) {
      case CollisionShape::Kind::Sphere:
        return sphere;
      case CollisionShape::Kind::Cylinder:
        return cylinder;
      case CollisionShape::Kind::Box:
      case CollisionShape::Kind::Mesh:
        break;
    }
    return box;
  }

  const ShaderProgram& lit(bool shadowed) const { return shadowed ? lit_shadowed : lit_plain; }

  // One shape with the program in use (`program`), in one colour.
  void draw_lit(const ShaderProgram& program, const GpuMesh& mesh, const Eigen::Matrix4d& model,
                const Rgb& color) const {
    const Eigen::Matrix3d normal_matrix = model.block<3, 3>(0, 0).inverse().transpose();
    program.set("u_model", Eigen::Matrix4f(model.cast<float>()));
    program.set("u_normal_matrix", Eigen::Matrix3f(normal_matrix.cast<float>()));
    // The unit meshes have no colour array: the attribute's current value colours the shape.
    const Eigen::Vector3f c = to_float(color);
    glVertexAttrib3f(kColorAttribute, c.x(), c.y(), c.z());
    mesh.draw();
  }

  // Uniforms of this frame, in both lit programs; leaves lit_shadowed in use.
  void set_frame_uniforms(const Eigen::Matrix4f& view_projection, const OrbitCamera& camera) {
    for (const ShaderProgram* p : {&lit_plain, &lit_shadowed}) {
      p->use();
      p->set("u_view_projection", view_projection);
      p->set("u_eye", Eigen::Vector3f(camera.eye().cast<float>()));
      p->set("u_light_direction", Eigen::Vector3f(sun_direction().cast<float>()));
      p->set("u_alpha", 1.0f);
    }
    shadow_map.bind_texture(0);
    lit_shadowed.set_sampler("u_shadow_map", 0);
    lit_shadowed.set("u_shadow_catcher", 0.0f);
  }

  // The robot's depth as the sun sees it. Sets the shadowed lit shader's shadow uniforms and
  // this frame's footprint.
  void draw_shadow_casters(const Scene& scene) {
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
    // Slope-scaled bias against shadow acne. Front faces only (culling is on): every unit mesh
    // is closed (box, sphere, capped cylinder), so the surface nearest the sun is a front face
    // and the map holds the same depths as with both faces, for half the rasterising.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    const RobotModel& robot = *scene.robot;
    for (size_t i = 0; i < robot.links.size(); ++i) {
      for (const CollisionShape& s : drawn_shapes(robot.links[i])) {
        const Eigen::Matrix4d model = shape_model(s, scene.link_poses[i]);
        depth.set("u_model", Eigen::Matrix4f(model.cast<float>()));
        mesh_of(s).draw();
      }
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    lit_shadowed.use();
    lit_shadowed.set("u_shadow_matrix", Eigen::Matrix4f((clip_to_texture() * sun).cast<float>()));
    lit_shadowed.set("u_shadow_texel", 1.0f / static_cast<float>(shadow_map.size()));
    const double texel_m = 2 * radius / shadow_map.size();
    lit_shadowed.set("u_shadow_offset", static_cast<float>(kShadowOffsetTexels * texel_m));
    lit_shadowed.set("u_shadow_strength", kShadowStrength);
    footprint.emplace(sun, points, kFootprintMarginTexels * 2.0 / shadow_map.size());
  }

  Eigen::Isometry3d ground_pose(const Terrain& terrain, const OrbitCamera& camera) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = plane_rotation(terrain.plane_normal);
    pose.translation() = project_onto_plane(terrain.plane_normal, camera.target);
    return pose;
  }

  // Which tiles the shadow may reach (tile_shadowed), uploading the tiles if they changed.
  // The bars of obstacle=H@X are boxes on the ground like the tiles, drawn and shadowed alike.
  void classify_tiles(const Terrain& terrain) {
    if (terrain.obstacles.empty()) {
      tiles.set_tiles(terrain.tiles);
    } else {
      std::vector<TerrainBox> boxes = terrain.tiles;
      boxes.insert(boxes.end(), terrain.obstacles.begin(), terrain.obstacles.end());
      tiles.set_tiles(boxes);
    }
    tile_shadowed.resize(tiles.size());
    for (size_t i = 0; i < tiles.size(); ++i)
      tile_shadowed[i] = footprint && footprint->may_shadow(tiles.mesh().corners[i].data(), 8);
  }

  // The pixels of the ground where the shadow can be seen: the screen rectangle around the part
  // of the shadow's prism (shadow_footprint.h) between the lowest and the highest ground
  // receiver — the plane and the tiles the shadow may reach. The robot shadows itself anywhere
  // and is shaded with the lookups whole (draw_robot). Where the rectangle cannot be bounded —
  // the slab reaches behind the camera or past the far plane — every pixel counts.
  void find_shadow_region(const Scene& scene, const Eigen::Matrix4d& view_projection, int width,
                          int height) {
    shadow_rect.reset();
    if (!scene.terrain) return;
    const Eigen::Vector3d n = scene.terrain->plane_normal.normalized();
    double low = 0, high = 0;  // the plane, drawn or a shadow catcher
    for (size_t i = 0; i < tile_shadowed.size(); ++i)
      if (tile_shadowed[i])
        for (const Eigen::Vector3d& p : tiles.mesh().corners[i]) {
          low = std::min(low, n.dot(p));
          high = std::max(high, n.dot(p));
        }
    // A centimetre more each way for rounding.
    const auto slab = footprint->slab(n, low - 0.01, high + 0.01);
    if (!slab) return;
    shadow_rect = screen_rect({slab->begin(), slab->end()}, view_projection, width, height);
    if (shadow_rect) around_shadow = rects_around(*shadow_rect, width, height);
  }

  // draw(program) with the program in use: with the shadow lookups where the shadow can be
  // seen, without them elsewhere, split by scissor rectangles (each pixel is drawn once).
  template <class Draw>
  void draw_split(bool may_shadow, const Draw& draw) const {
    if (!footprint || !may_shadow) {
      lit_plain.use();
      draw(lit_plain);
      return;
    }
    lit_shadowed.use();
    if (!shadow_rect) {
      draw(lit_shadowed);
      return;
    }
    glEnable(GL_SCISSOR_TEST);
    if (!shadow_rect->empty()) {
      glScissor(shadow_rect->x, shadow_rect->y, shadow_rect->width, shadow_rect->height);
      draw(lit_shadowed);
    }
    lit_plain.use();
    for (const PixelRect& r : around_shadow) {
      glScissor(r.x, r.y, r.width, r.height);
      draw(lit_plain);
    }
    glDisable(GL_SCISSOR_TEST);
  }

  // Tiles nearest first, then the plane: on llvmpipe shading fragments is the cost of a
  // frame, and front to back the depth test rejects hidden ones before they are shaded.
  void draw_ground(const Scene& scene, const OrbitCamera& camera) {
    const Terrain& terrain = *scene.terrain;
    for (const TileBatch::Run& run : tiles.order(camera.eye(), tile_shadowed)) {
      draw_split(run.group, [&](const ShaderProgram& p) {
        p.set("u_model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));  // world coordinates
        p.set("u_normal_matrix", Eigen::Matrix3f(Eigen::Matrix3f::Identity()));
        tiles.draw(run);
      });
    }
    if (!scene.draw_ground_plane) return;
    // Pushed back in depth so the grid, lifted a millimetre, wins over it.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    const Eigen::Matrix4d plane =
        scaled(ground_pose(terrain, camera), Eigen::Vector3d(kGroundSize, kGroundSize, 1));
    draw_split(true, [&](const ShaderProgram& p) { draw_lit(p, quad, plane, kGroundColor); });
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // The robot shadows itself: with lookups whenever there is a shadow.
  void draw_robot(const Scene& scene) const {
    lit(footprint.has_value()).use();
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
      // The colours are per collision shape (FSR order): a visual takes its shape's where the
      // two match one to one (the built-in robot: the same boxes), else the link's first.
      const RobotLink& link = robot.links[i];
      const std::vector<CollisionShape>& shapes = drawn_shapes(link);
      const bool one_to_one = shapes.size() == link.shapes.size();
      for (size_t j = 0; j < shapes.size(); ++j) {
        const size_t c = k + (one_to_one ? j : 0);
        const Rgb color =
            !link.shapes.empty() && c < colors.size() ? colors[c] : Rgb{0.7, 0.7, 0.7};
        draw_lit(lit(footprint.has_value()), mesh_of(shapes[j]),
                 shape_model(shapes[j], scene.link_poses[i]), color);
      }
      k += link.shapes.size();
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
  }

  // Each force as an arrow ending at its point: a shaft and a head, lit like the robot.
  void draw_forces(const Scene& scene) const {
    constexpr double kShaftRadius = 0.006, kHeadRadius = 0.016, kHeadLength = 0.04;
    lit_plain.use();
    for (const ForceArrow& f : scene.forces) {
      const double newtons = f.force.norm();
      if (!(newtons > 0)) continue;
      const Eigen::Vector3d along = f.force / newtons;
      const Eigen::Vector3d tip = f.point - along * f.standoff;
      const double length = force_arrow_length(newtons);
      Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
      frame.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), along).toRotationMatrix();
      // The unit meshes are centred on their length: the shaft from the tail to the head's
      // base, the head's apex on the point.
      const double shaft = std::max(length - kHeadLength, 0.0);
      frame.translation() = tip - along * (kHeadLength + shaft / 2);
      draw_lit(lit_plain, cylinder, scaled(frame, {kShaftRadius, kShaftRadius, shaft}), f.color);
      frame.translation() = tip - along * (kHeadLength / 2);
      draw_lit(lit_plain, cone, scaled(frame, {kHeadRadius, kHeadRadius, kHeadLength}), f.color);
    }
  }

  // The robot's shapes in one posture, in one colour, with the program in use.
  void draw_shapes(const ShaderProgram& program, const RobotModel& robot,
                   const std::vector<Eigen::Isometry3d>& poses, const Rgb& color) const {
    for (size_t i = 0; i < robot.links.size(); ++i)
      for (const CollisionShape& s : drawn_shapes(robot.links[i]))
        draw_lit(program, mesh_of(s), shape_model(s, poses[i]), color);
  }

  // Onion-skin ghosts, each a translucent robot: first its depth alone, then its colour where
  // that depth won (GL_LEQUAL), so only its nearest surface is blended, once — not every box
  // behind it, which would make overlaps darker than the rest. Pushed back a few depth units:
  // where a ghost's link lies exactly where the robot's does, the robot is drawn by another
  // program whose depths may round the other way, and must win. Expects blending on.
  void draw_ghosts(const Scene& scene) const {
    const RobotModel& robot = *scene.robot;
    lit_plain.use();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 8.0f);
    for (const GhostPosture& g : scene.ghosts) {
      if (g.link_poses.size() != robot.links.size()) continue;
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
      draw_shapes(lit_plain, robot, g.link_poses, g.color);
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_FALSE);
      glDepthFunc(GL_LEQUAL);
      lit_plain.set("u_alpha", g.alpha);
      draw_shapes(lit_plain, robot, g.link_poses, g.color);
      lit_plain.set("u_alpha", 1.0f);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthFunc(GL_LESS);
  }

  // Only the shadow, on a ground plane that is not drawn (thumbnails on white or clear): where
  // it can be seen only, since elsewhere it would blend fully transparent black.
  void draw_shadow_catcher(const Scene& scene, const OrbitCamera& camera) const {
    if (shadow_rect) {
      if (shadow_rect->empty()) return;
      glEnable(GL_SCISSOR_TEST);
      glScissor(shadow_rect->x, shadow_rect->y, shadow_rect->width, shadow_rect->height);
    }
    lit_shadowed.use();
    lit_shadowed.set("u_shadow_catcher", kCatcherAlpha);
    draw_lit(
        lit_shadowed, quad,
        scaled(ground_pose(*scene.terrain, camera), Eigen::Vector3d(kGroundSize, kGroundSize, 1)),
        kGroundColor);
    lit_shadowed.set("u_shadow_catcher", 0.0f);
    glDisable(GL_SCISSOR_TEST);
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
  // Without multisampling, into the destination itself when it has a depth buffer; else into
  // the renderer's target, copied (resolved) over the destination at the end. (Asked before
  // the shadow pass binds the shadow map's framebuffer.)
  const bool direct = r.target.samples() == 0 && destination_has_depth(destination);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);

  const bool shadows = scene.robot && scene.draw_shadow;
  r.footprint.reset();
  if (shadows) r.draw_shadow_casters(scene);

  if (scene.terrain) r.classify_tiles(*scene.terrain);

  if (direct)
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(destination));
  else
    r.target.bind(width, height);
  glViewport(0, 0, width, height);
  glClearColor(scene.background[0], scene.background[1], scene.background[2], scene.background[3]);
  glClearDepth(1.0);
  // Only this frame's rectangle of the destination, as the copy would cover.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, width, height);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Eigen::Matrix4d view_projection_d = camera.view_projection(width, height);
  const Eigen::Matrix4f view_projection = view_projection_d.cast<float>();
  if (r.footprint) r.find_shadow_region(scene, view_projection_d, width, height);

  // Solid geometry.
  r.set_frame_uniforms(view_projection, camera);
  if (scene.robot) r.draw_robot(scene);  // in front of the ground: drawn first
  if (scene.terrain) r.draw_ground(scene, camera);
  if (!scene.forces.empty()) r.draw_forces(scene);

  // Translucent overlays: they test depth but do not write it. Alpha is blended so that a
  // transparent background stays transparent where nothing is drawn.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  if (scene.terrain && !scene.draw_ground_plane && shadows) r.draw_shadow_catcher(scene, camera);
  r.flat.use();
  r.flat.set("u_view_projection", view_projection);
  if (scene.terrain && scene.draw_ground_plane && scene.draw_grid) r.draw_grid(scene, camera);
  if (scene.robot && !scene.ghosts.empty()) r.draw_ghosts(scene);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  if (scene.com_trail.size() >= 2) r.draw_trail(scene, camera);

  if (!direct) r.target.resolve_into(static_cast<unsigned>(destination));
}

}  // namespace sg
