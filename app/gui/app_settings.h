// Everything the user can set in the app that outlives a session, in one struct with
// save()/load() (Box2D samples' Settings): the window size, the experiment panel's choices,
// playback speed, autosave interval, camera, recent files. Kept as JSON in
// $XDG_CONFIG_HOME/sensegraph/settings.json (default ~/.config/sensegraph); ImGui's own window
// layout goes beside it in imgui.ini. Headless runs read and write neither, so a script gives
// the same pictures on every machine.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sg {

struct AppSettings {
  int window_width = 1440;
  int window_height = 900;
  double speed = 1.0;  // simulated seconds per wall second in the window
  std::string condition = "flat";
  std::uint64_t seed = 1;
  int runs = 5;                 // recording executions
  double play_seconds = 10;     // open-loop run length
  double replay_seconds = 10;   // graph replay length
  double autosave_seconds = 5;  // of dirty editing between autosaves
  std::string camera = "three_quarter";
  bool follow_robot = true;  // the viewport camera keeps the robot in the middle
  bool show_help = false;
  std::vector<std::string> recent_files;  // most recent first

  void add_recent(const std::string& path);

  // Writes atomically, creating the folder. Throws std::runtime_error when it cannot.
  void save(const std::filesystem::path& file) const;
  // Defaults for a missing file. A file that cannot be read as settings gives the defaults
  // for what is wrong and a message in `problem` (the app shows it and goes on).
  static AppSettings load(const std::filesystem::path& file, std::string* problem = nullptr);

  bool operator==(const AppSettings&) const = default;
};

// $XDG_CONFIG_HOME/sensegraph, or ~/.config/sensegraph; empty when neither is known.
std::filesystem::path config_folder();

}  // namespace sg
