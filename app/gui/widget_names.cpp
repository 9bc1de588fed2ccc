// The places the panels name for the script's mouse (panels.h, FrameInfo::widgets).
#include "app/gui/panels.h"

namespace sg {

namespace {

bool inside(ImVec2 min, ImVec2 max, ImVec2 clip_min, ImVec2 clip_max) {
  return min.x >= clip_min.x && min.y >= clip_min.y && max.x <= clip_max.x && max.y <= clip_max.y;
}

}  // namespace

void name_widget(GuiApp& app, const std::string& name) {
  name_widget(app, name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

void name_widget(GuiApp& app, const std::string& name, ImVec2 min, ImVec2 max) {
  if (ImGui::IsWindowAppearing()) return;
  const ImDrawList* dl = ImGui::GetWindowDrawList();
  if (!inside(min, max, dl->GetClipRectMin(), dl->GetClipRectMax())) return;
  app.frame_info.widgets[name] = {min.x, min.y, max.x - min.x, max.y - min.y};
}

void name_window(GuiApp& app, const std::string& name) {
  const ImDrawList* dl = ImGui::GetWindowDrawList();
  name_widget(app, name, dl->GetClipRectMin(), dl->GetClipRectMax());
}

const char* panel_target_name(Panel panel) {
  switch (panel) {
    case Panel::Viewport:
      return "viewport";
    case Panel::Graph:
      return "graph";
    case Panel::DopeSheet:
      return "dope_sheet";
    case Panel::Experiment:
      return "experiment";
    case Panel::Transport:
      return "transport";
    case Panel::Pose:
      return "pose";
    case Panel::Node:
      return "node";
    case Panel::Count:
      break;
  }
  return "?";
}

}  // namespace sg
