// The window layout (imgui.ini) is written by the session through the atomic writer, not by
// ImGui's own writer, which truncates the file in place; and it is read back next time.
#include "app/gui/imgui_session.h"

#include <gtest/gtest.h>
#include <imgui.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/gui/headless_platform.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

ino_t inode(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

// One session of a few frames showing one window, placed at pos if given.
ImVec2 run_session(const std::string& ini, const ImVec2* pos) {
  HeadlessPlatform platform(320, 240);
  ImGuiSession session(platform, ini);
  ImVec2 shown;
  for (int frame = 0; frame < 3; ++frame) {
    session.begin_frame();
    if (pos) ImGui::SetNextWindowPos(*pos);
    ImGui::Begin("Probe");
    shown = ImGui::GetWindowPos();
    ImGui::End();
    session.end_frame();
    session.draw_frame();
  }
  return shown;
}

TEST(ImGuiSession, TheLayoutIsReplacedAtomicallyAndReadBack) {
  test::TempDir dir("imgui_session");
  const std::string ini = dir / "imgui.ini";
  const ImVec2 where(37, 41);
  run_session(ini, &where);
  EXPECT_NE(slurp(ini).find("[Window][Probe]\nPos=37,41"), std::string::npos) << slurp(ini);

  // The next session starts where the window was left, and its save replaces the file by a
  // rename (a new inode) instead of rewriting it in place; nothing else is left in the folder.
  const ino_t before = inode(ini);
  const ImVec2 shown = run_session(ini, nullptr);
  EXPECT_EQ(shown.x, 37);
  EXPECT_EQ(shown.y, 41);
  EXPECT_NE(inode(ini), before);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "imgui.ini");
    ++files;
  }
  EXPECT_EQ(files, 1u);
}

}  // namespace
}  // namespace sg
