#include "app/gui/path_dialog.h"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "app/gui/gui_app.h"
#include "app/gui/panels.h"

namespace sg {

namespace {

namespace fs = std::filesystem;

// The folder to show for a path: the path if it is a folder, its parent if that exists, else
// the working folder.
fs::path folder_for(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return fs::current_path(ec);
  const fs::path p = fs::absolute(path, ec);
  if (fs::is_directory(p, ec)) return p;
  if (fs::is_directory(p.parent_path(), ec)) return p.parent_path();
  return fs::current_path(ec);
}

std::string size_text(std::uintmax_t bytes) {
  char buf[32];
  if (bytes < 1024)
    std::snprintf(buf, sizeof buf, "%ju B", bytes);
  else if (bytes < 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.1f KiB", static_cast<double>(bytes) / 1024);
  else
    std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024));
  return buf;
}

}  // namespace

void PathDialog::open(const std::string& path, std::uint64_t owner) {
  set_field(path);
  replacement_.reset();  // the field is not focused yet: the buffer is its text
  owner_ = owner;
  opening_ = true;
  browser_ = std::make_unique<FileBrowser>(folder_for(path), kind_);
}

void PathDialog::set_field(const std::string& text) {
  std::snprintf(buffer_.data(), buffer_.size(), "%s", text.c_str());
  replacement_ = text;
}

std::optional<std::string> PathDialog::decide() {
  if (!buffer_[0]) {
    // An empty field: the selected entry, a folder gone into or a file chosen.
    const auto s = browser_->selected();
    if (!s) return std::nullopt;
    const auto chosen = browser_->activate(*s);
    return chosen ? std::optional<std::string>(chosen->string()) : std::nullopt;
  }
  const auto chosen = browser_->go_to(buffer_.data());
  if (!chosen) {
    set_field("");  // went into the folder typed
    return std::nullopt;
  }
  return chosen->string();
}

std::optional<std::string> PathDialog::draw_browser(GuiApp& app) {
  FileBrowser& b = *browser_;
  app.frame_info.dialog_folder = b.folder().string();
  app.frame_info.dialog_entries.clear();
  // How an entry is listed: a folder in brackets, the parent as "..".
  const auto shown = [](const BrowserEntry& e) {
    return e.folder && e.name != ".." ? "[" + e.name + "]" : e.name;
  };
  for (const BrowserEntry& e : b.entries()) app.frame_info.dialog_entries.push_back(shown(e));
  const auto sel = b.selected();
  app.frame_info.dialog_selected = sel ? app.frame_info.dialog_entries[*sel] : "";
  ImGui::TextDisabled("in %s", b.folder().string().c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Up")) b.up();
  name_widget(app, "button:Up");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(150);
  if (ImGui::BeginCombo("show", to_string(b.filter()))) {
    for (const FileKind k : {FileKind::MotionOrGraph, FileKind::Motion, FileKind::Graph,
                             FileKind::Robot, FileKind::Any})
      if (ImGui::Selectable(to_string(k), b.filter() == k)) b.set_filter(k);
    ImGui::EndCombo();
  }
  // Up and Down move through the list, and the field follows a file (as in every file
  // dialog); the text field keeps its focus for typing.
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow)) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) {
    b.move_selection(ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow)) ? 1 : -1);
    const auto s = b.selected();
    if (s) set_field(b.entries()[*s].folder ? "" : b.entries()[*s].name);
  }
  ImGui::BeginChild("##entries", ImVec2(500, 220), true);
  if (!b.error().empty()) ImGui::TextColored(ImVec4(0.9f, 0.4f, 0.3f, 1), "%s", b.error().c_str());
  std::optional<std::size_t> activated;
  for (std::size_t i = 0; i < b.entries().size(); ++i) {
    const BrowserEntry& e = b.entries()[i];
    const std::string label = shown(e) + "##" + std::to_string(i);
    const bool selected = b.selected() == i;
    if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      b.select(i);
      set_field(e.folder ? "" : e.name);
      if (ImGui::IsMouseDoubleClicked(0)) activated = i;
    }
    name_widget(app, std::string("dialog_entry:").append(shown(e)));
    if (selected && ImGui::IsWindowAppearing()) ImGui::SetScrollHereY();
    if (!e.folder) {
      ImGui::SameLine(400);
      ImGui::TextDisabled("%s", size_text(e.size).c_str());
    }
  }
  ImGui::EndChild();
  std::optional<std::string> chosen;
  if (activated) {
    if (const auto file = b.activate(*activated)) chosen = file->string();
  }
  if (recent_ && !app.settings().recent_files.empty()) {
    ImGui::TextDisabled("recent:");
    for (std::size_t i = 0; i < app.settings().recent_files.size() && i < 5; ++i) {
      const std::string& r = app.settings().recent_files[i];
      if (ImGui::Selectable((r + "##recent" + std::to_string(i)).c_str())) set_field(r);
    }
  }
  return chosen;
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
    const auto replace = [](ImGuiInputTextCallbackData* data) {
      auto* self = static_cast<PathDialog*>(data->UserData);
      if (self->replacement_) {
        data->DeleteChars(0, data->BufTextLen);
        data->InsertChars(0, self->replacement_->c_str());
        self->replacement_.reset();
      }
      return 0;
    };
    const bool enter = ImGui::InputText(
        "##path", buffer_.data(), buffer_.size(),
        ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackAlways, replace, this);
    if (enter) ImGui::SetKeyboardFocusHere(-1);  // keep typing after going into a folder
    chosen = draw_browser(app);
    bool close = chosen.has_value();
    if (!close && (app.modal_button("OK", 120) || enter)) {
      chosen = decide();
      close = chosen.has_value();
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
