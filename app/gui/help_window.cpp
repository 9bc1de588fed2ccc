// The shortcuts, and how the mouse works in each panel.
#include "app/gui/panels.h"

namespace sg {

namespace {

struct Shortcut {
  const char* keys;
  const char* what;
};

const Shortcut kShortcuts[] = {
    {"Space", "play the motion in the simulation / pause / resume"},
    {"Ctrl+Z", "undo the last edit"},
    {"Ctrl+Y, Ctrl+Shift+Z", "redo"},
    {"Ctrl+S", "save the motion (atomically: temporary file, then rename)"},
    {"Ctrl+O", "open a motion or graph file (or drop one on the window)"},
    {"Delete", "delete the selected keys"},
    {"Insert", "insert a key at the playhead (10 ms later if a key is there)"},
    {"Left / Right", "select the previous / next key (moves the playhead)"},
    {"Home / End", "playhead to the start / end"},
    {"Ctrl+C / Ctrl+V", "copy the pose (and the selected keys) / paste the pose onto a key"},
    {"Ctrl+Shift+V", "paste the copied keys at the playhead, their spacing kept"},
    {"H", "this window"},
};

const Shortcut kMouse[] = {
    {"Viewport: click a link", "select its joint (again: the joint above a bracket)"},
    {"Viewport: drag a link", "turn its joint (editor pose; one undoable edit)"},
    {"Viewport: Shift + drag a link", "move it by IK over its limb"},
    {"Viewport: left drag elsewhere", "orbit the camera (Ctrl + drag: anywhere)"},
    {"Viewport: right drag", "pan (stops following the robot)"},
    {"Viewport: wheel", "zoom"},
    {"Dope sheet: click a key", "select it (Ctrl: add to the selection)"},
    {"Dope sheet: drag a key", "move it in time (a key of a selection: the whole selection)"},
    {"Dope sheet: drag on empty rows", "box-select keys"},
    {"Dope sheet: double-click", "insert a key there (Alt: a key for that row's joint only)"},
    {"Curves: drag a point", "change the key's angle and time (Shift: no snapping)"},
    {"Curves: right-click a segment", "choose its interpolation"},
    {"Dope sheet: ruler", "scrub the playhead"},
    {"Graph: click a node", "its time, edges, weights, dwell histogram; posture in viewport"},
    {"Graph: drag / wheel", "pan / zoom"},
};

void table(const char* id, const Shortcut* rows, std::size_t n) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  for (std::size_t i = 0; i < n; ++i) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(rows[i].keys);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(rows[i].what);
  }
  ImGui::EndTable();
}

}  // namespace

void draw_help_window(GuiApp& app) {
  ImGui::SetNextWindowSize(ImVec2(560, 0), ImGuiCond_FirstUseEver);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x / 2, io.DisplaySize.y / 2),
                          ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.5f));
  if (ImGui::Begin("Help", &app.show_help, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("Keyboard (when no text field has focus)");
    table("keys", kShortcuts, std::size(kShortcuts));
    ImGui::Spacing();
    ImGui::TextUnformatted("Mouse");
    table("mouse", kMouse, std::size(kMouse));
    ImGui::Spacing();
    ImGui::TextDisabled("Edits autosave every few seconds beside the file (.NAME.autosave.json);");
    ImGui::TextDisabled("opening a file with a newer autosave offers to recover it.");
  }
  ImGui::End();
}

}  // namespace sg
