// The dope sheet: one row per joint, one column per key, a time ruler to scrub the playhead. A
// key's diamond shows in the rows of the joints it sets (every row for a full key, some for a
// partial one); it is filled where that joint changes at the key, hollow where it holds.
// Click selects (Ctrl adds), dragging a key moves it in time, and dragging a selected key
// moves the whole selection (one undoable edit on release); dragging on empty rows
// box-selects, double-click inserts a key (Alt+double-click: a key for that row's joint only).
// The drag lives in GuiApp::dope_sheet (panel_state.h). The keys, the key area and the ruler
// are named as the script's mouse targets (name_keys).
#include <algorithm>
#include <cmath>
#include <utility>

#include "app/gui/panels.h"

namespace sg {

namespace {

constexpr float kNameWidth = 118;
constexpr float kRowHeight = 17;
constexpr float kRulerHeight = 22;
constexpr float kKeyHalf = 5;

using Drag = DopeSheetState::Drag;

struct TimeAxis {
  float x0, x1;
  double end;
  float x(double t) const { return x0 + static_cast<float>(t / end) * (x1 - x0); }
  double t(float x) const { return std::clamp((x - x0) / (x1 - x0) * end, 0.0, end); }
};

// What rows() draws into: the time axis, the top left of the first row, the number of rows.
struct Grid {
  TimeAxis axis;
  ImVec2 origin;
  std::size_t joints;
  float height() const { return kRowHeight * static_cast<float>(joints); }
  float row_y(std::size_t joint) const { return origin.y + kRowHeight * static_cast<float>(joint); }
};

// Whether the joint's angle at this key differs from the one at the previous key that sets the
// joint (in a loop, wrapping around); the first such key of a motion that does not loop does.
bool changes_at(const Motion& m, std::size_t key, std::size_t joint) {
  const std::size_t n = m.keys.size();
  for (std::size_t back = 1; back < n; ++back) {
    if (key < back && !m.loop) return true;
    const std::size_t previous = (key + n - back) % n;
    if (m.keys[previous].sets(joint))
      return m.keys[previous].angles[joint] != m.keys[key].angles[joint];
  }
  return true;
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
  name_widget(app, "ruler");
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

// --- drawing -------------------------------------------------------------------------------

// The joint names, one row each; a click selects the joint for the pose panel.
void draw_joint_names(Editor& ed, const Grid& g) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const Motion& m = ed.motion();
  for (std::size_t j = 0; j < g.joints; ++j) {
    const float y = g.row_y(j);
    const bool sel = static_cast<int>(j) == ed.selected_joint();
    if (j % 2 == 0 || sel)
      dl->AddRectFilled(ImVec2(g.origin.x, y), ImVec2(g.axis.x1, y + kRowHeight),
                        sel ? IM_COL32(70, 80, 110, 255) : IM_COL32(38, 38, 42, 255));
    ImGui::SetCursorScreenPos(ImVec2(g.origin.x + 2, y));
    ImGui::PushID(static_cast<int>(j));
    if (ImGui::Selectable(m.joints[j].c_str(), sel, 0, ImVec2(kNameWidth - 6, kRowHeight - 2)))
      ed.select_joint(static_cast<int>(j));
    ImGui::PopID();
  }
}

// A joint selected elsewhere (pose panel, script) is scrolled into view once.
void scroll_to_selected_joint(const Editor& ed, DopeSheetState& s) {
  if (ed.selected_joint() == s.scrolled_to) return;
  s.scrolled_to = ed.selected_joint();
  const float row_y = kRowHeight * static_cast<float>(s.scrolled_to);
  ImGui::SetScrollY(std::max(0.0f, row_y - ImGui::GetWindowHeight() / 2));
}

// Where the key being dragged is drawn and would land: snapped to 10 ms unless Shift is held.
double dragged_time(const DopeSheetState& s, const TimeAxis& axis) {
  const ImGuiIO& io = ImGui::GetIO();
  const double dt = (io.MousePos.x - s.start_x) / (axis.x1 - axis.x0) * axis.end;
  const double t = std::max(0.0, s.key_time + dt);
  return io.KeyShift ? t : std::round(t * 100) / 100;
}

// The loop end, the keys (the one being dragged where the mouse has it), the playhead and the
// box being dragged.
void draw_keys(const Editor& ed, const DopeSheetState& s, const Grid& g, bool held) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const Motion& m = ed.motion();
  const TimeAxis& axis = g.axis;
  const float top = g.origin.y, bottom = g.origin.y + g.height();
  if (m.loop)
    dl->AddLine(ImVec2(axis.x(m.period), top), ImVec2(axis.x(m.period), bottom),
                IM_COL32(120, 200, 120, 200), 2);
  for (std::size_t k = 0; k < m.keys.size(); ++k) {
    const bool primary = ed.selected_key() == k;
    const bool selected = ed.selected_keys().count(k) > 0;
    float x = axis.x(m.keys[k].time);
    if (held && s.drag == Drag::Key && (s.whole_selection ? selected : s.key == k))
      x = axis.x(m.keys[k].time + dragged_time(s, axis) - s.key_time);
    if (selected)
      dl->AddRectFilled(ImVec2(x - kKeyHalf - 1, top), ImVec2(x + kKeyHalf + 1, bottom),
                        IM_COL32(255, 200, 60, 40));
    const ImU32 colour = primary    ? IM_COL32(255, 170, 40, 255)
                         : selected ? IM_COL32(255, 220, 110, 255)
                                    : IM_COL32(200, 200, 210, 255);
    for (std::size_t j = 0; j < g.joints; ++j) {
      if (!m.keys[k].sets(j)) continue;  // a partial key leaves this joint to interpolation
      const ImVec2 c(x, g.row_y(j) + 0.5f * kRowHeight);
      diamond(dl, c, kKeyHalf, colour, changes_at(m, k, j));
    }
  }
  const float ph = axis.x(ed.playhead());
  dl->AddLine(ImVec2(ph, top - kRulerHeight), ImVec2(ph, bottom), IM_COL32(255, 80, 70, 255), 1.5f);
  if (held && s.drag == Drag::Box)
    dl->AddRect(ImVec2(s.start_x, s.start_y), ImGui::GetIO().MousePos,
                IM_COL32(255, 220, 110, 255));
}

// Where the script's mouse finds the keys: each key's diamond in each joint row on screen
// (key:K:JOINT) and the visible part of the key area (key_area).
void name_keys(GuiApp& app, const Grid& g) {
  const Motion& m = app.editor.motion();
  const ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 clip_min = dl->GetClipRectMin(), clip_max = dl->GetClipRectMax();
  const ImVec2 area_min = ImGui::GetItemRectMin(), area_max = ImGui::GetItemRectMax();
  name_widget(app, "key_area",
              ImVec2(std::max(area_min.x, clip_min.x), std::max(area_min.y, clip_min.y)),
              ImVec2(std::min(area_max.x, clip_max.x), std::min(area_max.y, clip_max.y)));
  for (std::size_t j = 0; j < g.joints; ++j) {
    const float y = g.row_y(j) + 0.5f * kRowHeight;
    if (y - kKeyHalf < clip_min.y || y + kKeyHalf > clip_max.y) continue;  // scrolled away
    for (std::size_t k = 0; k < m.keys.size(); ++k) {
      if (!m.keys[k].sets(j)) continue;  // no diamond there
      const float x = g.axis.x(m.keys[k].time);
      std::string name = "key:";
      name += std::to_string(k);
      name += ':';
      name += m.joints[j];
      name_widget(app, name, ImVec2(x - kKeyHalf, y - kKeyHalf),
                  ImVec2(x + kKeyHalf, y + kKeyHalf));
    }
  }
}

// --- hit testing ---------------------------------------------------------------------------

// The key whose column is under x, if any.
std::optional<std::size_t> key_under(const Motion& m, const TimeAxis& axis, float x) {
  for (std::size_t k = 0; k < m.keys.size(); ++k)
    if (std::abs(x - axis.x(m.keys[k].time)) <= kKeyHalf + 1) return k;
  return std::nullopt;
}

int row_under(const Grid& g, float y) {
  return static_cast<int>((y - g.origin.y) / kRowHeight);
}

// --- the mouse -----------------------------------------------------------------------------

// A press on the key area: on a key selects it (Ctrl adds) and starts moving it, elsewhere
// starts a box; a double click off the keys inserts one there.
void begin_drag(GuiApp& app, DopeSheetState& s, const Grid& g) {
  Editor& ed = app.editor;
  const Motion& m = ed.motion();
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    s.start_x = io.MousePos.x;
    s.start_y = io.MousePos.y;
    if (const auto k = key_under(m, g.axis, io.MousePos.x)) {
      // A press on a key of a selection of several keeps the selection, to drag it whole; a
      // click without a drag then selects that key alone (finish_drag).
      s.whole_selection =
          !io.KeyCtrl && ed.selected_keys().count(*k) > 0 && ed.selected_keys().size() > 1;
      if (!s.whole_selection) ed.select_key(*k, io.KeyCtrl);
      ed.select_joint(row_under(g, io.MousePos.y));
      s.drag = Drag::Key;
      s.key = *k;
      s.key_time = m.keys[*k].time;
    } else {
      s.drag = Drag::Box;
    }
    app.viewport.source = ViewportSource::Editor;
  }
  if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) &&
      !key_under(m, g.axis, io.MousePos.x)) {
    const double t = std::round(g.axis.t(io.MousePos.x) * 100) / 100;
    const int row = row_under(g, io.MousePos.y);
    if (io.KeyAlt && row >= 0 && row < static_cast<int>(g.joints)) {
      app.attempt("insert key", [&] {
        ed.set_playhead(t);
        ed.insert_joint_key_at_playhead(static_cast<std::size_t>(row));
      });
    } else {
      app.attempt("insert key", [&] { ed.insert_key(t); });
    }
  }
}

