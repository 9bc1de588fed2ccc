#include "render/posture_thumbnails.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "render/png_io.h"
#include "render/posture_image.h"
#include "render/posture_sketch.h"

namespace sg {

PostureImageOptions posture_thumbnail_options() {
  PostureImageOptions options;
  options.camera = CameraPreset::Side;
  options.fixed_distance = 0.75;
  return options;
}

PostureProvider rendered_postures(const MotionGraph& graph, const RobotModel& robot,
                                  const std::string& dir) {
  if (graph.metadata().joint_names != robot.joint_names())
    return posture_sketches(graph, robot, dir);
  std::shared_ptr<PostureRenderer> renderer;
  try {
    renderer = std::make_shared<PostureRenderer>();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: no offscreen OpenGL context (%s); Fig. 3 uses sketches\n",
                 e.what());
    return posture_sketches(graph, robot, dir);
  }
  const PostureImageOptions options = posture_thumbnail_options();
  const Eigen::Vector3d rpy = graph.metadata().start_rpy;
  auto model = std::make_shared<const RobotModel>(robot);
  return [renderer, model, options, rpy, dir](const Node& node) {
    const Image image = renderer->render(*model, node.angles, rpy, kPostureThumbnailPixels,
                                         kPostureThumbnailPixels, options);
    const std::string path =
        (std::filesystem::path(dir) / ("posture_" + std::to_string(node.id) + ".png")).string();
    write_png(image, path, 6);
    return path;
  };
}

}  // namespace sg
