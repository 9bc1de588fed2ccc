#include "app/gui/viewport_scene.h"

#include "app/gui/viewport_posing.h"
#include "core/experiment/open_loop_run.h"
#include "render/posture_image.h"
#include "render/scene_colors.h"
#include "render/simulation_scene.h"

namespace sg {

namespace {

constexpr double kMaxFsrForce = 10;  // N drawn fully red, as `snapshot --color fsr`
// A push acts for 100 ms, six frames at 60 Hz: its arrow stays this long after it ended.
constexpr double kPushShownSeconds = 0.5;

// The link colours, with one link's shapes lit up: the link picked for posing.
std::vector<Rgb> highlighted_colors(const RobotModel& robot, int link) {
  const Rgb light{1.0, 0.93, 0.45};
  std::vector<Rgb> colors = link_colors(robot);
  std::size_t k = 0;
  for (std::size_t i = 0; i < robot.links.size(); ++i)
    for (std::size_t s = 0; s < robot.links[i].shapes.size(); ++s, ++k)
      if (static_cast<int>(i) == link && k < colors.size()) {
        Rgb& c = colors[k];
        c = {0.3 * c.r + 0.7 * light.r, 0.3 * c.g + 0.7 * light.g, 0.3 * c.b + 0.7 * light.b};
      }
  return colors;
}

}  // namespace

const char* viewport_source_name(ViewportSource source) {
  switch (source) {
    case ViewportSource::Editor:
      return "editor";
    case ViewportSource::Simulation:
      return "simulation";
    case ViewportSource::GraphNode:
      return "graph_node";
  }
  return "?";
}

Scene viewport_scene(const GuiApp& app, const Terrain& flat_ground) {
  Scene scene;
  const RobotModel& robot = *app.robot;
  scene.robot = &robot;
  scene.terrain = &flat_ground;
  const SimView& sim = app.experiment.view();
  ViewportSource source = app.viewport.source;
  if (source == ViewportSource::Simulation && sim.link_poses.size() != robot.links.size())
    source = ViewportSource::Editor;  // nothing simulated yet
  const DisplayedGraph shown = app.experiment.displayed_graph();
  const bool node_ok = shown.graph && app.graph_view.selected &&
                       *app.graph_view.selected < shown.graph->node_count();
  const GraphRouteState& route = app.graph_view.route;
  const bool route_on = route.played_s && route.route && route.graph;
  if (source == ViewportSource::GraphNode && !node_ok && !route_on) source = ViewportSource::Editor;

  switch (source) {
    case ViewportSource::Simulation:
      scene.link_poses = sim.link_poses;
      if (sim.terrain) scene.terrain = sim.terrain.get();
      scene.com_trail = sim.com_trail;
      if (app.viewport.fsr_colors && sim.fsr_forces.size() == robot.fsr_count())
        scene.shape_colors = fsr_force_colors(robot, sim.fsr_forces, kMaxFsrForce);
      if (sim.last_push_time >= 0 && sim.time - sim.last_push_time < kPushShownSeconds)
        scene.forces.push_back(push_arrow(robot, scene.link_poses, sim.last_push));
      break;
    case ViewportSource::GraphNode: {
      if (route_on) {  // a route being played: the postures along it, interpolated
        const RoutePoint p = route_point(*route.graph, *route.route, *route.played_s);
        scene.link_poses = grounded_posture(robot, route_angles(*route.graph, p),
                                            route.graph->metadata().start_rpy);
        break;
      }
      const Node& node = shown.graph->node(*app.graph_view.selected);
      scene.link_poses = grounded_posture(robot, node.angles, shown.graph->metadata().start_rpy);
      break;
    }
    case ViewportSource::Editor: {
      scene.link_poses = editor_link_poses(app);
      if (const int picked = highlighted_link(app); picked >= 0)
        scene.shape_colors = highlighted_colors(robot, picked);
      scene.ghosts = onion_ghosts(app);
      break;
    }
  }
  return scene;
}

}  // namespace sg
