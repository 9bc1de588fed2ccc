// A parsed JSON file that still knows where each value came from, so that a loader can say
// "crawl.json:17: unknown joint 'l_knee_x'" rather than only "unknown joint". nlohmann::json
// 3.11 (Debian 12) keeps no source positions, so a small scan of the same text records the
// line of every value, keyed by its JSON pointer.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <unordered_map>

namespace sg {

class JsonDocument {
 public:
  // Parses text; a syntax error throws InputError(file_label, line, reason) with the line
  // (and column in the reason) of the offending byte. Also rejected that way: empty text, a
  // number beyond double range, a duplicate key in an object, nesting deeper than 512 levels.
  static JsonDocument parse(std::string_view text, const std::string& file_label);
  // Reads (read_input_file: at most kMaxInputFileBytes) and parses a file; an unreadable or
  // oversized file throws InputError(path, 0, reason).
  static JsonDocument load_file(const std::string& path);

  const nlohmann::json& root() const { return root_; }
  const std::string& file() const { return file_; }

  // 1-based line where the value at ptr starts (for an object member: the line of its key).
  // Falls back to the nearest recorded ancestor, and to 1 for the root.
  int line_of(const nlohmann::json::json_pointer& ptr) const;

  // Throws InputError(file(), line_of(ptr), reason).
  [[noreturn]] void fail(const nlohmann::json::json_pointer& ptr, const std::string& reason) const;

 private:
  nlohmann::json root_;
  std::string file_;
  std::unordered_map<std::string, int> lines_;  // json_pointer.to_string() -> line
};

// 1-based line of the byte at offset in text.
int line_of_offset(std::string_view text, std::size_t offset);

}  // namespace sg
