// The dope sheet: one row per joint, one column per key (a key holds every joint's angle), a
// time ruler to scrub the playhead. A key's diamond is filled in a joint's row where that
// joint changes at the key, hollow where it holds. Click selects (Ctrl adds), dragging a key
// moves it in time (one undoable MoveKey on release), dragging on empty rows box-selects,
// double-click inserts a key.
#include <algorithm>
#include <cmath>

#include "app/gui/panels.h"

namespace sg {

namespace {

constexpr float kNameWidth = 118;
constexpr float kRowHeight = 17;
constexpr float kRulerHeight = 22;
constexpr float kKeyHalf = 5;

// Interaction that lasts over several frames.
struct DragState {
  enum class Kind { None, Key, Box, Scrub } kind = Kind::None;
  std::size_t key = 0;
  double key_time = 0;
  ImVec2 start;
};

DragState g_drag;
int g_scrolled_to = -1;  // the joint row last scrolled into view

struct TimeAxis {
  float x0, x1;
  double end;
  float x(double t) const { return x0 + static_cast<float>(t / end) * (x1 - x0); }
  double t(float x) const { return std::clamp((x - x0) / (x1 - x0) * end, 0.0, end); }
};

bool changes_at(const Motion& m, std::size_t key, std::size_t joint) {
  if (key == 0) {
    if (!m.loop || m.keys.size() < 2) return true;
    return m.keys.back().angles[joint] != m.keys[0].angles[joint];
  }
  return m.keys[key - 1].angles[joint] != m.keys[key].angles[joint];
}

void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 colour, bool filled) {
  const ImVec2 p[4] = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
  if (filled)
    dl->AddConvexPolyFilled(p, 4, colour);
  else
    dl->AddPolyline(p, 4, colour, ImDrawFlags_Closed, 1.5f);
}

// The ruler: ticks every 0.1 s, labels every 0.5 s (or coarser when crowded), the playhead.
void ruler(GuiApp& app, const TimeAxis& axis, ImVec2 p0, float width) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImGui::SetCursorScreenPos(ImVec2(p0.x + kNameWidth, p0.y));
  ImGui::InvisibleButton("##ruler", ImVec2(std::max(1.0f, width - kNameWidth), kRulerHeight));
  if (ImGui::IsItemActive()) {
    app.editor.set_playhead(axis.t(ImGui::GetIO().MousePos.x));
    app.viewport.source = ViewportSource::Editor;
  }
  dl->AddRectFilled(ImVec2(axis.x0, p0.y), ImVec2(axis.x1, p0.y + kRulerHeight),
                    IM_COL32(45, 45, 50, 255));
  const double px_per_s = (axis.x1 - axis.x0) / axis.end;
  const double label_step = px_per_s > 120 ? 0.5 : px_per_s > 40 ? 1.0 : 5.0;
  const double tick_step = label_step / 5;
  for (int i = 0; i * tick_step <= axis.end + 1e-9; ++i) {
    const double t = i * tick_step;
    const float x = axis.x(t);
    const bool major = std::fmod(t + 1e-9, label_step) < 2e-9 * (1 + t);
    dl->AddLine(ImVec2(x, p0.y + (major ? 8 : 15)), ImVec2(x, p0.y + kRulerHeight),
                IM_COL32(160, 160, 170, 255));
    if (major) {
      char s[16];
      std::snprintf(s, sizeof s, "%.1f", t);
      dl->AddText(ImVec2(x + 2, p0.y), IM_COL32(200, 200, 210, 255), s);
    }
  }
  const float ph = axis.x(app.editor.playhead());
  const float bottom = p0.y + kRulerHeight;
  dl->AddTriangleFilled(ImVec2(ph - 5, bottom - 8), ImVec2(ph + 5, bottom - 8), ImVec2(ph, bottom),
                        IM_COL32(255, 80, 70, 255));
}

