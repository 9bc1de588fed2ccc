// The posture thumbnails of the graph view's tooltips: a node's posture rendered as the
// figures' thumbnails are (render/posture_thumbnails.h: from the side, at one scale) into a
// small texture of its own, kept per node. A frame asks for the hovered node's picture; the
// pictures asked for are rendered after ImGui::Render, with the app's context current and its
// renderer, one a frame (a 128 px picture, about a millisecond on llvmpipe), so no frame waits
// long. The least recently shown pictures go beyond `capacity`.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/graph/motion_graph.h"
#include "core/robot/robot_model.h"

namespace sg {

class OffscreenTexture;
class RobotRenderer;
struct Terrain;

inline constexpr int kNodeThumbnailPixels = 128;

class NodeThumbnails {
 public:
  explicit NodeThumbnails(std::size_t capacity = 256);
  ~NodeThumbnails();  // GL objects: the app's context must be current
  NodeThumbnails(const NodeThumbnails&) = delete;
  NodeThumbnails& operator=(const NodeThumbnails&) = delete;

  // The texture showing this node's posture (rows bottom-up), or 0 when there is none yet: it
  // is then rendered by the next render_pending(). A node is told by its id and its angles
  // (another graph's node of the same id has other angles).
  std::uintptr_t find(const Node& node, const Eigen::Vector3d& start_rpy);
  // Renders the picture asked for first since the last call, if any; true when it drew.
  bool render_pending(RobotRenderer& renderer, const RobotModel& robot, const Terrain& ground);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    NodeId id = 0;
    Eigen::VectorXd angles;
    std::unique_ptr<OffscreenTexture> texture;
    std::uint64_t used = 0;
  };
  struct Request {
    NodeId id = 0;
    Eigen::VectorXd angles;
    Eigen::Vector3d start_rpy;
  };
  std::size_t capacity_;
  std::vector<Entry> entries_;
  std::optional<Request> pending_;
  std::uint64_t clock_ = 0;
};

}  // namespace sg
