// A key chord for the script's `key` action ("ctrl+shift+z", "space", "right"): parsed and
// checked when the script is read (key_chord.cpp, no ImGui: the fuzzer links the parser
// alone), pressed through Dear ImGui 1.86's legacy key input for one frame (key_press.cpp):
// io.KeysDown[], io.KeyCtrl/KeyShift/KeyAlt and, for a plain letter or space, the typed
// character, so GuiApp::handle_shortcuts and the widgets see what a real key press gives them.
#pragma once

#include <string>

namespace sg {

// The keys other than letters that a chord can name.
enum class ChordKey {
  Letter,  // KeyChord::letter
  Space,
  Enter,
  Escape,
  Tab,
  Backspace,
  Delete,
  Insert,
  Left,
  Right,
  Up,
  Down,
  Home,
  End,
  PageUp,
  PageDown,
};

struct KeyChord {
  bool ctrl = false, shift = false, alt = false;
  ChordKey key = ChordKey::Letter;
  char letter = 0;  // 'A'..'Z' when key is Letter
};

// Names are case-insensitive, joined by '+': modifiers ctrl, shift, alt, then one key.
// Throws std::invalid_argument with the reason for an empty chord or part, an unknown name,
// a modifier twice, no key or two keys.
KeyChord parse_key_chord(const std::string& text);

// The names a chord may use, for messages.
const char* key_chord_names();

// Presses (down) or releases the chord in ImGui's io; call between frames, before NewFrame.
// Throws std::runtime_error when the platform left the key unmapped in io.KeyMap.
void set_key_chord(const KeyChord& chord, bool down);

}  // namespace sg
