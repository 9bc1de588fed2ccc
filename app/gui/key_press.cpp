// The script's key chords (key_chord.h) pressed through Dear ImGui 1.86's legacy key API.
#include <imgui.h>

#include <cctype>
#include <stdexcept>

#include "app/gui/key_chord.h"

namespace sg {

namespace {

// ImGui names six letters (for its text fields' shortcuts), and the app asks for those
// through io.KeyMap (ImGui::GetKeyIndex); ImGuiKey_COUNT for the other letters.
ImGuiKey imgui_letter(char upper) {
  switch (upper) {
    case 'A':
      return ImGuiKey_A;
    case 'C':
      return ImGuiKey_C;
    case 'V':
      return ImGuiKey_V;
    case 'X':
      return ImGuiKey_X;
    case 'Y':
      return ImGuiKey_Y;
    case 'Z':
      return ImGuiKey_Z;
    default:
      return ImGuiKey_COUNT;
  }
}

ImGuiKey imgui_key(ChordKey key) {
  switch (key) {
    case ChordKey::Space:
      return ImGuiKey_Space;
    case ChordKey::Enter:
      return ImGuiKey_Enter;
    case ChordKey::Escape:
      return ImGuiKey_Escape;
    case ChordKey::Tab:
      return ImGuiKey_Tab;
    case ChordKey::Backspace:
      return ImGuiKey_Backspace;
    case ChordKey::Delete:
      return ImGuiKey_Delete;
    case ChordKey::Insert:
      return ImGuiKey_Insert;
    case ChordKey::Left:
      return ImGuiKey_LeftArrow;
    case ChordKey::Right:
      return ImGuiKey_RightArrow;
    case ChordKey::Up:
      return ImGuiKey_UpArrow;
    case ChordKey::Down:
      return ImGuiKey_DownArrow;
    case ChordKey::Home:
      return ImGuiKey_Home;
    case ChordKey::End:
      return ImGuiKey_End;
    case ChordKey::PageUp:
      return ImGuiKey_PageUp;
    case ChordKey::PageDown:
      return ImGuiKey_PageDown;
    case ChordKey::Letter:
      break;
  }
  return ImGuiKey_COUNT;
}

// The io.KeysDown index: io.KeyMap for a key ImGui names; for another letter its upper-case
// ASCII code, which is what Platform::letter_key gives on both platforms (GLFW's letter codes
// are ASCII, the headless platform uses the same).
int key_index(const KeyChord& c) {
  const ImGuiKey named = c.key == ChordKey::Letter ? imgui_letter(c.letter) : imgui_key(c.key);
  if (named != ImGuiKey_COUNT) return ImGui::GetIO().KeyMap[named];
  return c.letter;
}

}  // namespace

void set_key_chord(const KeyChord& chord, bool down) {
  ImGuiIO& io = ImGui::GetIO();
  const int index = key_index(chord);
  if (index < 0 || index >= IM_ARRAYSIZE(io.KeysDown)) {
    // A platform without io.KeyMap would swallow the press and the script would pass.
    if (down) throw std::runtime_error("key: the platform maps no io.KeysDown index for it");
    return;
  }
  io.KeysDown[index] = down;
  io.KeyCtrl = down && chord.ctrl;
  io.KeyShift = down && chord.shift;
  io.KeyAlt = down && chord.alt;
  // A window system also types a plain letter or space (GLFW's char callback does not fire
  // with Ctrl or Alt held): that is what a focused text field takes.
  if (down && !chord.ctrl && !chord.alt) {
    if (chord.key == ChordKey::Letter)
      io.AddInputCharacter(static_cast<unsigned>(
          chord.shift ? chord.letter : std::tolower(static_cast<unsigned char>(chord.letter))));
    else if (chord.key == ChordKey::Space)
      io.AddInputCharacter(' ');
  }
}

}  // namespace sg
