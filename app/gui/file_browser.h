// What the app's file dialog shows and does (issue 15, item 1), without drawing anything: one
// folder's entries, filtered by the kind of file asked for, with folders first; going into a
// folder, up to its parent, or to a typed path; and a selection that the keyboard moves. The
// dialog (path_dialog.h) draws it with Dear ImGui, which has no file dialog of its own.
//
// A .json file's kind is read from its "format" (the first 4 KiB are enough: every sensegraph
// file starts with it): "sensegraph-motion" is a motion, "sensegraph-graph" a graph. A .urdf is
// a robot. Hidden files (a leading '.') are not listed: the app's own autosaves are among them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sg {

// MotionOrGraph: what File > Open opens. Other: a file of none of these kinds.
enum class FileKind { Any, Motion, Graph, MotionOrGraph, Robot, Other };
const char* to_string(FileKind kind);  // "motions", "graphs", "robots (URDF)", "all files", ...
// Whether a filter shows a file of this kind.
bool shows(FileKind filter, FileKind kind);

// The kind of the file at path, by its extension and, for .json, its "format".
FileKind file_kind(const std::filesystem::path& path);

struct BrowserEntry {
  std::string name;  // the file or folder name; ".." for the parent
  bool folder = false;
  FileKind kind = FileKind::Other;  // files only
  std::uintmax_t size = 0;          // bytes, files only
};

class FileBrowser {
 public:
  // Lists `folder` (made absolute); a folder that cannot be read lists nothing and says why.
  explicit FileBrowser(std::filesystem::path folder, FileKind filter = FileKind::Any);

  const std::filesystem::path& folder() const { return folder_; }
  FileKind filter() const { return filter_; }
  // ".." first unless at the root, then the folders, then the files of the filter's kind, each
  // sorted by name without regard to case.
  const std::vector<BrowserEntry>& entries() const { return entries_; }
  // Why the folder could not be listed; empty when it could.
  const std::string& error() const { return error_; }

  void set_filter(FileKind filter);
  void refresh();
  // Into a folder (or up for ".."): returns nothing. A file: returns its path, the choice.
  std::optional<std::filesystem::path> activate(std::size_t index);
  void up();
  // A typed path, absolute or relative to the folder: a folder is gone into (nothing
  // returned); anything else is the choice, returned whether or not it exists (Save as).
  std::optional<std::filesystem::path> go_to(const std::string& typed);

  // The selected entry (keyboard and mouse), clamped to the list; none in an empty list.
  std::optional<std::size_t> selected() const;
  void select(std::size_t index);
  void move_selection(int delta);
  // The selected entry's path; none when nothing or ".." is selected.
  std::optional<std::filesystem::path> selected_path() const;

 private:
  std::filesystem::path folder_;
  FileKind filter_;
  std::vector<BrowserEntry> entries_;
  std::string error_;
  std::size_t selected_ = 0;
};

}  // namespace sg
