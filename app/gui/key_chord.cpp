#include "app/gui/key_chord.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <stdexcept>

namespace sg {

namespace {

struct Name {
  const char* name;
  ChordKey key;
};

const Name kKeyNames[] = {
    {"space", ChordKey::Space},
    {"enter", ChordKey::Enter},
    {"escape", ChordKey::Escape},
    {"tab", ChordKey::Tab},
    {"backspace", ChordKey::Backspace},
    {"delete", ChordKey::Delete},
    {"insert", ChordKey::Insert},
    {"left", ChordKey::Left},
    {"right", ChordKey::Right},
    {"up", ChordKey::Up},
    {"down", ChordKey::Down},
    {"home", ChordKey::Home},
    {"end", ChordKey::End},
    {"pageup", ChordKey::PageUp},
    {"pagedown", ChordKey::PageDown},
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

const char* key_chord_names() {
  return "ctrl, shift, alt joined by '+' to one of a-z, space, enter, escape, tab, backspace, "
         "delete, insert, left, right, up, down, home, end, pageup, pagedown";
}

KeyChord parse_key_chord(const std::string& text) {
  if (text.empty()) throw std::invalid_argument("empty key chord");
  KeyChord c;
  bool have_key = false;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t plus = text.find('+', begin);
    const std::string part =
        lower(text.substr(begin, plus == std::string::npos ? std::string::npos : plus - begin));
    if (part.empty()) throw std::invalid_argument("'" + text + "' has an empty part");
    if (part == "ctrl" || part == "shift" || part == "alt") {
      bool& flag = part == "ctrl" ? c.ctrl : part == "shift" ? c.shift : c.alt;
      if (flag) throw std::invalid_argument("'" + text + "' names " + part + " twice");
      flag = true;
    } else {
      if (have_key) throw std::invalid_argument("'" + text + "' names two keys");
      have_key = true;
      if (part.size() == 1 && part[0] >= 'a' && part[0] <= 'z') {
        c.key = ChordKey::Letter;
        c.letter = static_cast<char>(part[0] - 'a' + 'A');
      } else {
        const auto* it = std::find_if(std::begin(kKeyNames), std::end(kKeyNames),
                                      [&](const Name& k) { return part == k.name; });
        if (it == std::end(kKeyNames))
          throw std::invalid_argument("unknown key '" + part + "' (" + key_chord_names() + ")");
        c.key = it->key;
      }
    }
    if (plus == std::string::npos) break;
    begin = plus + 1;
  }
  if (!have_key) throw std::invalid_argument("'" + text + "' has modifiers but no key");
  return c;
}

}  // namespace sg
