// Where Fig. 3 gets the picture of the robot in a node's posture: a callback returning the
// path of a PNG file for the node (an empty string: no picture for that node). The real
// thumbnails come from the OpenGL renderer (render/posture_image, being written in parallel)
// once it is integrated; until then posture_sketch.h provides stand-ins drawn with cairo.
#pragma once

#include <functional>
#include <string>

#include "core/graph/motion_graph.h"

namespace sg {

using PostureProvider = std::function<std::string(const Node&)>;

}  // namespace sg
