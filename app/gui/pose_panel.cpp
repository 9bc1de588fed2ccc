// The pose panel: the selected key's time, interpolation and one slider per joint within the
// joint's limits (degrees). A slider being dragged previews in the viewport and becomes one
// undoable SetAngle when released. Also the key's pose clipboard, mirroring and the loop.
#include <algorithm>
#include <cmath>
#include <vector>

#include "app/gui/panels.h"
#include "keyframes/angle_units.h"

namespace sg {

namespace {

// Values the widgets edit across frames: what the user is dragging is not the motion yet.
struct PoseWidgets {
  std::vector<float> degrees;
  int active_joint = -1;
  float key_time = 0;
  bool key_time_active = false;
  float period = 1;
  bool period_active = false;
  int scrolled_to = -1;
};

PoseWidgets g_widgets;

double limit_degrees(double radians, double fallback) {
  return std::isfinite(radians) ? radians_to_degrees(radians) : fallback;
}

void key_header(GuiApp& app, std::size_t key) {
  Editor& ed = app.editor;
  const Motion& m = ed.motion();
  ImGui::Text("Key %zu of %zu", key, m.keys.size());
  ImGui::SameLine();
  if (!g_widgets.key_time_active) g_widgets.key_time = static_cast<float>(m.keys[key].time);
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("time (s)", &g_widgets.key_time, 0.002f, 0.0f, 1e4f, "%.3f");
  g_widgets.key_time_active = ImGui::IsItemActive();
  if (ImGui::IsItemDeactivatedAfterEdit())
    app.attempt("move key", [&] { ed.move_key(key, g_widgets.key_time); });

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
  const Motion& m = ed.motion();
  bool loop = m.loop;
  if (ImGui::Checkbox("Loop", &loop)) app.attempt("loop", [&] { ed.set_looping(loop); });
  if (m.loop) {
    ImGui::SameLine();
    if (!g_widgets.period_active) g_widgets.period = static_cast<float>(m.period);
    ImGui::SetNextItemWidth(90);
    ImGui::DragFloat("period (s)", &g_widgets.period, 0.005f, 0.01f, 1e4f, "%.3f");
    g_widgets.period_active = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit())
      app.attempt("period", [&] { ed.set_loop(true, g_widgets.period); });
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
    loop_controls(app);
    ImGui::Separator();
    const std::optional<std::size_t> key = ed.selected_key();
    if (key)
      key_header(app, *key);
    else
      ImGui::TextDisabled("q(t) at the playhead: select a key to edit it");
    ImGui::Separator();

    const std::vector<double> shown = key ? m.keys[*key].angles : ed.preview_pose();
    g_widgets.degrees.resize(m.joints.size());
    const std::vector<JointLimit>& limits = ed.limits();
    bool any_active = false;
    if (ImGui::BeginChild("##joints")) {
      ImGui::BeginDisabled(!key);
      for (std::size_t j = 0; j < m.joints.size(); ++j) {
        const int jj = static_cast<int>(j);
        if (jj != g_widgets.active_joint)
          g_widgets.degrees[j] = static_cast<float>(radians_to_degrees(shown[j]));
        const double lo = j < limits.size() ? limit_degrees(limits[j].lower, -180) : -180;
        const double hi = j < limits.size() ? limit_degrees(limits[j].upper, 180) : 180;
        ImGui::PushID(jj);
        const bool selected = jj == ed.selected_joint();
        if (selected) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.78f, 0.35f, 1));
        ImGui::SetNextItemWidth(-128);
        ImGui::SliderFloat("##angle", &g_widgets.degrees[j], static_cast<float>(lo),
                           static_cast<float>(hi), "%.1f deg", ImGuiSliderFlags_AlwaysClamp);
        if (ImGui::IsItemActive()) {
          any_active = true;
          g_widgets.active_joint = jj;
          ed.select_joint(jj);
          ed.set_dragged_angle(std::make_pair(j, degrees_to_radians(g_widgets.degrees[j])));
          app.viewport.source = ViewportSource::Editor;
        }
        if (ImGui::IsItemDeactivatedAfterEdit() && key)
          app.attempt("set angle",
                      [&] { ed.set_angle(*key, j, degrees_to_radians(g_widgets.degrees[j])); });
        ImGui::SameLine();
        ImGui::TextUnformatted(m.joints[j].c_str());
        if (selected) ImGui::PopStyleColor();
        // A joint selected elsewhere (dope sheet, script) is scrolled into view once.
        if (selected && g_widgets.scrolled_to != jj) {
          ImGui::SetScrollHereY(0.5f);
          g_widgets.scrolled_to = jj;
        }
        ImGui::PopID();
      }
      ImGui::EndDisabled();
    }
    ImGui::EndChild();
    if (!any_active) {
      g_widgets.active_joint = -1;
      ed.set_dragged_angle(std::nullopt);
    }
  }
  ImGui::End();
}

}  // namespace sg
