// The main menu: files, edits, windows and help. Every entry names its shortcut.
#include "app/gui/panels.h"
#include "app/gui/viewport_posing.h"

namespace sg {

namespace {

void file_menu(GuiApp& app) {
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("New motion")) app.new_document();
  if (ImGui::MenuItem("Open...", "Ctrl+O")) app.ask_open();
  if (ImGui::BeginMenu("Open recent", !app.settings().recent_files.empty())) {
    for (const std::string& f : app.settings().recent_files)
      if (ImGui::MenuItem(f.c_str())) {
        const std::string path = f;  // open() reorders the list
        app.open_reporting(path);
        break;
      }
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save", "Ctrl+S")) app.save_or_ask();
  if (ImGui::MenuItem("Save as...")) app.ask_save_as();
  if (ImGui::MenuItem("Save graph as...", nullptr, false, app.experiment.graph() != nullptr))
    app.attempt("save graph", [&] { app.ask_save_graph(); });
  ImGui::Separator();
  if (ImGui::MenuItem("Quit")) app.request_quit();
  ImGui::EndMenu();
}

void edit_menu(GuiApp& app) {
  if (!ImGui::BeginMenu("Edit")) return;
  Editor& ed = app.editor;
  const EditHistory& h = ed.document().history();
  const std::string undo = "Undo " + h.undo_label(), redo = "Redo " + h.redo_label();
  if (ImGui::MenuItem(undo.c_str(), "Ctrl+Z", false, h.can_undo())) ed.undo();
  if (ImGui::MenuItem(redo.c_str(), "Ctrl+Y", false, h.can_redo())) ed.redo();
  ImGui::Separator();
  const bool key = ed.selected_key().has_value();
  if (ImGui::MenuItem("Insert key at playhead", "Insert")) app.insert_key_at_playhead();
  const int joint = ed.selected_joint();
  const std::string joint_key =
      joint >= 0 && joint < static_cast<int>(ed.motion().joints.size())
          ? "Insert key for " + ed.motion().joints[static_cast<std::size_t>(joint)] + " only"
          : std::string("Insert key for the selected joint only");
  if (ImGui::MenuItem(joint_key.c_str(), "Alt+double-click"))
    app.attempt("insert key",
                [&] { ed.insert_joint_key_at_playhead(static_cast<std::size_t>(joint)); });
  if (ImGui::MenuItem("Delete selected keys", "Delete", false, key))
    app.attempt("delete key", [&] { ed.delete_selected(); });
  if (ImGui::MenuItem("Copy pose and selected keys", "Ctrl+C"))
    app.attempt("copy pose", [&] { ed.copy_pose(); });
  if (ImGui::MenuItem("Paste pose", "Ctrl+V", false, key && ed.has_clipboard()))
    app.attempt("paste pose", [&] { ed.paste_pose(); });
  const std::string paste_keys =
      "Paste " + std::to_string(ed.copied_key_count()) + " keys at playhead";
  if (ImGui::MenuItem(paste_keys.c_str(), "Ctrl+Shift+V", false, ed.has_copied_keys()))
    app.attempt("paste keys", [&] { ed.paste_keys(); });
  if (ImGui::MenuItem("Retime selected keys...", nullptr, false, key))
    app.dope_sheet.retime_open = true;
  if (ImGui::MenuItem("Mirror key left/right", nullptr, false, key))
    app.attempt("mirror key", [&] { ed.mirror_key(); });
  if (ImGui::MenuItem("Mirror whole motion"))
    app.attempt("mirror motion", [&] { ed.mirror_motion(); });
  if (ImGui::MenuItem("Key from simulation", nullptr, false,
                      app.experiment.view().joint_angles.size() > 0))
    app.attempt("key from simulation", [&] { key_from_simulation(app); });
  ImGui::EndMenu();
}

void view_menu(GuiApp& app) {
  if (!ImGui::BeginMenu("View")) return;
  for (int i = 0; i < static_cast<int>(Panel::Count); ++i)
    ImGui::MenuItem(panel_title(static_cast<Panel>(i)), nullptr, &app.panels.shown[i]);
  ImGui::Separator();
  if (ImGui::MenuItem("Viewport and graph", nullptr, app.view_mode() == ViewMode::Both))
    app.set_view_mode(ViewMode::Both);
  if (ImGui::MenuItem("Large viewport", nullptr, app.view_mode() == ViewMode::Viewport))
    app.set_view_mode(ViewMode::Viewport);
  if (ImGui::MenuItem("Large graph", nullptr, app.view_mode() == ViewMode::Graph))
    app.set_view_mode(ViewMode::Graph);
  if (ImGui::MenuItem("Reset layout")) app.reset_layout();
  ImGui::EndMenu();
}

}  // namespace

float draw_menu_bar(GuiApp& app) {
  float height = 0;
  if (ImGui::BeginMainMenuBar()) {
    file_menu(app);
    edit_menu(app);
    view_menu(app);
    if (ImGui::BeginMenu("Help")) {
      ImGui::MenuItem("Shortcuts", "H", &app.show_help);
      ImGui::EndMenu();
    }
    // The newest note (what the last action did), then the document, at the right of the bar.
    const auto visible = app.messages.visible();
    for (auto it = visible.rbegin(); it != visible.rend(); ++it)
      if (!(*it)->error) {
        ImGui::SameLine(0, 24);
        ImGui::TextDisabled("%s", (*it)->text.c_str());
        break;
      }
    const std::string title = app.editor.document().title();
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(title.c_str()).x - 16);
    ImGui::TextUnformatted(title.c_str());
    height = ImGui::GetWindowSize().y;
    ImGui::EndMainMenuBar();
  }
  return height;
}

}  // namespace sg
