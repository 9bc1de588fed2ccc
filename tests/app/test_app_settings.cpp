// The app's settings: saved and loaded as JSON, bad values replaced by defaults with a message,
// the folder found from XDG_CONFIG_HOME or HOME.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/gui/app_settings.h"

namespace sg {
namespace {

std::filesystem::path temp_folder(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() /
           ("sg_settings_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(p);
  return p;
}

TEST(AppSettings, RoundTripsThroughItsFile) {
  const auto folder = temp_folder("roundtrip");
  AppSettings s;
  s.window_width = 1600;
  s.speed = 0.25;
  s.condition = "friction=0.1,slope=10";
  s.seed = 42;
  s.runs = 20;
  s.camera = "side";
  s.follow_robot = false;
  s.add_recent("/a.json");
  s.add_recent("/b.json");
  s.add_recent("/a.json");  // moves to the front, no duplicate
  EXPECT_EQ(s.recent_files, (std::vector<std::string>{"/a.json", "/b.json"}));
  s.save(folder / "settings.json");  // creates the folder
  std::string problem;
  EXPECT_EQ(AppSettings::load(folder / "settings.json", &problem), s);
  EXPECT_TRUE(problem.empty());
  std::filesystem::remove_all(folder);
}

TEST(AppSettings, AMissingFileGivesTheDefaults) {
  std::string problem;
  EXPECT_EQ(AppSettings::load("/nonexistent/settings.json", &problem), AppSettings{});
  EXPECT_TRUE(problem.empty());
}

TEST(AppSettings, BadValuesFallBackToDefaultsAndAreNamed) {
  const auto folder = temp_folder("bad");
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "settings.json") << R"({"window_width": 10, "speed": "fast", "runs": 7})";
  std::string problem;
  const AppSettings s = AppSettings::load(folder / "settings.json", &problem);
  EXPECT_EQ(s.window_width, AppSettings{}.window_width);
  EXPECT_EQ(s.speed, AppSettings{}.speed);
  EXPECT_EQ(s.runs, 7);
  EXPECT_NE(problem.find("window_width"), std::string::npos);
  EXPECT_NE(problem.find("speed"), std::string::npos);
  std::ofstream(folder / "settings.json") << "{ not json";
  EXPECT_EQ(AppSettings::load(folder / "settings.json", &problem), AppSettings{});
  EXPECT_NE(problem.find("not JSON"), std::string::npos);
  std::filesystem::remove_all(folder);
}

TEST(AppSettings, AnOversizedOrUnreadableFileGivesTheDefaultsAndSaysSo) {
  const auto folder = temp_folder("huge");
  std::filesystem::create_directories(folder / "settings.json");  // a folder, not a file
  std::string problem;
  EXPECT_EQ(AppSettings::load(folder / "settings.json", &problem), AppSettings{});
  EXPECT_NE(problem.find("Is a directory; using the defaults"), std::string::npos) << problem;
  std::filesystem::remove(folder / "settings.json");
  std::ofstream(folder / "settings.json") << R"({"runs": 7})";
  std::filesystem::resize_file(folder / "settings.json", (std::uintmax_t{1} << 20) + 1);
  EXPECT_EQ(AppSettings::load(folder / "settings.json", &problem), AppSettings{});
  EXPECT_NE(problem.find("file too large (more than 1 MiB"), std::string::npos) << problem;
  std::filesystem::remove_all(folder);
}

TEST(AppSettings, TheFolderFollowsXdgConfigHome) {
  const char* old = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old ? old : "";
  ::setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(config_folder(), std::filesystem::path("/tmp/xdg-test/sensegraph"));
  ::unsetenv("XDG_CONFIG_HOME");
  if (const char* home = std::getenv("HOME")) {
    EXPECT_EQ(config_folder(), std::filesystem::path(home) / ".config" / "sensegraph");
  }
  if (old) ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
}

}  // namespace
}  // namespace sg
