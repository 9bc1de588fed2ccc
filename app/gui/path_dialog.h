// A path dialog (File > Open, Save as, Save graph as): a modal with a one-line field, a folder
// browser under it (file_browser.h: folders first, the files of the dialog's kind, a filter to
// show others), the recent files for Open, and OK / Cancel. Enter for OK and Escape for Cancel;
// Up and Down move through the folder, a double click (or Enter on a folder) goes into it. A
// typed path is taken relative to the folder shown; a typed folder is gone into. Everything it
// keeps between frames — that it is to open, the text being typed, what the path belongs to — lives
// in the object, one per dialog, held by the GuiApp (STYLE.md 10: UI state in the object that owns
// it).
//
// A dialog belongs to an owner: the document a Save as was asked for, the graph of a Save graph
// as. When the owner changes while it is open (another file opened, dropped on the window, a
// recording that ends), the dialog closes unanswered: its path was the old owner's.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "app/gui/file_browser.h"

namespace sg {

class GuiApp;

class PathDialog {
 public:
  // kind: the files listed at first (the filter can show the others); recent: list the
  // settings' recent files (Open).
  PathDialog(const char* title, const char* prompt, FileKind kind = FileKind::Any,
             bool recent = false)
      : title_(title), prompt_(prompt), kind_(kind), recent_(recent) {}

  // Shown from the next draw(), its field holding path (cut to the field's size).
  void open(const std::string& path, std::uint64_t owner = 0);
  // Draws the dialog while it is open. Returns the path when OK (or Enter) was pressed with a
  // non-empty field; the dialog then closes, as it does on Cancel, Escape or another owner.
  std::optional<std::string> draw(GuiApp& app, std::uint64_t owner = 0);
  // Open, or opening at the next draw().
  bool active() const { return opening_ || shown_; }
  const char* title() const { return title_; }
  // The folder shown (for tests and the frame info); none before the first open().
  const FileBrowser* browser() const { return browser_.get(); }

 private:
  // The field's text made a choice (a file), or went into a folder (nothing returned).
  std::optional<std::string> decide();
  void set_field(const std::string& text);
  // The folder's entries; a file double-clicked is the choice.
  std::optional<std::string> draw_browser(GuiApp& app);

  const char* title_;
  const char* prompt_;
  bool opening_ = false;
  bool shown_ = false;  // drawn in the last frame and not closed there
  std::uint64_t owner_ = 0;
  FileKind kind_;
  bool recent_;
  std::unique_ptr<FileBrowser> browser_;
  std::array<char, 1024> buffer_{};
  // Text for the field while it has the keyboard: Dear ImGui keeps a focused field's own copy,
  // so a new text goes in through the field's callback in the next frame.
  std::optional<std::string> replacement_;
};

}  // namespace sg