// The mouse went up: a moved key becomes one MoveKey; a box selects the keys it spans, and a
// click on empty rows (no box) clears the selection and moves the playhead there.
void finish_drag(GuiApp& app, DopeSheetState& s, const Grid& g) {
  Editor& ed = app.editor;
  const Motion& m = ed.motion();
  const ImGuiIO& io = ImGui::GetIO();
  const float moved = std::abs(io.MousePos.x - s.start_x);
  if (s.drag == Drag::Key && moved > 2) {
    const double t = dragged_time(s, g.axis);
    if (s.whole_selection)
      app.attempt("move keys", [&] { ed.move_selected_keys(t - s.key_time); });
    else
      app.attempt("move key", [&] { ed.move_key(s.key, t); });
  } else if (s.drag == Drag::Key && s.whole_selection) {
    ed.select_key(s.key);  // a click on a key of the selection, without a drag
  } else if (s.drag == Drag::Box) {
    if (moved > 3) {
      const double ta = g.axis.t(std::min(s.start_x, io.MousePos.x));
      const double tb = g.axis.t(std::max(s.start_x, io.MousePos.x));
      std::set<std::size_t> keys;
      for (std::size_t k = 0; k < m.keys.size(); ++k)
        if (m.keys[k].time >= ta && m.keys[k].time <= tb) keys.insert(k);
      ed.select_keys(std::move(keys));
    } else if (!io.KeyCtrl) {
      ed.clear_selection();
      ed.set_playhead(g.axis.t(io.MousePos.x));
      ed.select_joint(row_under(g, io.MousePos.y));
    }
  }
  s.drag = Drag::None;
}

