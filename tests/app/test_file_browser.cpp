// The file dialog's model (app/gui/file_browser.h) on a folder made here: kinds by extension
// and "format", folders first, filters, going in, up and to typed paths, the keyboard's
// selection, and a folder that cannot be read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/gui/file_browser.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path path = fs::temp_directory_path() / ("sg_file_browser_" + std::to_string(::getpid()));
  Folder() {
    fs::remove_all(path);
    fs::create_directories(path / "Graphs");
    fs::create_directories(path / "archive");
    write("crawl.json", "{\n  \"format\": \"sensegraph-motion\",\n  \"version\": 2\n}\n");
    write("b_graph.json", "{\"format\": \"sensegraph-graph\", \"version\": 3}");
    write("Robot.URDF", "<robot name=\"r\"/>");
    write("notes.txt", "hello");
    write("settings.json", "{\"theme\": \"dark\"}");
    write(".crawl.json.autosave.json", "{\"format\": \"sensegraph-motion\"}");
    write("Graphs/ring.json", "{\"format\": \"sensegraph-graph\"}");
  }
  ~Folder() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
  }
};

std::vector<std::string> names(const FileBrowser& b) {
  std::vector<std::string> out;
  for (const BrowserEntry& e : b.entries()) out.push_back(e.name);
  return out;
}

TEST(FileBrowser, ListsFoldersFirstThenTheFilesOfTheKindAskedFor) {
  const Folder f;
  FileBrowser b(f.path);
  EXPECT_TRUE(b.error().empty());
  // Hidden files (the autosave) are not listed; case does not order.
  EXPECT_EQ(names(b),
            (std::vector<std::string>{"..", "archive", "Graphs", "b_graph.json", "crawl.json",
                                      "notes.txt", "Robot.URDF", "settings.json"}));
  EXPECT_EQ(b.entries()[4].kind, FileKind::Motion);
  EXPECT_EQ(b.entries()[3].kind, FileKind::Graph);
  EXPECT_EQ(b.entries()[6].kind, FileKind::Robot);
  EXPECT_EQ(b.entries()[7].kind, FileKind::Other);  // JSON, but not ours
  EXPECT_EQ(b.entries()[5].size, 5u);
  b.set_filter(FileKind::Motion);
  EXPECT_EQ(names(b), (std::vector<std::string>{"..", "archive", "Graphs", "crawl.json"}));
  b.set_filter(FileKind::Graph);
  EXPECT_EQ(names(b), (std::vector<std::string>{"..", "archive", "Graphs", "b_graph.json"}));
  b.set_filter(FileKind::MotionOrGraph);  // what File > Open opens
  EXPECT_EQ(names(b),
            (std::vector<std::string>{"..", "archive", "Graphs", "b_graph.json", "crawl.json"}));
  b.set_filter(FileKind::Robot);
  EXPECT_EQ(names(b), (std::vector<std::string>{"..", "archive", "Graphs", "Robot.URDF"}));
}

TEST(FileBrowser, GoesIntoFoldersUpAndToTypedPaths) {
  const Folder f;
  FileBrowser b(f.path, FileKind::Graph);
  // Into Graphs (entry 2), where the graph is the choice.
  EXPECT_FALSE(b.activate(2));
  EXPECT_EQ(b.folder(), f.path / "Graphs");
  EXPECT_EQ(names(b), (std::vector<std::string>{"..", "ring.json"}));
  EXPECT_EQ(b.activate(1), f.path / "Graphs" / "ring.json");
  // Up by "..": the folder just left is selected.
  EXPECT_FALSE(b.activate(0));
  EXPECT_EQ(b.folder(), f.path);
  EXPECT_EQ(b.selected_path(), f.path / "Graphs");
  // Typed: a relative folder is gone into; a file, even one that does not exist yet (Save as),
  // is the choice; ".." normalises.
  EXPECT_FALSE(b.go_to("archive"));
  EXPECT_EQ(b.folder(), f.path / "archive");
  EXPECT_EQ(b.go_to("../new_graph.json"), f.path / "new_graph.json");
  EXPECT_FALSE(b.go_to(f.path.string() + "/Graphs/"));
  EXPECT_EQ(b.folder(), f.path / "Graphs");
  EXPECT_FALSE(b.go_to(""));
  // At the root there is no "..".
  FileBrowser root("/");
  EXPECT_TRUE(root.entries().empty() || root.entries()[0].name != "..");
}

TEST(FileBrowser, TheKeyboardMovesTheSelectionWithinTheList) {
  const Folder f;
  FileBrowser b(f.path, FileKind::Motion);  // .., archive, Graphs, crawl.json
  EXPECT_EQ(b.selected(), 0u);
  EXPECT_FALSE(b.selected_path());  // ".." is no path to open
  b.move_selection(2);
  EXPECT_EQ(b.selected_path(), f.path / "Graphs");
  b.move_selection(10);
  EXPECT_EQ(b.selected(), 3u);
  EXPECT_EQ(b.selected_path(), f.path / "crawl.json");
  b.move_selection(-10);
  EXPECT_EQ(b.selected(), 0u);
}

TEST(FileBrowser, AFolderThatCannotBeReadSaysWhy) {
  const FileBrowser b(fs::temp_directory_path() / "sg_no_such_folder_here");
  EXPECT_NE(b.error().find("No such file or directory"), std::string::npos) << b.error();
  EXPECT_EQ(names(b), (std::vector<std::string>{".."}));  // a way out
  EXPECT_EQ(file_kind("x.json"), FileKind::Other);        // unreadable: not ours
}

TEST(FileBrowser, WebotsMotionsAndCsvTablesAreMotions) {
  EXPECT_EQ(file_kind("walk.motion"), FileKind::Motion);
  EXPECT_EQ(file_kind("q.CSV"), FileKind::Motion);
  EXPECT_TRUE(shows(FileKind::MotionOrGraph, file_kind("walk.motion")));  // File > Open
}

}  // namespace
}  // namespace sg
