#include "app/gui/node_thumbnails.h"

#include <algorithm>

#include "app/gui/offscreen_texture.h"
#include "core/sim/terrain.h"
#include "render/posture_image.h"
#include "render/posture_thumbnails.h"
#include "render/robot_renderer.h"

namespace sg {

NodeThumbnails::NodeThumbnails(std::size_t capacity)
    : capacity_(std::max<std::size_t>(1, capacity)) {}

NodeThumbnails::~NodeThumbnails() = default;

std::uintptr_t NodeThumbnails::find(const Node& node, const Eigen::Vector3d& start_rpy) {
  for (Entry& e : entries_)
    if (e.id == node.id && e.angles.size() == node.angles.size() && e.angles == node.angles) {
      e.used = ++clock_;
      return e.texture->texture();
    }
  if (!pending_) pending_ = Request{node.id, node.angles, start_rpy};
  return 0;
}

bool NodeThumbnails::render_pending(RobotRenderer& renderer, const RobotModel& robot,
                                    const Terrain& ground) {
  if (!pending_) return false;
  const Request r = std::move(*pending_);
  pending_.reset();
  if (r.angles.size() != static_cast<Eigen::Index>(robot.joints.size())) return false;
  if (entries_.size() >= capacity_) {
    const auto oldest =
        std::min_element(entries_.begin(), entries_.end(),
                         [](const Entry& a, const Entry& b) { return a.used < b.used; });
    entries_.erase(oldest);
  }
  Entry e{r.id, r.angles, std::make_unique<OffscreenTexture>(), ++clock_};
  const PostureImageOptions options = posture_thumbnail_options();
  const Scene scene = posture_scene(robot, r.angles, r.start_rpy, &ground, options);
  const int px = kNodeThumbnailPixels;
  e.texture->bind(px, px);
  renderer.draw(scene, posture_camera(robot, scene, px, px, options), px, px);
  OffscreenTexture::unbind();
  entries_.push_back(std::move(e));
  return true;
}

}  // namespace sg
