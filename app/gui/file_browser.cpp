#include "app/gui/file_browser.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>

namespace sg {

namespace fs = std::filesystem;

const char* to_string(FileKind kind) {
  switch (kind) {
    case FileKind::Any:
      return "all files";
    case FileKind::Motion:
      return "motions";
    case FileKind::Graph:
      return "graphs";
    case FileKind::MotionOrGraph:
      return "motions and graphs";
    case FileKind::Robot:
      return "robots (URDF)";
    case FileKind::Other:
      return "other files";
  }
  return "?";
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The "format" a sensegraph JSON file starts with, from its first 4 KiB.
FileKind json_kind(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t at = head.find("\"format\"");
  if (at == std::string::npos) return FileKind::Other;
  const std::size_t value = head.find('"', head.find(':', at));
  if (value == std::string::npos) return FileKind::Other;
  const std::string rest = head.substr(value + 1, 24);
  if (rest.rfind("sensegraph-motion\"", 0) == 0) return FileKind::Motion;
  if (rest.rfind("sensegraph-graph\"", 0) == 0) return FileKind::Graph;
  return FileKind::Other;
}

bool before(const BrowserEntry& a, const BrowserEntry& b) {
  if (a.name == "..") return b.name != "..";
  if (b.name == "..") return false;
  if (a.folder != b.folder) return a.folder;
  const std::string la = lower(a.name), lb = lower(b.name);
  return la != lb ? la < lb : a.name < b.name;
}

}  // namespace

bool shows(FileKind filter, FileKind kind) {
  if (filter == FileKind::Any) return true;
  if (filter == FileKind::MotionOrGraph) return kind == FileKind::Motion || kind == FileKind::Graph;
  return kind == filter;
}

FileKind file_kind(const fs::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".urdf") return FileKind::Robot;
  if (ext == ".json") return json_kind(path);
  if (ext == ".motion" || ext == ".csv")
    return FileKind::Motion;  // imported (motion_interchange.h)
  return FileKind::Other;
}

FileBrowser::FileBrowser(fs::path folder, FileKind filter) : filter_(filter) {
  std::error_code ec;
  folder_ = fs::absolute(folder, ec).lexically_normal();
  if (folder_.has_filename() == false && folder_ != folder_.root_path())
    folder_ = folder_.parent_path();  // "a/b/" -> "a/b"
  refresh();
}

void FileBrowser::set_filter(FileKind filter) {
  filter_ = filter;
  refresh();
}

void FileBrowser::refresh() {
  entries_.clear();
  error_.clear();
  if (folder_ != folder_.root_path()) entries_.push_back({"..", true, FileKind::Other, 0});
  std::error_code ec;
  fs::directory_iterator it(folder_, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    error_ = folder_.string() + ": " + ec.message();
  } else {
    for (const fs::directory_entry& e : it) {
      const std::string name = e.path().filename().string();
      if (name.empty() || name[0] == '.') continue;
      std::error_code entry_ec;
      if (e.is_directory(entry_ec)) {
        entries_.push_back({name, true, FileKind::Other, 0});
        continue;
      }
      if (!e.is_regular_file(entry_ec)) continue;
      const FileKind kind = file_kind(e.path());
      if (!shows(filter_, kind)) continue;
      entries_.push_back({name, false, kind, e.file_size(entry_ec)});
    }
  }
  std::sort(entries_.begin(), entries_.end(), before);
  selected_ = 0;
}

std::optional<fs::path> FileBrowser::activate(std::size_t index) {
  if (index >= entries_.size()) return std::nullopt;
  const BrowserEntry e = entries_[index];
  if (e.name == "..") {
    up();
    return std::nullopt;
  }
  if (e.folder) {
    folder_ /= e.name;
    refresh();
    return std::nullopt;
  }
  return folder_ / e.name;
}

void FileBrowser::up() {
  if (folder_ == folder_.root_path()) return;
  const std::string left = folder_.filename().string();
  folder_ = folder_.parent_path();
  refresh();
  // The folder just left stays selected, as in every file manager.
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].folder && entries_[i].name == left) selected_ = i;
}

std::optional<fs::path> FileBrowser::go_to(const std::string& typed) {
  if (typed.empty()) return std::nullopt;
  fs::path p = typed;
  if (typed == "~" || typed.rfind("~/", 0) == 0) {
    if (const char* home = std::getenv("HOME"))
      p = fs::path(home) / typed.substr(typed.size() > 1 ? 2 : 1);
  }
  if (p.is_relative()) p = folder_ / p;
  p = p.lexically_normal();
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    folder_ = p.has_filename() || p == p.root_path() ? p : p.parent_path();
    refresh();
    return std::nullopt;
  }
  return p;
}

std::optional<std::size_t> FileBrowser::selected() const {
  if (entries_.empty()) return std::nullopt;
  return std::min(selected_, entries_.size() - 1);
}

void FileBrowser::select(std::size_t index) {
  selected_ = index;
}

void FileBrowser::move_selection(int delta) {
  if (entries_.empty()) return;
  const long last = static_cast<long>(entries_.size()) - 1;
  const long at = static_cast<long>(*selected()) + delta;
  selected_ = static_cast<std::size_t>(std::clamp(at, 0L, last));
}

std::optional<fs::path> FileBrowser::selected_path() const {
  const auto s = selected();
  if (!s || entries_[*s].name == "..") return std::nullopt;
  return folder_ / entries_[*s].name;
}

}  // namespace sg
