#include "app/gui/app_settings.h"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>

#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"
#include "keyframes/io/json_document.h"
#include "keyframes/io/json_fields.h"

namespace sg {

namespace {

constexpr std::size_t kMaxRecent = 8;

int window_size(const JsonField& f) {
  return static_cast<int>(f.integer(200, 16384));
}

}  // namespace

void AppSettings::add_recent(const std::string& path) {
  recent_files.erase(std::remove(recent_files.begin(), recent_files.end(), path),
                     recent_files.end());
  recent_files.insert(recent_files.begin(), path);
  if (recent_files.size() > kMaxRecent) recent_files.resize(kMaxRecent);
}

void AppSettings::save(const std::filesystem::path& file) const {
  nlohmann::json j;
  j["format"] = "sensegraph-settings";
  j["version"] = 1;
  j["window_width"] = window_width;
  j["window_height"] = window_height;
  j["speed"] = speed;
  j["condition"] = condition;
  j["seed"] = seed;
  j["runs"] = runs;
  j["play_seconds"] = play_seconds;
  j["replay_seconds"] = replay_seconds;
  j["autosave_seconds"] = autosave_seconds;
  j["camera"] = camera;
  j["follow_robot"] = follow_robot;
  j["show_help"] = show_help;
  j["recent_files"] = recent_files;
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  write_file_atomically(file.string(), j.dump(2) + "\n");
}

AppSettings AppSettings::load(const std::filesystem::path& file, std::string* problem) {
  AppSettings s;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return s;  // first start: nothing saved yet
  std::string text;
  try {
    // A settings file is a few hundred bytes: anything above 1 MiB is not ours.
    text = read_input_file(file.string(), std::size_t{1} << 20);
  } catch (const InputError& e) {
    if (problem) *problem = std::string(e.what()) + "; using the defaults";
    return s;
  }
  std::optional<JsonDocument> doc;
  try {
    doc = JsonDocument::parse(text, file.string());
  } catch (const InputError& e) {
    if (problem) {
      *problem = file.string() + ":" + std::to_string(e.line()) + ": not JSON settings (" +
                 e.reason() + "); using the defaults";
    }
    return s;
  }
  if (!doc->root().is_object()) {
    if (problem) *problem = file.string() + ":1: not JSON settings; using the defaults";
    return s;
  }
  const JsonInput input(*doc);
  const JsonObject root = json_root_object(input, "settings");
  // Lenient on purpose: a value of the wrong type or out of range keeps its default and is
  // named in `bad` (with the line of the first one); the others are read.
  std::string bad;
  int first_line = 0;
  const auto read = [&](const char* key, auto& value, auto read_field) {
    const auto field = root.find(key);
    if (!field) return;
    try {
      value = read_field(*field);
    } catch (const InputError& e) {
      if (bad.empty()) first_line = e.line();
      bad += (bad.empty() ? "" : ", ") + std::string(key);
    }
  };
  const NumberRange seconds = NumberRange::open(0, 1e6);
  read("window_width", s.window_width, window_size);
  read("window_height", s.window_height, window_size);
  read("speed", s.speed, [](const JsonField& f) { return f.number(NumberRange::closed(0, 100)); });
  read("condition", s.condition, [](const JsonField& f) { return f.string(); });
  read("seed", s.seed, [](const JsonField& f) { return f.unsigned_integer(); });
  read("runs", s.runs, [](const JsonField& f) { return static_cast<int>(f.integer(1, 1000)); });
  const auto positive_seconds = [&](const JsonField& f) { return f.number(seconds); };
  read("play_seconds", s.play_seconds, positive_seconds);
  read("replay_seconds", s.replay_seconds, positive_seconds);
  read("autosave_seconds", s.autosave_seconds, positive_seconds);
  read("camera", s.camera, [](const JsonField& f) { return f.string(); });
  read("follow_robot", s.follow_robot, [](const JsonField& f) { return f.boolean(); });
  read("show_help", s.show_help, [](const JsonField& f) { return f.boolean(); });
  read("recent_files", s.recent_files,
       [](const JsonField& f) { return f.array("an array of paths").strings(); });
  if (s.recent_files.size() > kMaxRecent) s.recent_files.resize(kMaxRecent);
  if (!bad.empty() && problem) {
    *problem = file.string() + ":" + std::to_string(first_line) + ": ignored bad values of " + bad +
               " (defaults used)";
  }
  return s;
}

std::filesystem::path config_folder() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "sensegraph";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".config" / "sensegraph";
  return {};
}

}  // namespace sg
