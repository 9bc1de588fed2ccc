// The 3D viewport: the robot (editor pose, simulation or a graph node's posture) drawn by
// RobotRenderer into a texture after ImGui::Render (GuiApp::render_offscreen), shown here with
// the orbit camera on the mouse, and posing on the editor's posture (viewport_posing.h): a left
// drag on a link turns its joint (Shift: moves the limb by IK), elsewhere (or with Ctrl) it
// orbits.
#include <algorithm>
#include <cmath>

#include "app/gui/panels.h"
#include "app/gui/viewport_posing.h"
#include "render/camera.h"

namespace sg {

namespace {

void toolbar(GuiApp& app) {
  ViewportState& v = app.viewport;
  int source = static_cast<int>(v.source);
  ImGui::RadioButton("Editor", &source, static_cast<int>(ViewportSource::Editor));
  ImGui::SameLine();
  ImGui::RadioButton("Sim", &source, static_cast<int>(ViewportSource::Simulation));
  ImGui::SameLine();
  ImGui::RadioButton("Node", &source, static_cast<int>(ViewportSource::GraphNode));
  if (source != static_cast<int>(v.source)) {
    v.source = static_cast<ViewportSource>(source);
    v.reframe = true;
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(118);
  if (ImGui::BeginCombo("##camera", v.preset.c_str())) {
    for (const std::string& name : camera_preset_names())
      if (ImGui::Selectable(name.c_str(), name == v.preset)) {
        v.preset = name;
        v.reframe = true;
      }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button("Frame")) {
    v.reframe = true;
    v.follow = true;
  }
  name_widget(app, "button:Frame");
  ImGui::SameLine();
  ImGui::Checkbox("Follow", &v.follow);
  name_widget(app, "checkbox:Follow");
  ImGui::SameLine();
  if (v.source == ViewportSource::Editor) {
    ImGui::Checkbox("Onion", &v.onion_skin);
    name_widget(app, "checkbox:Onion");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the keys before (blue) and after (orange) the playhead, as ghosts");
    return;
  }
  ImGui::Checkbox("FSR", &v.fsr_colors);
  name_widget(app, "checkbox:FSR");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("colour each shape by its touch sensor's force");
  if (v.source == ViewportSource::Simulation) {
    ImGui::SameLine();
    ImGui::BeginDisabled(app.experiment.view().joint_angles.size() == 0);
    if (ImGui::Button("Key")) app.attempt("key from simulation", [&] { key_from_simulation(app); });
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip(
          "the simulated posture as the key at the playhead (Edit > Key from simulation)");
  }
}

// Posing with the left button on the editor's posture: a press on a link starts a drag of it
// (Ctrl: the camera's instead); the drag goes on until the button is let go, wherever the
// mouse is. Returns whether a pose drag has the mouse (the camera then keeps still).
bool pose_input(GuiApp& app, const ImVec2& origin) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 scale = io.DisplayFramebufferScale;
  const Eigen::Vector2d pixel((io.MousePos.x - origin.x) * scale.x,
                              (io.MousePos.y - origin.y) * scale.y);
  if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.KeyCtrl &&
      viewport_press(app, pixel, io.KeyShift))
    app.viewport.pose_drag->by_mouse = true;
  if (!app.viewport.pose_drag) return false;
  if (!app.viewport.pose_drag->by_mouse) return true;
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left))
    viewport_drag(app, pixel);
  else
    viewport_release(app);
  return true;
}

// Orbit (left drag), pan (right or middle drag), zoom (wheel) over the picture.
void camera_input(ViewportState& v) {
  const ImGuiIO& io = ImGui::GetIO();
  OrbitCamera& c = v.camera;
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0)) {
    c.yaw_deg -= io.MouseDelta.x * 0.4;
    c.pitch_deg = std::clamp(c.pitch_deg + io.MouseDelta.y * 0.4, -85.0, 85.0);
  }
  const bool panning =
      ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0) ||
                                ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0));
  if (panning && v.height > 0) {
    // Move the target in the camera's plane, one pixel of drag per pixel of picture.
    const Eigen::Matrix4d view = c.view_matrix();
    const Eigen::Vector3d right = view.block<1, 3>(0, 0).transpose();
    const Eigen::Vector3d up = view.block<1, 3>(1, 0).transpose();
    const double metres_per_px =
        2 * c.distance * std::tan(c.fov_y_deg * M_PI / 360) / static_cast<double>(v.height);
    c.target += (-io.MouseDelta.x * right + io.MouseDelta.y * up) * metres_per_px;
    v.follow = false;
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0)
    c.distance = std::clamp(c.distance * std::pow(0.88, io.MouseWheel), 0.1, 50.0);
}

}  // namespace

void draw_viewport_panel(GuiApp& app) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(4, 4));
  const bool open = begin_panel(app, Panel::Viewport);
  ImGui::PopStyleVar();
  if (open) {
    toolbar(app);
    const ImVec2 size = ImGui::GetContentRegionAvail();
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    app.viewport.width = std::max(0, static_cast<int>(size.x * scale.x));
    app.viewport.height = std::max(0, static_cast<int>(size.y * scale.y));
    if (size.x >= 2 && size.y >= 2) {
      const ImVec2 p0 = ImGui::GetCursorScreenPos();
      ImGui::InvisibleButton("##view", size,
                             ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                                 ImGuiButtonFlags_MouseButtonMiddle);
      name_widget(app, "viewport");
      if (!pose_input(app, p0)) camera_input(app.viewport);
      const ImVec2 p1(p0.x + size.x, p0.y + size.y);
      ImDrawList* dl = ImGui::GetWindowDrawList();
      // The texture is drawn after ImGui::Render, before the draw lists: this frame's picture.
      // GL rows go bottom-up, hence the flipped v.
      if (const std::uintptr_t tex = app.viewport_texture())
        dl->AddImage(reinterpret_cast<ImTextureID>(tex), p0, p1, ImVec2(0, 1), ImVec2(1, 0));
      else
        dl->AddRectFilled(p0, p1, IM_COL32(214, 224, 237, 255));
      app.frame_info.viewport = {p0.x, p0.y, size.x, size.y};
      // What is shown, in the corner.
      const SimView& sim = app.experiment.view();
      char label[160];
      switch (app.viewport.source) {
        case ViewportSource::Editor:
          std::snprintf(label, sizeof label, "editor pose at t = %.3f s", app.editor.playhead());
          break;
        case ViewportSource::Simulation:
          std::snprintf(label, sizeof label, "simulation t = %.2f / %.2f s%s", sim.time,
                        sim.duration, sim.paused ? " (paused)" : "");
          break;
        case ViewportSource::GraphNode:
          if (const GraphRouteState& r = app.graph_view.route; r.played_s && r.route && r.graph) {
            const RoutePoint p = route_point(*r.graph, *r.route, *r.played_s);
            std::snprintf(label, sizeof label,
                          "route from node %zu: node %zu -> %zu, %.2f / %.2f s",
                          r.route->nodes.front(), p.tail, p.head, *r.played_s,
                          route_seconds(*r.graph, *r.route));
          } else if (app.graph_view.selected)
            std::snprintf(label, sizeof label, "posture of graph node %zu",
                          *app.graph_view.selected);
          else
            std::snprintf(label, sizeof label, "no graph node selected");
          break;
      }
      dl->AddText(ImVec2(p0.x + 6, p0.y + 4), IM_COL32(20, 20, 30, 255), label);
    }
  }
  ImGui::End();
}

}  // namespace sg
