#include "app/gui/path_dialog.h"

#include <imgui.h>

#include <cstdio>

#include "app/gui/gui_app.h"

namespace sg {

void PathDialog::open(const std::string& path, std::uint64_t owner) {
  std::snprintf(buffer_.data(), buffer_.size(), "%s", path.c_str());
  owner_ = owner;
  opening_ = true;
}

std::optional<std::string> PathDialog::draw(GuiApp& app, std::uint64_t owner) {
  if (opening_) {
    ImGui::OpenPopup(title_);
    opening_ = false;
  }
  shown_ = false;
  ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title_, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return {};
  std::optional<std::string> chosen;
  if (owner != owner_) {
    ImGui::CloseCurrentPopup();  // what the path was for is gone
  } else {
    app.frame_info.modal = title_;
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::TextUnformatted(prompt_);
    ImGui::SetNextItemWidth(500);
    const bool enter = ImGui::InputText("##path", buffer_.data(), buffer_.size(),
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    bool close = false;
    if ((app.modal_button("OK", 120) || enter) && buffer_[0]) {
      chosen = std::string(buffer_.data());
      close = true;
    }
    ImGui::SameLine();
    if (app.modal_button("Cancel", 120) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      close = true;
    if (close)
      ImGui::CloseCurrentPopup();
    else
      shown_ = true;
  }
  ImGui::EndPopup();
  return chosen;
}

}  // namespace sg
