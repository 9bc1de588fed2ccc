// The pose panel: the selected key's time, interpolation and one slider per joint within the
// joint's limits (degrees). A slider being dragged previews in the viewport and becomes one
// undoable SetAngle when released. The box before a slider says whether the key sets that
// joint: cleared, the joint is interpolated across the key (a partial key), and dragging its
// slider sets it again. Also the key's pose clipboard, mirroring and the loop.
// What the widgets hold while dragged lives in GuiApp::pose_panel (panel_state.h).
#include <algorithm>
#include <cmath>
#include <vector>

#include "app/gui/panels.h"
#include "keyframes/angle_units.h"
#include "keyframes/motion_edit.h"

namespace sg {

namespace {

double limit_degrees(double radians, double fallback) {
  return std::isfinite(radians) ? radians_to_degrees(radians) : fallback;
}

void key_header(GuiApp& app, std::size_t key) {
  Editor& ed = app.editor;
  PosePanelState& w = app.pose_panel;
  const Motion& m = ed.motion();
  ImGui::Text("Key %zu of %zu", key, m.keys.size());
  ImGui::SameLine();
  if (!w.key_time_active) w.key_time = static_cast<float>(m.keys[key].time);
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("time (s)", &w.key_time, 0.002f, 0.0f, 1e4f, "%.3f");
  w.key_time_active = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit())
    app.attempt("move key", [&] { ed.move_key(key, w.key_time); });

  const char* names[] = {"step", "linear", "cubic"};
  int interp = static_cast<int>(m.keys[key].interp);
  ImGui::SetNextItemWidth(90);
  if (ImGui::Combo("segment", &interp, names, 3))
    app.attempt("interpolation",
                [&] { ed.set_interpolation(key, static_cast<Interpolation>(interp)); });
  ImGui::SameLine();
  if (ImGui::SmallButton("Copy")) app.attempt("copy pose", [&] { ed.copy_pose(); });
  ImGui::SameLine();
  ImGui::BeginDisabled(!ed.has_clipboard());
  if (ImGui::SmallButton("Paste")) app.attempt("paste pose", [&] { ed.paste_pose(); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::SmallButton("Mirror")) app.attempt("mirror key", [&] { ed.mirror_key(); });
}

void loop_controls(GuiApp& app) {
  Editor& ed = app.editor;
  PosePanelState& w = app.pose_panel;
  const Motion& m = ed.motion();
  bool loop = m.loop;
  if (ImGui::Checkbox("Loop", &loop)) app.attempt("loop", [&] { ed.set_looping(loop); });
  if (m.loop) {
    ImGui::SameLine();
    if (!w.period_active) w.period = static_cast<float>(m.period);
    ImGui::SetNextItemWidth(90);
    ImGui::DragFloat("period (s)", &w.period, 0.005f, 0.01f, 1e4f, "%.3f");
    w.period_active = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit())
      app.attempt("period", [&] { ed.set_loop(true, w.period); });
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("Mirror motion"))
    app.attempt("mirror motion", [&] { ed.mirror_motion(); });
}

}  // namespace

void draw_pose_panel(GuiApp& app) {
  if (begin_panel(app, Panel::Pose)) {
    Editor& ed = app.editor;
    const Motion& m = ed.motion();
    PosePanelState& w = app.pose_panel;
    // What is being dragged belongs to the document it began in: another one opened (or
    // dropped) meanwhile starts over, and the widgets' ids are the document's, so ImGui lets go
    // of a slider held across the change instead of applying its value to the new motion.
    const int document = static_cast<int>(ed.document_id());
    if (w.document != ed.document_id()) {
      const int scrolled_to = w.scrolled_to;
      w = PosePanelState{};
      w.scrolled_to = scrolled_to;
      w.document = ed.document_id();
      ed.set_dragged_angle(std::nullopt);
    }
    ImGui::PushID(document);
    loop_controls(app);
    ImGui::Separator();
    const std::optional<std::size_t> key = ed.selected_key();
    if (key)
      key_header(app, *key);
    else
      ImGui::TextDisabled("q(t) at the playhead: select a key to edit it");
    ImGui::PopID();
    ImGui::Separator();

    // A partial key shows the angles its unset joints have there, from their own keys; the
    // angles being dragged in the viewport show as they are now.
    std::vector<double> shown = !key                     ? ed.preview_pose()
                                : m.keys[*key].is_full() ? m.keys[*key].angles
                                                         : copy_pose(m, *key);
    if (w.active_joint < 0)
      for (const auto& [joint, radians] : ed.dragged_angles())
        if (joint < shown.size()) shown[joint] = radians;
    w.degrees.resize(m.joints.size());
    const std::vector<JointLimit>& limits = ed.limits();
    bool any_active = false;
    if (ImGui::BeginChild("##joints")) {
      ImGui::PushID(document);
      ImGui::BeginDisabled(!key);
      for (std::size_t j = 0; j < m.joints.size(); ++j) {
        const int jj = static_cast<int>(j);
        if (jj != w.active_joint) w.degrees[j] = static_cast<float>(radians_to_degrees(shown[j]));
        const double lo = j < limits.size() ? limit_degrees(limits[j].lower, -180) : -180;
        const double hi = j < limits.size() ? limit_degrees(limits[j].upper, 180) : 180;
        ImGui::PushID(jj);
        const bool selected = jj == ed.selected_joint();
        const bool keyed = !key || m.keys[*key].sets(j);
        if (key) {
          bool box = keyed;
          if (ImGui::Checkbox("##keyed", &box))
            app.attempt("key joint", [&] { ed.set_joint_keyed(*key, j, box); });
          if (ImGui::IsItemHovered())
            ImGui::SetTooltip(keyed ? "the key sets %s: clear to interpolate it across the key"
                                    : "the key leaves %s to interpolation: tick to key it here",
                              m.joints[j].c_str());
          ImGui::SameLine();
        }
        if (selected) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.78f, 0.35f, 1));
        if (!keyed && !selected)
          ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.55f, 0.55f, 0.6f, 1));
        ImGui::SetNextItemWidth(-128);
        ImGui::SliderFloat("##angle", &w.degrees[j], static_cast<float>(lo), static_cast<float>(hi),
                           "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
        name_widget(app, std::string("slider:").append(m.joints[j]));
        if (ImGui::IsItemActive()) {
          any_active = true;
          w.active_joint = jj;
          ed.select_joint(jj);
          ed.set_dragged_angle(std::make_pair(j, degrees_to_radians(w.degrees[j])));
          app.viewport.source = ViewportSource::Editor;
        }
        if (ImGui::IsItemDeactivatedAfterEdit() && key)
          app.attempt("set angle",
                      [&] { ed.set_angle(*key, j, degrees_to_radians(w.degrees[j])); });
        ImGui::SameLine();
        ImGui::TextUnformatted(m.joints[j].c_str());
        if (selected || !keyed) ImGui::PopStyleColor();
        // A joint selected elsewhere (dope sheet, script) is scrolled into view once.
        if (selected && w.scrolled_to != jj) {
          ImGui::SetScrollHereY(0.5f);
          w.scrolled_to = jj;
        }
        ImGui::PopID();
      }
      ImGui::EndDisabled();
      ImGui::PopID();
    }
    ImGui::EndChild();
    // A slider let go: its preview ends (a limb being dragged in the viewport keeps its own).
    if (!any_active && w.active_joint >= 0) {
      w.active_joint = -1;
      ed.set_dragged_angle(std::nullopt);
    }
  }
  ImGui::End();
}

}  // namespace sg
