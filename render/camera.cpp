#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace sg {

namespace {

constexpr double kDeg = M_PI / 180.0;

double clamped_pitch(double pitch_deg) {
  return std::clamp(pitch_deg, -89.0, 89.0) * kDeg;
}

}  // namespace

Eigen::Vector3d OrbitCamera::eye() const {
  const double pitch = clamped_pitch(pitch_deg), yaw = yaw_deg * kDeg;
  const Eigen::Vector3d direction(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                  std::sin(pitch));
  return target + distance * direction;
}

Eigen::Matrix4d OrbitCamera::view_matrix() const {
  return look_at(eye(), target, Eigen::Vector3d::UnitZ());
}

Eigen::Matrix4d look_at(const Eigen::Vector3d& e, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& roughly_up) {
  // Camera axes right, up and back (-forward) as rows.
  const Eigen::Vector3d forward = (target - e).normalized();
  const Eigen::Vector3d right = forward.cross(roughly_up).normalized();
  const Eigen::Vector3d up = right.cross(forward);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(e);
  view(1, 3) = -up.dot(e);
  view(2, 3) = forward.dot(e);
  return view;
}

Eigen::Matrix4d OrbitCamera::projection_matrix(double aspect) const {
  const double near = std::max(0.005, 0.02 * distance);
  const double far = 200.0 + 50.0 * distance;
  const double f = 1.0 / std::tan(0.5 * fov_y_deg * kDeg);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far + near) / (near - far);
  p(2, 3) = 2 * far * near / (near - far);
  p(3, 2) = -1;
  return p;
}

Eigen::Matrix4d OrbitCamera::view_projection(int width, int height) const {
  return projection_matrix(static_cast<double>(width) / std::max(1, height)) * view_matrix();
}

std::optional<CameraPreset> camera_preset_from_name(const std::string& name) {
  for (CameraPreset p :
       {CameraPreset::ThreeQuarter, CameraPreset::Side, CameraPreset::Front, CameraPreset::Top})
    if (camera_preset_name(p) == name) return p;
  return std::nullopt;
}

std::string camera_preset_name(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::ThreeQuarter:
      return "three_quarter";
    case CameraPreset::Side:
      return "side";
    case CameraPreset::Front:
      return "front";
    case CameraPreset::Top:
      return "top";
  }
  return "?";
}

std::vector<std::string> camera_preset_names() {
  return {"three_quarter", "side", "front", "top"};
}

OrbitCamera camera_from_preset(CameraPreset preset) {
  OrbitCamera c;
  switch (preset) {
    case CameraPreset::ThreeQuarter:
      c.yaw_deg = -50;
      c.pitch_deg = 22;
      break;
    case CameraPreset::Side:
      c.yaw_deg = -90;
      c.pitch_deg = 8;
      break;
    case CameraPreset::Front:
      c.yaw_deg = 0;
      c.pitch_deg = 8;
      break;
    case CameraPreset::Top:
      // 89, not 90, degrees keeps "up" defined; from the -y side +x (the crawl direction)
      // points right on screen, as in the side view.
      c.yaw_deg = -90;
      c.pitch_deg = 89;
      break;
  }
  return c;
}

void frame_points(OrbitCamera& camera, const Eigen::Vector3d& target,
                  const std::vector<Eigen::Vector3d>& points, int width, int height,
                  double margin) {
  camera.target = target;
  // Fit in the camera's own axes: for each point, the distance at which it sits on the edge
  // of the horizontal or the vertical field of view, whichever is tighter.
  camera.distance = 1.0;
  const Eigen::Matrix4d view = camera.view_matrix();
  const Eigen::Matrix3d rotation = view.block<3, 3>(0, 0);
  const double tan_y = std::tan(0.5 * camera.fov_y_deg * kDeg);
  const double tan_x = tan_y * width / std::max(1, height);
  double distance = 0.05;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d c = rotation * (p - target);  // x right, y up, z towards the camera
    distance = std::max(distance, c.z() + std::abs(c.x()) / tan_x);
    distance = std::max(distance, c.z() + std::abs(c.y()) / tan_y);
  }
  camera.distance = distance * (1 + margin);
}

std::optional<Eigen::Vector2d> project_to_pixel(const OrbitCamera& camera, int width, int height,
                                                const Eigen::Vector3d& world) {
  const Eigen::Vector4d clip = camera.view_projection(width, height) * world.homogeneous();
  if (clip.w() <= 1e-9) return std::nullopt;
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  return Eigen::Vector2d(0.5 * (x_ndc + 1) * width, 0.5 * (1 - y_ndc) * height);
}

Ray pixel_ray(const OrbitCamera& camera, int width, int height, const Eigen::Vector2d& pixel) {
  const Eigen::Matrix4d inverse = camera.view_projection(width, height).inverse();
  const double x_ndc = 2 * pixel.x() / std::max(1, width) - 1;
  const double y_ndc = 1 - 2 * pixel.y() / std::max(1, height);
  const Eigen::Vector4d far = inverse * Eigen::Vector4d(x_ndc, y_ndc, 1, 1);
  Ray ray;
  ray.origin = camera.eye();
  ray.direction = (far.head<3>() / far.w() - ray.origin).normalized();
  return ray;
}

}  // namespace sg
