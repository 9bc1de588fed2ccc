#include "core/robot/resource_path.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <optional>

namespace sg {

namespace {

namespace fs = std::filesystem;

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The <name> of a folder's package.xml; empty when it has none (or it cannot be read).
std::string package_xml_name(const fs::path& dir) {
  const fs::path xml = dir / "package.xml";
  if (!is_file(xml)) return "";
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(xml.c_str()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* package = doc.FirstChildElement("package");
  const tinyxml2::XMLElement* name = package ? package->FirstChildElement("name") : nullptr;
  const char* text = name ? name->GetText() : nullptr;
  std::string out = text ? text : "";
  out.erase(0, out.find_first_not_of(" \t\r\n"));
  out.erase(out.find_last_not_of(" \t\r\n") + 1);
  return out;
}

// Is `dir` the package `name`? By its package.xml when it has one, else by its folder name.
bool is_package(const fs::path& dir, const std::string& name) {
  if (!is_dir(dir)) return false;
  const std::string declared = package_xml_name(dir);
  if (!declared.empty()) return declared == name;
  return dir.filename() == name;
}

// `root` itself or its child folder `name`.
std::optional<fs::path> package_at(const fs::path& root, const std::string& name) {
  if (is_package(root, name)) return root;
  if (is_package(root / name, name)) return root / name;
  return std::nullopt;
}

// A package.xml naming `name` anywhere below `root`, as rospack crawls a ROS_PACKAGE_PATH
// entry: not below another package, not into hidden folders, at most kMaxDepth levels and
// kMaxFolders folders (a path entry such as / must not walk the whole disk).
std::optional<fs::path> crawl_for_package(const fs::path& root, const std::string& name) {
  constexpr int kMaxDepth = 6;
  constexpr int kMaxFolders = 20000;
  std::vector<std::pair<fs::path, int>> stack{{root, 0}};
  int visited = 0;
  while (!stack.empty() && visited < kMaxFolders) {
    const auto [dir, depth] = stack.back();
    stack.pop_back();
    ++visited;
    const std::string declared = package_xml_name(dir);
    if (!declared.empty()) {
      if (declared == name) return dir;
      continue;
    }
    if (depth >= kMaxDepth) continue;
    std::error_code ec;
    std::vector<fs::path> children;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path child = it->path();
      if (child.filename().string().starts_with(".")) continue;
      if (is_dir(child)) children.push_back(child);
    }
    // Sorted, reversed onto the stack: the crawl visits folders in name order.
    std::sort(children.rbegin(), children.rend());
    for (const fs::path& c : children) stack.push_back({c, depth + 1});
  }
  return std::nullopt;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The file itself, or the one file of its folder whose name differs only in case (robots
// exported on Windows or macOS write "foot.STL" for foot.stl).
ResolvedResource existing_file(const fs::path& path, const std::string& shown) {
  if (is_file(path)) return {path.string(), ""};
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string wanted = lower(path.filename().string());
  std::vector<fs::path> matches;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (lower(it->path().filename().string()) == wanted && is_file(it->path()))
      matches.push_back(it->path());
  }
  if (matches.size() == 1) {
    return {matches[0].string(), "mesh file '" + shown + "' found as '" +
                                     matches[0].filename().string() + "' (the case differs)"};
  }
  throw ResourceNotFound("mesh file '" + shown + "' not found (looked for " + path.string() + ")");
}

ResolvedResource resolve_package(const std::string& rest, const ResourceSearch& search,
                                 const std::string& uri) {
  const size_t slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  if (name.empty() || inside.empty())
    throw ResourceNotFound("'" + uri + "' is not of the form package://PACKAGE/PATH");
  std::vector<std::string> searched;
  std::optional<fs::path> found;
  std::error_code ec;
  fs::path dir = fs::absolute(search.robot_dir.empty() ? fs::path(".") : search.robot_dir, ec);
  for (; !ec && !found; dir = dir.parent_path()) {
    searched.push_back(dir.string());
    found = package_at(dir, name);
    if (dir == dir.root_path()) break;
  }
  for (size_t i = 0; i < search.package_path.size() && !found; ++i) {
    const fs::path root = search.package_path[i];
    searched.push_back(root.string());
    found = package_at(root, name);
    if (!found && is_dir(root)) found = crawl_for_package(root, name);
  }
  if (!found) {
    std::string list;
    for (const std::string& s : searched) {
      if (!list.empty()) list += ", ";
      list += s;
    }
    throw ResourceNotFound("package '" + name + "' not found (searched: " + list + ")");
  }
  return existing_file(*found / inside, uri);
}

}  // namespace

ResolvedResource resolve_resource(const std::string& uri, const ResourceSearch& search) {
  if (uri.empty()) throw ResourceNotFound("mesh without a filename");
  if (uri.starts_with("package://")) return resolve_package(uri.substr(10), search, uri);
  std::string path = uri;
  if (path.starts_with("file://"))
    path = path.substr(7);
  else if (path.find("://") != std::string::npos)
    throw ResourceNotFound("'" + uri + "': only package://, file:// and plain paths are read");
  fs::path p(path);
  if (p.is_relative() && !search.robot_dir.empty()) p = search.robot_dir / p;
  return existing_file(p, uri);
}

std::vector<std::string> ros_package_path() {
  std::vector<std::string> out;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return out;
  std::string all = env;
  size_t start = 0;
  while (start <= all.size()) {
    const size_t colon = std::min(all.find(':', start), all.size());
    if (colon > start) out.push_back(all.substr(start, colon - start));
    start = colon + 1;
  }
  return out;
}

}  // namespace sg
