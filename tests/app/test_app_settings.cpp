// The app's settings: saved and loaded as JSON, bad values replaced by defaults with a message,
// the folder found from XDG_CONFIG_HOME or HOME.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/gui/app_settings.h"
#include "app/gui/gui_app.h"
#include "tests/core/robot_fixture.h"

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

// What run_gui does around an interactive session, without its window: the app starts from
// the settings file, the user changes the experiment, the camera and opens a file, and
// current_settings() is what is saved at exit; the next start shows every choice again.
TEST(AppSettings, ASessionsChoicesAreSavedAtExitAndBackAtTheNextStart) {
  const auto folder = temp_folder("session");
  const auto file = folder / "settings.json";
  const auto robot = std::make_shared<const RobotModel>(test::humanoid());
  const std::string crawl = test::asset("assets/motions/crawl.json");
  AppSettings at_exit;
  std::string condition;
  {
    std::string problem;
    GuiApp app(robot, AppSettings::load(file, &problem), /*headless=*/false);
    EXPECT_TRUE(problem.empty());
    EXPECT_EQ(app.current_settings(), AppSettings{});  // the first start: the defaults
    app.experiment.set_condition("friction=0.1,slope=10");
    condition = app.experiment.condition_text();
    app.experiment.seed = 42;
    app.experiment.runs = 20;
    app.experiment.play_seconds = 4;
    app.experiment.set_speed(0.25);
    app.viewport.preset = "side";
    app.viewport.follow = false;
    app.show_help = true;
    app.open(crawl);
    at_exit = app.current_settings();
    at_exit.window_width = 1000;  // run_gui asks the GLFW window for these
    at_exit.window_height = 700;
    at_exit.save(file);
  }
  std::string problem;
  GuiApp next(robot, AppSettings::load(file, &problem), /*headless=*/false);
  EXPECT_TRUE(problem.empty()) << problem;
  EXPECT_EQ(next.experiment.condition_text(), condition);
  EXPECT_EQ(next.experiment.seed, 42u);
  EXPECT_EQ(next.experiment.runs, 20);
  EXPECT_EQ(next.experiment.play_seconds, 4);
  EXPECT_EQ(next.experiment.speed, 0.25);
  EXPECT_EQ(next.viewport.preset, "side");
  EXPECT_FALSE(next.viewport.follow);
  EXPECT_TRUE(next.show_help);
  EXPECT_EQ(next.settings().recent_files, std::vector<std::string>{crawl});
  EXPECT_EQ(next.settings().window_width, 1000);
  EXPECT_EQ(next.settings().window_height, 700);
  EXPECT_EQ(next.current_settings(), at_exit);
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
