// A path dialog (File > Open, Save as, Save graph as): a modal with a one-line field and OK /
// Cancel, Enter for OK and Escape for Cancel. Everything it keeps between frames — that it is
// to open, the text being typed, what the path belongs to — lives in the object, one per
// dialog, held by the GuiApp (STYLE.md 10: UI state in the object that owns it).
//
// A dialog belongs to an owner: the document a Save as was asked for, the graph of a Save graph
// as. When the owner changes while it is open (another file opened, dropped on the window, a
// recording that ends), the dialog closes unanswered: its path was the old owner's.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace sg {

class GuiApp;

class PathDialog {
 public:
  PathDialog(const char* title, const char* prompt) : title_(title), prompt_(prompt) {}

  // Shown from the next draw(), its field holding path (cut to the field's size).
  void open(const std::string& path, std::uint64_t owner = 0);
  // Draws the dialog while it is open. Returns the path when OK (or Enter) was pressed with a
  // non-empty field; the dialog then closes, as it does on Cancel, Escape or another owner.
  std::optional<std::string> draw(GuiApp& app, std::uint64_t owner = 0);
  // Open, or opening at the next draw().
  bool active() const { return opening_ || shown_; }
  const char* title() const { return title_; }

 private:
  const char* title_;
  const char* prompt_;
  bool opening_ = false;
  bool shown_ = false;  // drawn in the last frame and not closed there
  std::uint64_t owner_ = 0;
  std::array<char, 1024> buffer_{};
};

}  // namespace sg
