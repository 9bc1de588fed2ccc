// The orbit camera of the 3D views: it looks at a target from a direction given by yaw (about
// the world's vertical z axis, 0 = looking from +x) and pitch (elevation above the horizontal),
// at a distance, with a vertical field of view. Plain math, no GL: the matrices are the ones
// the renderer uploads, so tests can project a world point to the pixel it lands on.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace sg {

struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double yaw_deg = -45;   // where the camera stands: 0 = on +x, -90 = on -y (the robot's right)
  double pitch_deg = 25;  // elevation, clamped to (-89, 89) so "up" stays defined
  double distance = 1.0;  // m
  double fov_y_deg = 35;  // vertical field of view

  Eigen::Vector3d eye() const;
  Eigen::Matrix4d view_matrix() const;
  // near/far follow the distance, so close-ups and the whole rough field both keep depth
  // precision.
  Eigen::Matrix4d projection_matrix(double aspect) const;
  Eigen::Matrix4d view_projection(int width, int height) const;
};

// World-to-camera matrix of a camera at eye looking at target, `up` roughly up on screen.
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up);

// Named views. The robot crawls along +x: `front` looks at it from ahead, `side` from its
// right (-y), `three_quarter` from ahead and to the right, a little above, `top` from above.
enum class CameraPreset { ThreeQuarter, Side, Front, Top };

std::optional<CameraPreset> camera_preset_from_name(const std::string& name);
std::string camera_preset_name(CameraPreset preset);
std::vector<std::string> camera_preset_names();
OrbitCamera camera_from_preset(CameraPreset preset);

// Points the camera at `target` and moves it back just far enough that every point is in view
// of a width x height image (margin: extra fraction of the distance). Keeps the direction.
void frame_points(OrbitCamera& camera, const Eigen::Vector3d& target,
                  const std::vector<Eigen::Vector3d>& points, int width, int height,
                  double margin = 0.12);

// Where a world point lands in a width x height image: x right, y down, pixel centres at .5.
// Points behind the camera give nullopt.
std::optional<Eigen::Vector2d> project_to_pixel(const OrbitCamera& camera, int width, int height,
                                                const Eigen::Vector3d& world);

// A half-line in the world: origin + t * direction, t >= 0, direction of unit length.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d at(double t) const { return origin + t * direction; }
};

// The inverse of project_to_pixel: the ray from the eye through a pixel position (x right, y
// down, in the width x height image), what a mouse click in the picture points at.
Ray pixel_ray(const OrbitCamera& camera, int width, int height, const Eigen::Vector2d& pixel);

}  // namespace sg
