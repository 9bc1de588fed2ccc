// The posture pictures of Fig. 3: the robot rendered offscreen (OpenGL through OSMesa,
// render/posture_image.h) in each node's encoder angles, all at one camera distance so they
// share a scale. Falls back to the cairo sketches of posture_sketch.h when the graph's joints
// are not this robot's, or when no offscreen context can be made (a warning on stderr).
#pragma once

#include <string>

#include "core/graph/motion_graph.h"
#include "core/robot/robot_model.h"
#include "render/posture_image.h"
#include "render/posture_provider.h"

namespace sg {

inline constexpr int kPostureThumbnailPixels = 200;  // square

// How every thumbnail is seen: from the side, at one camera distance that frames the crawling
// robot (35 cm long) with a margin, so thumbnails share a scale (a standing posture may be cut
// at the top). The desktop app's node tooltips draw with the same.
PostureImageOptions posture_thumbnail_options();

// Writes dir/posture_<id>.png (atomically, every call) and returns that path; dir must exist.
// The provider keeps one offscreen renderer for all the nodes it is asked for.
PostureProvider rendered_postures(const MotionGraph& graph, const RobotModel& robot,
                                  const std::string& dir);

}  // namespace sg
