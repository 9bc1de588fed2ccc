// The app's windows, one function each (one file each), drawing GuiApp's state with Dear
// ImGui and calling its actions. Called from GuiApp::frame() in this order.
#pragma once

#include <imgui.h>

#include <string>

#include "app/gui/gui_app.h"

namespace sg {

// Begins a panel's window at its default place (panel_layout.h): on first use, or every
// frame while the layout is being reset. False when the window is hidden or collapsed; End()
// must be called either way, as with ImGui::Begin.
bool begin_panel(GuiApp& app, Panel panel, ImGuiWindowFlags flags = 0);

// The menu bar; returns its height.
float draw_menu_bar(GuiApp& app);
void draw_viewport_panel(GuiApp& app);
void draw_graph_panel(GuiApp& app);
void draw_dope_sheet_panel(GuiApp& app);
// The dope sheet's "Curves" tab (curve_editor_panel.cpp).
void draw_curve_editor(GuiApp& app);
void draw_pose_panel(GuiApp& app);
void draw_transport_panel(GuiApp& app);
void draw_experiment_panel(GuiApp& app);
void draw_node_panel(GuiApp& app);
void draw_help_window(GuiApp& app);
void draw_messages(GuiApp& app);

// Names a place the script's mouse can point at in this frame (FrameInfo::widgets,
// docs/gui_script.md): the last item drawn (a button, a slider), a rectangle drawn by hand (a
// key's diamond), or the visible inside of the current window. A widget that is not wholly
// visible, or whose window appears in this frame (ImGui may hide and move it then), is not
// named: the mouse could not be put on it as a whole.
void name_widget(GuiApp& app, const std::string& name);
void name_widget(GuiApp& app, const std::string& name, ImVec2 min, ImVec2 max);
void name_window(GuiApp& app, const std::string& name);
// The name of a panel's window as a target: viewport, graph, dope_sheet, experiment,
// transport, pose, node.
const char* panel_target_name(Panel panel);

// ImGui colour from an sg::Rgb.
ImU32 to_imgui(const Rgb& c, float alpha = 1.0f);

}  // namespace sg
