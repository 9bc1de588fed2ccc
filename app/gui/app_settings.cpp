#include "app/gui/app_settings.h"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "keyframes/io/atomic_file.h"
#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"

namespace sg {

namespace {

constexpr std::size_t kMaxRecent = 8;

// Reads key into value when it is there with the right type and passes check; otherwise the
// value keeps its default and the key is named in `bad`.
template <typename T, typename Check>
void read(const nlohmann::json& j, const char* key, T& value, Check check, std::string& bad) {
  if (!j.contains(key)) return;
  try {
    T v = j.at(key).get<T>();
    if (check(v)) {
      value = v;
      return;
    }
  } catch (const nlohmann::json::exception&) {
  }
  bad += (bad.empty() ? "" : ", ") + std::string(key);
}

template <typename T>
void read(const nlohmann::json& j, const char* key, T& value, std::string& bad) {
  read(
      j, key, value, [](const T&) { return true; }, bad);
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
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    if (problem) *problem = file.string() + ": not JSON settings; using the defaults";
    return s;
  }
  std::string bad;
  auto positive = [](double v) { return v > 0 && v < 1e6; };
  auto window = [](int v) { return v >= 200 && v <= 16384; };
  read(j, "window_width", s.window_width, window, bad);
  read(j, "window_height", s.window_height, window, bad);
  read(
      j, "speed", s.speed, [](double v) { return v >= 0 && v <= 100; }, bad);
  read(j, "condition", s.condition, bad);
  read(j, "seed", s.seed, bad);
  read(
      j, "runs", s.runs, [](int v) { return v >= 1 && v <= 1000; }, bad);
  read(j, "play_seconds", s.play_seconds, positive, bad);
  read(j, "replay_seconds", s.replay_seconds, positive, bad);
  read(j, "autosave_seconds", s.autosave_seconds, positive, bad);
  read(j, "camera", s.camera, bad);
  read(j, "follow_robot", s.follow_robot, bad);
  read(j, "show_help", s.show_help, bad);
  read(j, "recent_files", s.recent_files, bad);
  if (s.recent_files.size() > kMaxRecent) s.recent_files.resize(kMaxRecent);
  if (!bad.empty() && problem)
    *problem = file.string() + ": ignored bad values of " + bad + " (defaults used)";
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