// Scales the selected keys' timing about the first of them or the playhead: factor 2 plays
// the range half as fast, 0.5 twice as fast.
void draw_retime_popup(GuiApp& app, DopeSheetState& s) {
  if (s.retime_open) {
    ImGui::OpenPopup("Retime keys");
    s.retime_open = false;
  }
  if (!ImGui::BeginPopup("Retime keys")) return;
  Editor& ed = app.editor;
  ImGui::Text("Retime the %zu selected keys", ed.selected_keys().size());
  ImGui::SetNextItemWidth(120);
  ImGui::InputFloat("factor (2 = half as fast)", &s.retime_factor, 0.1f, 0.5f, "%.3f");
  int pivot = s.retime_about_playhead ? 1 : 0;
  ImGui::RadioButton("about the first selected key", &pivot, 0);
  ImGui::SameLine();
  ImGui::RadioButton("about the playhead", &pivot, 1);
  s.retime_about_playhead = pivot == 1;
  if (ImGui::Button("Apply")) {
    const double pivot_time = s.retime_about_playhead ? ed.playhead() : ed.selection_start();
    if (app.attempt("retime keys", [&] { ed.retime_selected(s.retime_factor, pivot_time); }))
      ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void rows(GuiApp& app, const Grid& g) {
  DopeSheetState& s = app.dope_sheet;
  draw_joint_names(app.editor, g);
  scroll_to_selected_joint(app.editor, s);
  // The key area: one invisible button for the whole grid, hit tests by hand. Its id is the
  // document's, so that a press held while another document opens is let go.
  ImGui::SetCursorScreenPos(ImVec2(g.axis.x0 - kKeyHalf, g.origin.y));
  ImGui::PushID(static_cast<int>(app.editor.document_id()));
  ImGui::InvisibleButton("##keys",
                         ImVec2(std::max(1.0f, g.axis.x1 - g.axis.x0 + 2 * kKeyHalf), g.height()));
  ImGui::PopID();
  name_keys(app, g);
  begin_drag(app, s, g);
  const bool held = ImGui::IsItemActive();
  if (!held && s.drag != Drag::None) finish_drag(app, s, g);
  draw_keys(app.editor, s, g, held);
}

}  // namespace

void draw_dope_sheet_panel(GuiApp& app) {
  if (begin_panel(app, Panel::DopeSheet)) {
    Editor& ed = app.editor;
    // A drag begun in another document ends with it: its key index is not this motion's.
    DopeSheetState& s = app.dope_sheet;
    if (s.document != ed.document_id()) {
      s.drag = Drag::None;
      s.document = ed.document_id();
    }
    if (ImGui::Button("Insert key")) app.insert_key_at_playhead();
    name_widget(app, "button:Insert key");
    ImGui::SameLine();
    ImGui::BeginDisabled(!ed.selected_key());
    if (ImGui::Button("Delete key")) app.attempt("delete key", [&] { ed.delete_selected(); });
    name_widget(app, "button:Delete key");
    ImGui::SameLine();
    if (ImGui::Button("Retime")) s.retime_open = true;
    name_widget(app, "button:Retime");
    ImGui::EndDisabled();
    draw_retime_popup(app, s);
    ImGui::SameLine();
    ImGui::Text("%zu keys, %s %.3f s | playhead %.3f s", ed.motion().keys.size(),
                ed.motion().loop ? "period" : "length", ed.motion().duration(), ed.playhead());

    // Two tabs over one area: the keys (this sheet) and the curve editor. A tab asked for
    // from outside (the script's `view curves`) is selected once.
    if (ImGui::BeginTabBar("##sheet_tabs")) {
      const bool asked = std::exchange(s.show_tab, false);
      const ImGuiTabItemFlags keys_flags = asked && !s.curves ? ImGuiTabItemFlags_SetSelected : 0;
      const ImGuiTabItemFlags curves_flags = asked && s.curves ? ImGuiTabItemFlags_SetSelected : 0;
      if (ImGui::BeginTabItem("Keys", nullptr, keys_flags)) {
        if (!asked) s.curves = false;
        const float width = ImGui::GetContentRegionAvail().x;
        const ImVec2 p0 = ImGui::GetCursorScreenPos();
        const TimeAxis axis{p0.x + kNameWidth + kKeyHalf + 2, p0.x + width - kKeyHalf - 14,
                            ed.timeline_end()};
        ruler(app, axis, p0, width);
        ImGui::SetCursorScreenPos(ImVec2(p0.x, p0.y + kRulerHeight + 2));
        if (ImGui::BeginChild("##rows", ImVec2(0, 0), false))
          rows(app, Grid{axis, ImGui::GetCursorScreenPos(), ed.motion().joints.size()});
        ImGui::EndChild();
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Curves", nullptr, curves_flags)) {
        if (!asked) s.curves = true;
        draw_curve_editor(app);
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();
}

}  // namespace sg
