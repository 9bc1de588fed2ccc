#include "app/gui/ui_script.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "app/gui/key_chord.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"

namespace sg {

namespace {

// What each action takes after its name.
// Text: the rest of the line (words joined by one space), at least one word.
// Mouse: a gesture and its targets (mouse_action.h), targets in quotes allowed.
enum class Args { None, Path, OptionalPath, Word, Number, WordNumber, Text, Mouse };

struct Spec {
  const char* name;
  UiActionKind kind;
  Args args;
  double min = 0, max = 0;  // range of the number
  bool integer = false;
};

constexpr double kBig = 1e6;

const Spec kSpecs[] = {
    {"load", UiActionKind::Load, Args::Path},
    {"select", UiActionKind::Select, Args::WordNumber, 0, kBig, true},
    {"set", UiActionKind::Set, Args::WordNumber, -360, 360},
    {"insert", UiActionKind::Insert, Args::Number, 0, kBig},
    {"delete", UiActionKind::Delete, Args::None},
    {"undo", UiActionKind::Undo, Args::None},
    {"redo", UiActionKind::Redo, Args::None},
    {"save", UiActionKind::Save, Args::OptionalPath},
    {"condition", UiActionKind::Condition, Args::Word},
    {"play", UiActionKind::Play, Args::Number, 0, 3600},
    {"record", UiActionKind::Record, Args::Number, 1, 1000, true},
    {"replay", UiActionKind::Replay, Args::Number, 0, 3600},
    {"wait", UiActionKind::Wait, Args::None},
    {"frames", UiActionKind::Frames, Args::Number, 1, 10000, true},
    {"sleep", UiActionKind::Sleep, Args::Number, 0, 3600},
    {"view", UiActionKind::View, Args::Word},
    {"screenshot", UiActionKind::Screenshot, Args::Path},
    {"recover", UiActionKind::Recover, Args::None},
    {"node", UiActionKind::Node, Args::Number, 0, kBig, true},
    {"key", UiActionKind::Key, Args::Word},
    {"type", UiActionKind::Type, Args::Text},
    {"menu", UiActionKind::Menu, Args::Word},
    {"click", UiActionKind::Click, Args::Text},
    {"mouse", UiActionKind::Mouse, Args::Mouse},
    {"keyfromsim", UiActionKind::KeyFromSim, Args::None},
    {"search", UiActionKind::Search, Args::Text},
    {"filter", UiActionKind::Filter, Args::WordNumber, 0, kBig},
    {"route", UiActionKind::Route, Args::None},
    {"play_route", UiActionKind::PlayRoute, Args::None},
    {"tooltip", UiActionKind::Tooltip, Args::Number, 0, kBig, true},
};

// The File menu's items, as `menu` names them.
const char* const kMenuItems[] = {"new", "open", "save", "save_as", "save_graph", "quit"};

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

double parse_number(const std::string& word, const Spec& spec, const std::string& file, int line) {
  const char* begin = word.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(file, line, std::string(spec.name) + ": '" + word + "' is not a number");
  if (spec.integer && v != std::floor(v))
    throw InputError(file, line, std::string(spec.name) + ": '" + word + "' is not a whole number");
  if (v < spec.min || v > spec.max) {
    std::ostringstream msg;
    msg << spec.name << ": " << word << " is outside [" << spec.min << ", " << spec.max << "]";
    throw InputError(file, line, msg.str());
  }
  return v;
}

}  // namespace

const char* ui_action_name(UiActionKind kind) {
  for (const Spec& s : kSpecs)
    if (s.kind == kind) return s.name;
  return "?";
}

std::vector<UiAction> parse_ui_script(const std::string& text, const std::string& file) {
  std::vector<UiAction> actions;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    std::string content = raw.substr(0, raw.find('#'));
    const std::vector<std::string> words = split_words(content);
    if (words.empty()) continue;
    const Spec* spec = nullptr;
    for (const Spec& s : kSpecs)
      if (words[0] == s.name) spec = &s;
    if (!spec) throw InputError(file, line, "unknown action '" + words[0] + "'");
    const std::size_t given = words.size() - 1;
    std::size_t wanted_min = 0, wanted_max = 0;
    switch (spec->args) {
      case Args::None:
        break;
      case Args::Path:
      case Args::Word:
      case Args::Number:
        wanted_min = wanted_max = 1;
        break;
      case Args::OptionalPath:
        wanted_max = 1;
        break;
      case Args::WordNumber:
        wanted_min = wanted_max = 2;
        break;
      case Args::Text:
        if (given == 0)
          throw InputError(file, line, std::string(spec->name) + " takes text, got none");
        wanted_min = wanted_max = given;
        break;
      case Args::Mouse:
        wanted_max = given;  // mouse_action.cpp counts them
        break;
    }
    if (given < wanted_min || given > wanted_max) {
      std::ostringstream msg;
      msg << spec->name << " takes " << wanted_min;
      if (wanted_max != wanted_min) msg << " or " << wanted_max;
      msg << " argument" << (wanted_max == 1 && wanted_min == 1 ? "" : "s") << ", got " << given;
      throw InputError(file, line, msg.str());
    }
    UiAction a{spec->kind, line, "", 0.0, raw, {}};
    switch (spec->args) {
      case Args::None:
        break;
      case Args::Path:
      case Args::Word:
        a.text = words[1];
        break;
      case Args::OptionalPath:
        if (given == 1) a.text = words[1];
        break;
      case Args::Number:
        a.number = parse_number(words[1], *spec, file, line);
        break;
      case Args::WordNumber:
        a.text = words[1];
        a.number = parse_number(words[2], *spec, file, line);
        break;
      case Args::Text:
        for (std::size_t i = 1; i < words.size(); ++i) a.text += (i > 1 ? " " : "") + words[i];
        break;
      case Args::Mouse:
        try {
          std::vector<std::string> mouse_words = split_mouse_words(content);
          mouse_words.erase(mouse_words.begin());  // "mouse"
          a.mouse = parse_mouse_action(mouse_words);
        } catch (const std::invalid_argument& e) {
          throw InputError(file, line, std::string("mouse: ") + e.what());
        }
        a.text = mouse_verb_name(a.mouse.verb);
        break;
    }
    if (a.kind == UiActionKind::View && a.text != "viewport" && a.text != "graph" &&
        a.text != "both" && a.text != "curves" && a.text != "keys")
      throw InputError(file, line,
                       "view: '" + a.text + "' is not viewport, graph, both, curves or keys");
    if (a.kind == UiActionKind::Filter && a.text != "weight" && a.text != "share")
      throw InputError(file, line, "filter: '" + a.text + "' is not weight or share");
    if (a.kind == UiActionKind::Filter && a.text == "share" && a.number > 100)
      throw InputError(file, line, "filter: a share is a percentage, 0 to 100");
    if (a.kind == UiActionKind::Menu &&
        std::find(std::begin(kMenuItems), std::end(kMenuItems), a.text) == std::end(kMenuItems))
      throw InputError(
          file, line, "menu: '" + a.text + "' is not new, open, save, save_as, save_graph or quit");
    if (a.kind == UiActionKind::Key) {
      try {
        parse_key_chord(a.text);
      } catch (const std::invalid_argument& e) {
        throw InputError(file, line, std::string("key: ") + e.what());
      }
    }
    actions.push_back(std::move(a));
  }
  return actions;
}

std::vector<UiAction> load_ui_script(const std::string& path) {
  // A script is a few hundred lines; the size is checked before anything is read.
  const std::string text = read_input_file(path, std::size_t{1} << 20);
  if (text.find('\0') != std::string::npos) throw InputError(path, 0, "not a text file");
  return parse_ui_script(text, path);
}

}  // namespace sg