void rows(GuiApp& app, const TimeAxis& axis, ImVec2 origin) {
  Editor& ed = app.editor;
  const Motion& m = ed.motion();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImGuiIO& io = ImGui::GetIO();
  const std::size_t joints = m.joints.size();
  const float height = kRowHeight * static_cast<float>(joints);
  const float width = axis.x1 - origin.x;

  // Names (click selects the joint for the pose panel).
  for (std::size_t j = 0; j < joints; ++j) {
    const float y = origin.y + kRowHeight * static_cast<float>(j);
    const bool sel = static_cast<int>(j) == ed.selected_joint();
    if (j % 2 == 0 || sel)
      dl->AddRectFilled(ImVec2(origin.x, y), ImVec2(axis.x1, y + kRowHeight),
                        sel ? IM_COL32(70, 80, 110, 255) : IM_COL32(38, 38, 42, 255));
    ImGui::SetCursorScreenPos(ImVec2(origin.x + 2, y));
    ImGui::PushID(static_cast<int>(j));
    if (ImGui::Selectable(m.joints[j].c_str(), sel, 0, ImVec2(kNameWidth - 6, kRowHeight - 2)))
      ed.select_joint(static_cast<int>(j));
    ImGui::PopID();
  }

  // A joint selected elsewhere (pose panel, script) is scrolled into view once.
  if (ed.selected_joint() != g_scrolled_to) {
    g_scrolled_to = ed.selected_joint();
    const float row_y = kRowHeight * static_cast<float>(g_scrolled_to);
    ImGui::SetScrollY(std::max(0.0f, row_y - ImGui::GetWindowHeight() / 2));
  }

  // The key area: one invisible button for the whole grid, hit tests by hand.
  ImGui::SetCursorScreenPos(ImVec2(axis.x0 - kKeyHalf, origin.y));
  ImGui::InvisibleButton("##keys",
                         ImVec2(std::max(1.0f, axis.x1 - axis.x0 + 2 * kKeyHalf), height));
  const bool hovered = ImGui::IsItemHovered();
  auto key_under = [&](ImVec2 p) -> std::optional<std::size_t> {
    for (std::size_t k = 0; k < m.keys.size(); ++k)
      if (std::abs(p.x - axis.x(m.keys[k].time)) <= kKeyHalf + 1) return k;
    return std::nullopt;
  };
  const int row_under = static_cast<int>((io.MousePos.y - origin.y) / kRowHeight);
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    if (const auto k = key_under(io.MousePos)) {
      ed.select_key(*k, io.KeyCtrl);
      ed.select_joint(row_under);
      g_drag = {DragState::Kind::Key, *k, m.keys[*k].time, io.MousePos};
    } else {
      g_drag = {DragState::Kind::Box, 0, 0, io.MousePos};
    }
    app.viewport.source = ViewportSource::Editor;
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && !key_under(io.MousePos))
    app.attempt("insert key",
                [&] { ed.insert_key(std::round(axis.t(io.MousePos.x) * 100) / 100); });

  const bool held = ImGui::IsItemActive();
  const double drag_dt = (io.MousePos.x - g_drag.start.x) / (axis.x1 - axis.x0) * axis.end;
  // Keys snap to 10 ms unless Shift is held.
  auto dragged_time = [&] {
    double t = std::max(0.0, g_drag.key_time + drag_dt);
    return io.KeyShift ? t : std::round(t * 100) / 100;
  };
  if (!held && g_drag.kind != DragState::Kind::None) {
    if (g_drag.kind == DragState::Kind::Key && std::abs(io.MousePos.x - g_drag.start.x) > 2) {
      const double t = dragged_time();
      app.attempt("move key", [&] { ed.move_key(g_drag.key, t); });
    } else if (g_drag.kind == DragState::Kind::Box) {
      const double ta = axis.t(std::min(g_drag.start.x, io.MousePos.x));
      const double tb = axis.t(std::max(g_drag.start.x, io.MousePos.x));
      if (std::abs(io.MousePos.x - g_drag.start.x) > 3) {
        std::set<std::size_t> keys;
        for (std::size_t k = 0; k < m.keys.size(); ++k)
          if (m.keys[k].time >= ta && m.keys[k].time <= tb) keys.insert(k);
        ed.select_keys(std::move(keys));
      } else if (!io.KeyCtrl) {
        ed.clear_selection();
        ed.set_playhead(axis.t(io.MousePos.x));
        ed.select_joint(row_under);
      }
    }
    g_drag.kind = DragState::Kind::None;
  }

  // Loop end and playhead.
  if (m.loop)
    dl->AddLine(ImVec2(axis.x(m.period), origin.y), ImVec2(axis.x(m.period), origin.y + height),
                IM_COL32(120, 200, 120, 200), 2);
  // Keys.
  for (std::size_t k = 0; k < m.keys.size(); ++k) {
    const bool primary = ed.selected_key() == k;
    const bool selected = ed.selected_keys().count(k) > 0;
    float x = axis.x(m.keys[k].time);
    if (held && g_drag.kind == DragState::Kind::Key && g_drag.key == k) x = axis.x(dragged_time());
    if (selected)
      dl->AddRectFilled(ImVec2(x - kKeyHalf - 1, origin.y),
                        ImVec2(x + kKeyHalf + 1, origin.y + height), IM_COL32(255, 200, 60, 40));
    const ImU32 colour = primary    ? IM_COL32(255, 170, 40, 255)
                         : selected ? IM_COL32(255, 220, 110, 255)
                                    : IM_COL32(200, 200, 210, 255);
    for (std::size_t j = 0; j < joints; ++j) {
      const ImVec2 c(x, origin.y + kRowHeight * (static_cast<float>(j) + 0.5f));
      diamond(dl, c, kKeyHalf, colour, changes_at(m, k, j));
    }
  }
  const float ph = axis.x(ed.playhead());
  dl->AddLine(ImVec2(ph, origin.y - kRulerHeight), ImVec2(ph, origin.y + height),
              IM_COL32(255, 80, 70, 255), 1.5f);
  // The box being dragged.
  if (held && g_drag.kind == DragState::Kind::Box)
    dl->AddRect(g_drag.start, io.MousePos, IM_COL32(255, 220, 110, 255));
  (void)width;
}

}  // namespace

void draw_dope_sheet_panel(GuiApp& app) {
  if (begin_panel(app, Panel::DopeSheet)) {
    Editor& ed = app.editor;
    if (ImGui::Button("Insert key"))
      app.attempt("insert key", [&] { ed.insert_key(ed.playhead()); });
    ImGui::SameLine();
    ImGui::BeginDisabled(!ed.selected_key());
    if (ImGui::Button("Delete key")) app.attempt("delete key", [&] { ed.delete_selected(); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Text("%zu keys, %s %.3f s | playhead %.3f s", ed.motion().keys.size(),
                ed.motion().loop ? "period" : "length", ed.motion().duration(), ed.playhead());

    const float width = ImGui::GetContentRegionAvail().x;
    const ImVec2 p0 = ImGui::GetCursorScreenPos();
    const TimeAxis axis{p0.x + kNameWidth + kKeyHalf + 2, p0.x + width - kKeyHalf - 14,
                        ed.timeline_end()};
    ruler(app, axis, p0, width);
    ImGui::SetCursorScreenPos(ImVec2(p0.x, p0.y + kRulerHeight + 2));
    if (ImGui::BeginChild("##rows", ImVec2(0, 0), false)) {
      const ImVec2 origin = ImGui::GetCursorScreenPos();
      rows(app, axis, origin);
    }
    ImGui::EndChild();
  }
  ImGui::End();
}

}  // namespace sg
