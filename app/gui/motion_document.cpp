#include "app/gui/motion_document.h"

#include <cstdlib>
#include <system_error>

#include "keyframes/io/atomic_file.h"
#include "keyframes/motion_edit.h"
#include "keyframes/motion_file.h"
#include "keyframes/motion_interchange.h"

namespace sg {

namespace fs = std::filesystem;

namespace {

fs::path& autosave_folder_override() {
  static fs::path folder;
  return folder;
}

}  // namespace

std::string autosave_path_for(const std::string& document_path) {
  const fs::path p(document_path);
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + string + "...".
  std::string name = ".";
  name += p.filename().string();
  name += ".autosave.json";
  return (p.parent_path() / name).string();
}

MotionDocument::MotionDocument(Motion motion, std::vector<JointLimit> limits, std::string path)
    : history_(std::move(motion), std::move(limits)), path_(std::move(path)) {}

MotionDocument MotionDocument::open(const std::string& path,
                                    const std::vector<JointLimit>& limits) {
  return MotionDocument(load_motion(path, limits), limits, path);
}

MotionDocument MotionDocument::import(const std::string& path,
                                      const std::vector<JointLimit>& limits,
                                      std::vector<std::string>* unkeyed) {
  ImportedMotion imported = load_any_motion(path, limits);
  if (unkeyed) *unkeyed = imported.unkeyed_joints;
  MotionDocument doc(imported.motion, limits);
  std::string label = "Import ";
  label += fs::path(path).filename().string();
  doc.history_.perform(std::make_unique<ReplaceMotion>(std::move(imported.motion), label));
  return doc;
}

std::string MotionDocument::title() const {
  const std::string name =
      path_.empty() ? motion().name + " (new)" : fs::path(path_).filename().string();
  return name + (dirty() ? "*" : "");
}

void MotionDocument::save() {
  if (path_.empty()) throw std::runtime_error("this motion has no file yet: use Save As");
  save_motion(motion(), path_);  // atomic; throws before anything changes
  history_.mark_saved();
  discard_autosave();
  last_autosaved_.clear();
}

void MotionDocument::save_as(const std::string& path) {
  save_motion(motion(), path);
  const std::string old_autosave = autosave_path();
  path_ = path;
  history_.mark_saved();
  std::error_code ec;
  fs::remove(old_autosave, ec);
  discard_autosave();
  last_autosaved_.clear();
}

fs::path MotionDocument::autosave_folder() {
  if (!autosave_folder_override().empty()) return autosave_folder_override();
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "sensegraph";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "sensegraph";
  return fs::temp_directory_path() / "sensegraph";
}

void MotionDocument::set_autosave_folder(fs::path folder) {
  autosave_folder_override() = std::move(folder);
}

std::string MotionDocument::autosave_path() const {
  if (!path_.empty()) return autosave_path_for(path_);
  std::string name = "new-";
  name += motion().name;
  name += ".autosave.json";
  return (autosave_folder() / name).string();
}

bool MotionDocument::autosave() {
  if (!dirty()) return false;
  std::string json = motion_to_json(motion());
  if (json == last_autosaved_) return false;
  const fs::path target(autosave_path());
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  write_file_atomically(target.string(), json);
  last_autosaved_ = std::move(json);
  return true;
}

void MotionDocument::discard_autosave() const {
  std::error_code ec;
  fs::remove(autosave_path(), ec);
}

std::optional<std::string> MotionDocument::recoverable_autosave(const std::string& path) {
  const std::string a = autosave_path_for(path);
  std::error_code ec;
  if (!fs::exists(a, ec)) return std::nullopt;
  if (!fs::exists(path, ec)) return a;
  const auto doc_time = fs::last_write_time(path, ec);
  if (ec) return a;
  const auto auto_time = fs::last_write_time(a, ec);
  if (ec) return std::nullopt;
  if (auto_time >= doc_time) return a;
  return std::nullopt;
}

MotionDocument MotionDocument::recover(const std::string& path,
                                       const std::vector<JointLimit>& limits) {
  const std::string a = autosave_path_for(path);
  Motion recovered = load_motion(a, limits);
  // Dirty on purpose: the recovered edits are not in the document's file yet. The history
  // starts at the saved document's state so that is_dirty() holds until the user saves.
  Motion on_disk = recovered;
  std::error_code ec;
  if (fs::exists(path, ec)) on_disk = load_motion(path, limits);
  MotionDocument doc(std::move(on_disk), limits, path);
  doc.history_.perform(std::make_unique<ReplaceMotion>(std::move(recovered), "Recover autosave"));
  return doc;
}

}  // namespace sg
