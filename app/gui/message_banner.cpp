// Messages over the top of the window: errors in red until dismissed, notes for a few seconds.
#include "app/gui/panels.h"

namespace sg {

ImU32 to_imgui(const Rgb& c, float alpha) {
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b), alpha));
}

void draw_messages(GuiApp& app) {
  // Notes go in the menu bar (GuiApp draws the newest there); errors here, over the panels,
  // until dismissed.
  std::deque<const Message*> visible;
  for (const Message* m : app.messages.visible())
    if (m->error) visible.push_back(m);
  if (visible.empty()) return;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x / 2, 28), ImGuiCond_Always, ImVec2(0.5f, 0));
  ImGui::SetNextWindowBgAlpha(0.92f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
  if (ImGui::Begin("##messages", nullptr, flags)) {
    // The last few only: a long log belongs nowhere on screen.
    const std::size_t first = visible.size() > 4 ? visible.size() - 4 : 0;
    for (std::size_t i = first; i < visible.size(); ++i) {
      const Message& m = *visible[i];
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1), "%s", m.text.c_str());
    }
    if (ImGui::SmallButton("Dismiss")) app.messages.dismiss_all();
  }
  ImGui::End();
}

}  // namespace sg
