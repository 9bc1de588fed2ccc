// Fuzzes the headless UI script parser, parse_ui_script(). Bad input must end in
// sg::InputError; every accepted action must carry what the runner reads without checking
// again (a 1-based line in order, a finite number, a non-empty word where one is required).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "app/gui/key_chord.h"
#include "app/gui/ui_script.h"
#include "keyframes/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<sg::UiAction> actions;
  try {
    actions = sg::parse_ui_script(text, "fuzz.script");
  } catch (const sg::InputError&) {
    return 0;
  }
  int previous_line = 0;
  for (const sg::UiAction& a : actions) {
    if (a.line <= previous_line || !std::isfinite(a.number)) std::abort();
    previous_line = a.line;
    using K = sg::UiActionKind;
    const bool needs_text = a.kind == K::Load || a.kind == K::Select || a.kind == K::Set ||
                            a.kind == K::Condition || a.kind == K::View ||
                            a.kind == K::Screenshot || a.kind == K::Key;
    if (needs_text && a.text.empty()) std::abort();
    // The runner parses an accepted chord again and does not expect it to throw.
    if (a.kind == K::Key) sg::parse_key_chord(a.text);
    // The runner finds a gesture's targets by name and plays its numbers as they are: as many
    // targets as the gesture takes, each named, every number finite.
    if (a.kind == K::Mouse) {
      const sg::MouseAction& m = a.mouse;
      const std::size_t wanted = m.verb == sg::MouseVerb::Drag ? 2
                                 : m.verb == sg::MouseVerb::Up || m.verb == sg::MouseVerb::Leave
                                     ? 0
                                     : 1;
      if (m.targets.size() != wanted || !std::isfinite(m.steps)) std::abort();
      for (const sg::MouseTarget& t : m.targets)
        if (t.name.empty() || !std::isfinite(t.fx) || !std::isfinite(t.fy) ||
            !std::isfinite(t.dx) || !std::isfinite(t.dy))
          std::abort();
    }
  }
  return 0;
}
