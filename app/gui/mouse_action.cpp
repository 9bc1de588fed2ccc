#include "app/gui/mouse_action.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sg {

namespace {

struct VerbSpec {
  const char* name;
  MouseVerb verb;
  int targets;
  bool button;     // takes BUTTON
  bool modifiers;  // takes MODS
};

const VerbSpec kVerbs[] = {
    {"move", MouseVerb::Move, 1, false, true},    {"click", MouseVerb::Click, 1, true, true},
    {"double", MouseVerb::Double, 1, true, true}, {"drag", MouseVerb::Drag, 2, true, true},
    {"down", MouseVerb::Down, 1, true, true},     {"up", MouseVerb::Up, 0, true, false},
    {"wheel", MouseVerb::Wheel, 1, false, true},  {"hwheel", MouseVerb::HWheel, 1, false, true},
    {"leave", MouseVerb::Leave, 0, false, false},
};

constexpr double kMaxFraction = 10;   // a point up to ten sizes beyond its widget
constexpr double kMaxOffset = 10000;  // pixels
constexpr double kMaxSteps = 100;     // wheel notches

// A plain decimal (no exponent, no "inf"): [+-]digits[.digits] or [+-].digits; `sign` says
// whether the sign is required (an offset's first number, where it is the separator).
bool plain_number(const std::string& s, bool sign_required, double& value) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-'))
    ++i;
  else if (sign_required)
    return false;
  bool digits = false, dot = false;
  for (; i < s.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(s[i])))
      digits = true;
    else if (s[i] == '.' && !dot)
      dot = true;
    else
      return false;
  }
  if (!digits) return false;
  value = std::strtod(s.c_str(), nullptr);
  return std::isfinite(value);
}

void check_range(double v, double limit, const std::string& text, const char* what) {
  if (std::abs(v) > limit) {
    std::string reason = "'" + text + "' has ";
    reason += what;
    reason += " beyond +-";
    reason += std::to_string(static_cast<int>(limit));
    throw std::invalid_argument(reason);
  }
}

}  // namespace

const char* mouse_verb_name(MouseVerb verb) {
  for (const VerbSpec& v : kVerbs)
    if (v.verb == verb) return v.name;
  return "?";
}

std::vector<std::string> split_mouse_words(const std::string& text) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    if (text[i] == '"') {
      const std::size_t close = text.find('"', i + 1);
      if (close == std::string::npos) throw std::invalid_argument("a quote is not closed");
      words.push_back(text.substr(i + 1, close - i - 1));
      i = close + 1;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && !std::isspace(static_cast<unsigned char>(text[end]))) ++end;
    words.push_back(text.substr(i, end - i));
    i = end;
  }
  return words;
}

// Read from the right: first the offset "+DX,DY" / "-DX,DY", then the point "@FX[,FY]"; what
// is left is the name.
MouseTarget parse_mouse_target(const std::string& text) {
  MouseTarget t;
  t.text = text;
  std::string s = text;
  const std::size_t comma = s.rfind(',');
  double dy = 0;
  if (comma != std::string::npos && plain_number(s.substr(comma + 1), false, dy)) {
    std::size_t p = comma;
    while (p > 0 && (std::isdigit(static_cast<unsigned char>(s[p - 1])) || s[p - 1] == '.')) --p;
    double dx = 0;
    if (p > 1 && (s[p - 1] == '+' || s[p - 1] == '-') &&
        plain_number(s.substr(p - 1, comma - (p - 1)), true, dx)) {
      check_range(dx, kMaxOffset, text, "an offset");
      check_range(dy, kMaxOffset, text, "an offset");
      t.dx = dx;
      t.dy = dy;
      s.resize(p - 1);
    }
  }
  const std::size_t at = s.rfind('@');
  if (at != std::string::npos) {
    const std::string point = s.substr(at + 1);
    const std::size_t split = point.find(',');
    double fx = 0, fy = 0.5;
    const bool ok = split == std::string::npos
                        ? plain_number(point, false, fx)
                        : plain_number(point.substr(0, split), false, fx) &&
                              plain_number(point.substr(split + 1), false, fy);
    if (!ok)
      throw std::invalid_argument("'" + text + "' has a bad point '@" + point +
                                  "' (FX or FX,FY: fractions of the widget's size)");
    check_range(fx, kMaxFraction, text, "a fraction");
    check_range(fy, kMaxFraction, text, "a fraction");
    t.fx = fx;
    t.fy = fy;
    s.resize(at);
  }
  if (s.empty()) throw std::invalid_argument("'" + text + "' names no target");
  t.name = s;
  return t;
}

MouseAction parse_mouse_action(const std::vector<std::string>& words) {
  if (words.empty())
    throw std::invalid_argument(
        "takes a gesture: move, click, double, drag, down, up, wheel, hwheel or leave");
  const VerbSpec* spec = nullptr;
  for (const VerbSpec& v : kVerbs)
    if (words[0] == v.name) spec = &v;
  if (!spec)
    throw std::invalid_argument("unknown gesture '" + words[0] +
                                "' (move, click, double, drag, down, up, wheel, hwheel, leave)");
  MouseAction a;
  a.verb = spec->verb;
  const bool wheel = a.verb == MouseVerb::Wheel || a.verb == MouseVerb::HWheel;
  const std::size_t positional = static_cast<std::size_t>(spec->targets) + (wheel ? 1 : 0);
  if (words.size() - 1 < positional) {
    std::string reason = spec->name;
    reason += spec->targets == 2 ? " takes two targets" : " takes a target";
    if (wheel) reason += " and a number of steps";
    const std::size_t given = words.size() - 1;
    reason += ", got " + std::to_string(given) + (given == 1 ? " word" : " words");
    throw std::invalid_argument(reason);
  }
  for (int i = 0; i < spec->targets; ++i)
    a.targets.push_back(parse_mouse_target(words[static_cast<std::size_t>(i) + 1]));
  if (wheel) {
    const std::string& w = words[positional];
    double v = 0;
    if (!plain_number(w, false, v))
      throw std::invalid_argument(std::string(spec->name) + ": '" + w + "' is not a number");
    if (v == 0 || std::abs(v) > kMaxSteps)
      throw std::invalid_argument(std::string(spec->name) + ": " + w +
                                  " steps is not in [-100, 100] or is 0");
    a.steps = v;
  }
  for (std::size_t i = positional + 1; i < words.size(); ++i) {
    const std::string& w = words[i];
    const bool is_button = w == "left" || w == "right" || w == "middle";
    bool* modifier = w == "ctrl"    ? &a.ctrl
                     : w == "shift" ? &a.shift
                     : w == "alt"   ? &a.alt
                                    : nullptr;
    if (is_button && spec->button) {
      if (a.button_given) throw std::invalid_argument(std::string(spec->name) + ": two buttons");
      a.button = w == "left"    ? MouseButton::Left
                 : w == "right" ? MouseButton::Right
                                : MouseButton::Middle;
      a.button_given = true;
    } else if (modifier && spec->modifiers) {
      if (*modifier) throw std::invalid_argument(std::string(spec->name) + ": " + w + " twice");
      *modifier = true;
    } else {
      std::string reason = std::string(spec->name) + ": unexpected '" + w + "'";
      if (spec->button || spec->modifiers) {
        reason += " (";
        if (spec->button) reason += "left, right, middle";
        if (spec->button && spec->modifiers) reason += ", ";
        if (spec->modifiers) reason += "ctrl, shift, alt";
        reason += ")";
      }
      throw std::invalid_argument(reason);
    }
  }
  return a;
}

}  // namespace sg
