// Geometry the renderer builds each frame from the Terrain and the scene, as plain numbers (no
// GL): where the ground plane and its grid go, and the camera-facing ribbon the centre-of-mass
// trail is drawn as.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace sg {

// A frame on the plane through the origin with this normal: z along the normal, x the
// plane's direction of steepest ascent projected from world x (world x on flat ground).
Eigen::Matrix3d plane_rotation(const Eigen::Vector3d& plane_normal);

// The point of the plane (through the origin, with this normal) nearest to p.
Eigen::Vector3d project_onto_plane(const Eigen::Vector3d& plane_normal, const Eigen::Vector3d& p);

// Grid lines on the plane as pairs of end points, every `spacing` metres over +-half_extent
// around the plane point nearest to `around`, lifted by `lift` along the normal (above the
// plane's depth). Lines sit at multiples of spacing in the plane frame, so the grid stays put
// in the world as the centre moves. Lines with an index multiple of major_every go to `major`.
struct GridLines {
  std::vector<Eigen::Vector3d> minor, major;
};
GridLines make_grid_lines(const Eigen::Vector3d& plane_normal, const Eigen::Vector3d& around,
                          double spacing, double half_extent, int major_every = 5,
                          double lift = 0.001);

// A strip of triangles (two per point, as GL_TRIANGLE_STRIP) of the given width along the
// polyline, turned to face the eye. Fewer than two points: empty.
std::vector<Eigen::Vector3d> ribbon_strip(const std::vector<Eigen::Vector3d>& points,
                                          const Eigen::Vector3d& eye, double width);

}  // namespace sg
