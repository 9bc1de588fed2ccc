// The curve editor (Blender's Graph Editor, Choregraphe's curves), the dope sheet's second tab:
// the selected joint's angle curve over time with its keys, and the curves of the joints
// pinned in the list on the left. Each key that sets a joint is a point on its curve; dragging
// a point moves its angle and its time (snapped to 10 ms unless Shift is held, the angle
// clamped to the joint's limits) and becomes one undoable edit on release. The selected
// joint's limits are drawn as bands: the range within them lighter, beyond them shaded red.
// Each segment of the selected joint's curve is labelled with its interpolation, which a
// right-click there changes. A click elsewhere moves the playhead.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/curve_axes.h"
#include "app/gui/panels.h"
#include "keyframes/angle_units.h"

namespace sg {

namespace {

constexpr float kListWidth = 118;
constexpr float kPointRadius = 4;
constexpr float kPickRadius = 7;

// A colour per joint, far apart for neighbouring indices (golden-ratio hue steps).
ImU32 joint_colour(std::size_t joint, float alpha = 1) {
  const float hue = std::fmod(0.07f + 0.618034f * static_cast<float>(joint), 1.0f);
  float r, g, b;
  ImGui::ColorConvertHSVtoRGB(hue, 0.65f, 0.95f, r, g, b);
  return ImGui::ColorConvertFloat4ToU32(ImVec4(r, g, b, alpha));
}

std::vector<std::size_t> shown_joints(const Editor& ed, const CurveEditorState& s) {
  std::vector<std::size_t> joints;
  const int selected = ed.selected_joint();
  for (std::size_t j = 0; j < ed.motion().joints.size(); ++j) {
    if (static_cast<int>(j) == selected || (j < s.pinned.size() && s.pinned[j]))
      joints.push_back(j);
  }
  return joints;
}

// The motion as the point being dragged would leave it, for drawing its curve meanwhile.
struct DraggedPoint {
  std::size_t key, joint;
  double time, degrees;
};

DraggedPoint dragged_point(const CurveEditorState& s, const CurveAxes& axes, const Editor& ed) {
  const ImGuiIO& io = ImGui::GetIO();
  // A drag up or down keeps the key's time as it is; one across snaps it to 10 ms (not with
  // Shift), as the dope sheet's does.
  const float dx = io.MousePos.x - s.start_x;
  double t = s.key_time;
  if (std::abs(dx) >= 3) {
    t = std::max(0.0, s.key_time + dx / (axes.right - axes.left) * axes.end);
    if (!io.KeyShift) t = std::round(t * 100) / 100;
  }
  double degrees = s.key_degrees -
                   (io.MousePos.y - s.start_y) / (axes.bottom - axes.top) * (axes.high - axes.low);
  const std::vector<JointLimit>& limits = ed.limits();
  if (s.joint < limits.size()) {
    degrees = std::clamp(degrees, std::max(-1e6, radians_to_degrees(limits[s.joint].lower)),
                         std::min(1e6, radians_to_degrees(limits[s.joint].upper)));
  }
  return {s.key, s.joint, t, degrees};
}

// The joint list: click a name to pin or unpin its curve; the selected joint always shows.
void joint_list(GuiApp& app, CurveEditorState& s, float height) {
  Editor& ed = app.editor;
  const Motion& m = ed.motion();
  s.pinned.resize(m.joints.size(), false);
  if (!ImGui::BeginChild("##curve_joints", ImVec2(kListWidth, height), false)) {
    ImGui::EndChild();
    return;
  }
  for (std::size_t j = 0; j < m.joints.size(); ++j) {
    const bool selected = static_cast<int>(j) == ed.selected_joint();
    const bool shown = selected || s.pinned[j];
    ImGui::PushID(static_cast<int>(j));
    ImGui::PushStyleColor(ImGuiCol_Text, shown ? ImGui::ColorConvertU32ToFloat4(joint_colour(j))
                                               : ImVec4(0.6f, 0.6f, 0.65f, 1));
    if (ImGui::Selectable(m.joints[j].c_str(), selected)) {
      if (ImGui::GetIO().KeyCtrl || selected)
        s.pinned[j] = !s.pinned[j];
      else
        ed.select_joint(static_cast<int>(j));
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("click: show this joint's curve; Ctrl+click: pin it beside the others");
    ImGui::PopStyleColor();
    ImGui::PopID();
  }
  ImGui::EndChild();
}

void draw_grid(ImDrawList* dl, const CurveAxes& axes) {
  const double span = axes.high - axes.low;
  const double step = span > 240 ? 45 : span > 90 ? 30 : span > 40 ? 10 : 5;
  for (double d = std::ceil(axes.low / step) * step; d <= axes.high; d += step) {
    const float y = axes.y(d);
    dl->AddLine(ImVec2(axes.left, y), ImVec2(axes.right, y),
                d == 0 ? IM_COL32(120, 120, 130, 255) : IM_COL32(60, 60, 66, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%.0f", d);
    dl->AddText(ImVec2(axes.left + 2, y - 14), IM_COL32(150, 150, 160, 255), label);
  }
  const double t_step = axes.end > 4 ? 1.0 : 0.5;
  for (double t = 0; t <= axes.end + 1e-9; t += t_step) {
    const float x = axes.x(t);
    dl->AddLine(ImVec2(x, axes.top), ImVec2(x, axes.bottom), IM_COL32(55, 55, 60, 255));
    char label[16];
    std::snprintf(label, sizeof label, "%.1f s", t);
    dl->AddText(ImVec2(x + 2, axes.bottom - 14), IM_COL32(150, 150, 160, 255), label);
  }
}

// The selected joint's limits: within them a lighter band, beyond them shaded red.
void draw_limit_bands(ImDrawList* dl, const CurveAxes& axes, const JointLimit& joint) {
  const double lower = radians_to_degrees(joint.lower), upper = radians_to_degrees(joint.upper);
  const float y_upper = std::isfinite(upper) ? std::max(axes.top, axes.y(upper)) : axes.top;
  const float y_lower = std::isfinite(lower) ? std::min(axes.bottom, axes.y(lower)) : axes.bottom;
  dl->AddRectFilled(ImVec2(axes.left, y_upper), ImVec2(axes.right, y_lower),
                    IM_COL32(60, 70, 90, 110));
  if (y_upper > axes.top)
    dl->AddRectFilled(ImVec2(axes.left, axes.top), ImVec2(axes.right, y_upper),
                      IM_COL32(150, 50, 50, 90));
  if (y_lower < axes.bottom)
    dl->AddRectFilled(ImVec2(axes.left, y_lower), ImVec2(axes.right, axes.bottom),
                      IM_COL32(150, 50, 50, 90));
}

// One curve per shown joint, sampled every two pixels; the dragged point's joint from the
// motion as the drag would leave it.
void draw_curves(ImDrawList* dl, const CurveAxes& axes, const Motion& motion, const Motion& dragged,
                 const std::vector<std::size_t>& joints, std::optional<std::size_t> dragged_joint) {
  const int columns = std::max(2, static_cast<int>((axes.right - axes.left) / 2));
  std::vector<Eigen::VectorXd> q, q_dragged;
  for (int i = 0; i <= columns; ++i) {
    const double t = axes.end * i / columns;
    q.push_back(motion.sample(t));
    if (dragged_joint) q_dragged.push_back(dragged.sample(t));
  }
  for (std::size_t j : joints) {
    const auto& samples = dragged_joint == j ? q_dragged : q;
    std::vector<ImVec2> points;
    for (int i = 0; i <= columns; ++i) {
      const double t = axes.end * i / columns;
      points.emplace_back(axes.x(t),
                          axes.y(radians_to_degrees(
                              samples[static_cast<std::size_t>(i)][static_cast<Eigen::Index>(j)])));
    }
    dl->AddPolyline(points.data(), static_cast<int>(points.size()), joint_colour(j), 0, 2.0f);
  }
}

// The keys' points on the curves of the joints they set.
void draw_points(ImDrawList* dl, const CurveAxes& axes, const Editor& ed,
                 const std::vector<std::size_t>& joints, const std::optional<DraggedPoint>& drag) {
  const Motion& m = ed.motion();
  for (std::size_t j : joints) {
    for (std::size_t k = 0; k < m.keys.size(); ++k) {
      if (!m.keys[k].sets(j)) continue;
      double t = m.keys[k].time, degrees = radians_to_degrees(m.keys[k].angles[j]);
      if (drag && drag->key == k && drag->joint == j) {
        t = drag->time;
        degrees = drag->degrees;
      }
      const ImVec2 c(axes.x(t), axes.y(degrees));
      const bool selected = ed.selected_key() == k && ed.selected_joint() == static_cast<int>(j);
      dl->AddCircleFilled(c, selected ? kPointRadius + 2 : kPointRadius,
                          selected ? IM_COL32(255, 170, 40, 255) : joint_colour(j));
      dl->AddCircle(c, selected ? kPointRadius + 2 : kPointRadius, IM_COL32(20, 20, 24, 255));
    }
  }
}

// The keys that set the joint, in time order; segment i runs from the i-th to the next.
std::vector<std::size_t> setting_keys(const Motion& m, std::size_t joint) {
  std::vector<std::size_t> keys;
  for (std::size_t k = 0; k < m.keys.size(); ++k)
    if (m.keys[k].sets(joint)) keys.push_back(k);
  return keys;
}

// The selected joint's segments: each labelled with its interpolation at its middle.
void draw_segment_labels(ImDrawList* dl, const CurveAxes& axes, const Motion& m,
                         std::size_t joint) {
  const std::vector<std::size_t> keys = setting_keys(m, joint);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double t0 = m.keys[keys[i]].time;
    const double t1 = i + 1 < keys.size() ? m.keys[keys[i + 1]].time
                                          : (m.loop ? m.keys[keys[0]].time + m.period : t0);
    if (!(t1 > t0)) continue;
    // The full name where the segment is wide enough, else its initial (s, l, c).
    const std::string_view full = interpolation_name(m.keys[keys[i]].interp);
    const float width = axes.x(std::min(t1, axes.end)) - axes.x(t0);
    const std::string_view name =
        ImGui::CalcTextSize(full.data(), full.data() + full.size()).x + 6 < width
            ? full
            : full.substr(0, 1);
    const float x = axes.x(std::min(0.5 * (t0 + t1), axes.end)) -
                    0.5f * ImGui::CalcTextSize(name.data(), name.data() + name.size()).x;
    dl->AddText(ImVec2(x, axes.top + 2), IM_COL32(210, 210, 150, 255), name.data(),
                name.data() + name.size());
    if (i + 1 < keys.size() || m.loop) {  // a tick between segments
      const float xb = axes.x(std::min(t1, axes.end));
      dl->AddLine(ImVec2(xb, axes.top), ImVec2(xb, axes.top + 14), IM_COL32(120, 120, 90, 255));
    }
  }
}

// Where the script's mouse finds the points: curve_point:K:JOINT.
void name_points(GuiApp& app, const CurveAxes& axes, const Motion& m,
                 const std::vector<std::size_t>& joints) {
  for (std::size_t j : joints) {
    for (std::size_t k = 0; k < m.keys.size(); ++k) {
      if (!m.keys[k].sets(j)) continue;
      const ImVec2 c(axes.x(m.keys[k].time), axes.y(radians_to_degrees(m.keys[k].angles[j])));
      std::string name = "curve_point:";
      name += std::to_string(k);
      name += ':';
      name += m.joints[j];
      name_widget(app, name, ImVec2(c.x - kPointRadius, c.y - kPointRadius),
                  ImVec2(c.x + kPointRadius, c.y + kPointRadius));
    }
  }
}

// The key point under the mouse: the nearest within kPickRadius pixels.
std::optional<std::pair<std::size_t, std::size_t>> point_under(
    const CurveAxes& axes, const Motion& m, const std::vector<std::size_t>& joints, ImVec2 mouse) {
  std::optional<std::pair<std::size_t, std::size_t>> best;
  float best_d2 = kPickRadius * kPickRadius;
  for (std::size_t j : joints) {
    for (std::size_t k = 0; k < m.keys.size(); ++k) {
      if (!m.keys[k].sets(j)) continue;
      const float dx = axes.x(m.keys[k].time) - mouse.x;
      const float dy = axes.y(radians_to_degrees(m.keys[k].angles[j])) - mouse.y;
      if (dx * dx + dy * dy <= best_d2) {
        best_d2 = dx * dx + dy * dy;
        best = std::make_pair(k, j);
      }
    }
  }
  return best;
}

// The key that starts the selected joint's segment at time t (the last one at or before t
// that sets it; in a loop before the first, the last).
std::optional<std::size_t> segment_at(const Motion& m, std::size_t joint, double t) {
  const std::vector<std::size_t> keys = setting_keys(m, joint);
  if (keys.empty()) return std::nullopt;
  std::optional<std::size_t> found;
  for (std::size_t k : keys)
    if (m.keys[k].time <= t) found = k;
  if (!found) return m.loop ? keys.back() : keys.front();
  return found;
}

void segment_menu(GuiApp& app, CurveEditorState& s) {
  if (!ImGui::BeginPopup("##segment")) return;
  Editor& ed = app.editor;
  if (s.segment_key < ed.motion().keys.size()) {
    ImGui::Text("Segment from key %zu", s.segment_key);
    const Interpolation now = ed.motion().keys[s.segment_key].interp;
    for (Interpolation kind : {Interpolation::Step, Interpolation::Linear, Interpolation::Cubic}) {
      const std::string label(interpolation_name(kind));
      if (ImGui::MenuItem(label.c_str(), nullptr, now == kind))
        app.attempt("interpolation", [&] { ed.set_interpolation(s.segment_key, kind); });
    }
  }
  ImGui::EndPopup();
}

void curve_canvas(GuiApp& app, CurveEditorState& s, ImVec2 origin, ImVec2 size) {
  Editor& ed = app.editor;
  const Motion& m = ed.motion();
  const std::vector<std::size_t> joints = shown_joints(ed, s);
  ImGui::SetCursorScreenPos(origin);
  ImGui::PushID(static_cast<int>(ed.document_id()));
  ImGui::InvisibleButton("##curves", ImVec2(std::max(1.0f, size.x), std::max(1.0f, size.y)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  ImGui::PopID();
  const bool held = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  const auto [low, high] = curve_value_range(m, ed.limits(), joints);
  const CurveAxes axes{origin.x + 6,
                       origin.x + size.x - 6,
                       origin.y + 4,
                       origin.y + size.y - 4,
                       ed.timeline_end(),
                       high,
                       low};
  // The range comes from the motion as it is, not as the drag would leave it: it stays put
  // while a point is dragged, so the point follows the mouse.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                    IM_COL32(30, 30, 34, 255));
  const int selected = ed.selected_joint();
  if (selected >= 0 && static_cast<std::size_t>(selected) < ed.limits().size())
    draw_limit_bands(dl, axes, ed.limits()[static_cast<std::size_t>(selected)]);
  draw_grid(dl, axes);

  name_widget(app, "curves");
  name_points(app, axes, m, joints);
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    if (const auto hit = point_under(axes, m, joints, io.MousePos)) {
      s.dragging = true;
      s.key = hit->first;
      s.joint = hit->second;
      s.start_x = io.MousePos.x;
      s.start_y = io.MousePos.y;
      s.key_time = m.keys[s.key].time;
      s.key_degrees = radians_to_degrees(m.keys[s.key].angles[s.joint]);
      ed.select_key(s.key);
      ed.select_joint(static_cast<int>(s.joint));
    } else {
      ed.set_playhead(std::clamp(axes.t(io.MousePos.x), 0.0, axes.end));
    }
    app.viewport.source = ViewportSource::Editor;
  }
  if (ImGui::IsItemClicked(ImGuiMouseButton_Right) && selected >= 0) {
    if (const auto k = segment_at(m, static_cast<std::size_t>(selected), axes.t(io.MousePos.x))) {
      s.segment_key = *k;
      ImGui::OpenPopup("##segment");
    }
  }
  segment_menu(app, s);

  std::optional<DraggedPoint> drag;
  Motion preview;
  if (s.dragging && s.key < m.keys.size() && s.joint < m.joints.size()) {
    drag = dragged_point(s, axes, ed);
    preview = m;
    preview.keys[s.key].angles[s.joint] = degrees_to_radians(drag->degrees);
    preview.keys[s.key].time = drag->time;
    std::stable_sort(preview.keys.begin(), preview.keys.end(),
                     [](const Key& a, const Key& b) { return a.time < b.time; });
  }
  const bool preview_valid = [&] {
    for (std::size_t i = 1; i < preview.keys.size(); ++i)
      if (!(preview.keys[i].time > preview.keys[i - 1].time)) return false;
    return drag.has_value() && (!m.loop || drag->time < m.period);
  }();
  draw_curves(dl, axes, m, preview_valid ? preview : m, joints,
              preview_valid ? std::optional<std::size_t>(s.joint) : std::nullopt);
  if (selected >= 0) draw_segment_labels(dl, axes, m, static_cast<std::size_t>(selected));
  draw_points(dl, axes, ed, joints, drag);
  const float ph = axes.x(ed.playhead());
  dl->AddLine(ImVec2(ph, axes.top), ImVec2(ph, axes.bottom), IM_COL32(255, 80, 70, 255), 1.5f);
  if (m.loop)
    dl->AddLine(ImVec2(axes.x(m.period), axes.top), ImVec2(axes.x(m.period), axes.bottom),
                IM_COL32(120, 200, 120, 200), 2);

  if (s.dragging && !held) {
    s.dragging = false;
    const float moved = std::abs(io.MousePos.x - s.start_x) + std::abs(io.MousePos.y - s.start_y);
    if (drag && moved > 2) {
      app.attempt("move key point", [&] {
        ed.set_key_point(drag->key, drag->joint, drag->time, degrees_to_radians(drag->degrees));
      });
    }
  }
}

}  // namespace

void draw_curve_editor(GuiApp& app) {
  CurveEditorState& s = app.curve_editor;
  if (s.document != app.editor.document_id()) {
    s.dragging = false;
    s.document = app.editor.document_id();
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  joint_list(app, s, avail.y);
  curve_canvas(app, s, ImVec2(origin.x + kListWidth + 4, origin.y),
               ImVec2(avail.x - kListWidth - 4, avail.y));
}

}  // namespace sg
