// The motion open in the editor: its undo history, its file, and the autosave that survives
// a crash or a kill. Nothing here is lost on a failed load or save:
//  - open() parses and validates before anything changes; a bad file throws InputError and
//    the caller keeps the document it had;
//  - save() writes atomically (write, fsync, rename); if it fails the old file is intact and
//    the document stays open and dirty;
//  - autosave() writes the current motion to a side file beside the document
//    (".NAME.autosave.json" in the same folder, or in the autosave folder for a new motion),
//    also atomically, and only when it changed. A clean save removes it. On the next start,
//    recoverable_autosave() finds an autosave newer than its document and the app offers it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "keyframes/edit_history.h"
#include "keyframes/motion.h"

namespace sg {

class MotionDocument {
 public:
  // A new, unsaved document (path empty).
  MotionDocument(Motion motion, std::vector<JointLimit> limits, std::string path = "");

  // Throws InputError for a missing or invalid file.
  static MotionDocument open(const std::string& path, const std::vector<JointLimit>& limits);
  // A Webots .motion or a CSV table (motion_interchange.h) as a new document: no path, so Save
  // asks where to write its JSON and the foreign file is never overwritten; named after the
  // file; dirty (an "Import" step), so it is autosaved and closing asks. The joints the file
  // sets nowhere go to *unkeyed. Throws InputError for a bad file.
  static MotionDocument import(const std::string& path, const std::vector<JointLimit>& limits,
                               std::vector<std::string>* unkeyed = nullptr);

  EditHistory& history() { return history_; }
  const EditHistory& history() const { return history_; }
  const Motion& motion() const { return history_.motion(); }
  const std::string& path() const { return path_; }
  bool dirty() const { return history_.is_dirty(); }
  // "crawl.json*" style title for the window.
  std::string title() const;

  // Saves to path() (save_as for a new document). Throws std::runtime_error when the file
  // cannot be written; then nothing changed (old file intact, still dirty).
  void save();
  void save_as(const std::string& path);

  // Writes the autosave file if the motion changed since the last autosave and differs from
  // the saved file. Returns true when it wrote. Throws std::runtime_error if it cannot write.
  bool autosave();
  std::string autosave_path() const;
  void discard_autosave() const;

  // For the document at path: the autosave file, if one exists that is newer than the
  // document (or the document is gone).
  static std::optional<std::string> recoverable_autosave(const std::string& path);
  // Opens the autosave of path as a dirty document whose file is path: saving it replaces
  // the document with the recovered edits.
  static MotionDocument recover(const std::string& path, const std::vector<JointLimit>& limits);

  // Where autosaves of documents without a path go (default: $XDG_CACHE_HOME/sensegraph or
  // ~/.cache/sensegraph); tests point it at a temporary folder.
  static void set_autosave_folder(std::filesystem::path folder);
  static std::filesystem::path autosave_folder();

 private:
  EditHistory history_;
  std::string path_;
  std::string last_autosaved_;  // JSON last written to the autosave file
};

// The autosave file of a document path: ".NAME.autosave.json" beside it.
std::string autosave_path_for(const std::string& document_path);

}  // namespace sg
