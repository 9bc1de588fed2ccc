#include "keyframes/io/json_document.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <vector>

#include "keyframes/io/input_error.h"
#include "keyframes/io/input_file.h"

namespace sg {

namespace {

// Motion files nest four levels deep. The pointers recorded for a value grow with its depth,
// so a pathological file of nothing but '[' would cost memory quadratic in its size.
constexpr std::size_t kMaxDepth = 512;

bool is_json_whitespace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool starts_with_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF";
}

// 1-based column of the byte at offset, counted in characters (UTF-8 code points) so that it
// matches what a text editor shows.
int column_of_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line_start = 0;
  if (offset > 0) {
    const std::size_t newline = text.rfind('\n', offset - 1);
    if (newline != std::string_view::npos) line_start = newline + 1;
  }
  int column = 1;
  for (std::size_t i = line_start; i < offset; ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte & 0xC0) != 0x80) ++column;  // continuation bytes belong to the previous character
  }
  return column;
}

// nlohmann's what() reads "[json.exception.parse_error.101] parse error at line 1, column 7:
// syntax error while parsing value - invalid literal; last read: 'N'". The part after " - " is
// the useful reason; the position is recomputed by the caller from the byte offset.
std::string short_parse_reason(const std::string& what) {
  const std::size_t dash = what.find(" - ");
  if (dash != std::string::npos) return what.substr(dash + 3);
  const std::size_t colon = what.find(": ");
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

// Escapes one reference token the way nlohmann::json::json_pointer::to_string() does.
std::string escape_pointer_token(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

// Records the line of every value of a text that nlohmann has already parsed (or, after a
// number overflow, whose prefix up to the bad number it has accepted). Because the text is
// known to be well formed, the scanner only has to find token boundaries. It keeps its own
// stack instead of recursing, and refuses nesting beyond kMaxDepth.
class LineScanner {
 public:
  LineScanner(std::string_view text, const std::string& file_label)
      : text_(text), file_label_(file_label) {}

  // Fills lines with json_pointer string -> line. Throws InputError for a duplicated object
  // key, which nlohmann silently resolves to the last value.
  void record_lines(std::unordered_map<std::string, int>& lines) {
    lines_ = &lines;
    scan([](std::string_view) { return false; });
  }

  // Position of the first number literal that does not fit in a double, as a byte offset.
  std::size_t find_overflowing_number() {
    std::unordered_map<std::string, int> ignored;
    lines_ = &ignored;
    std::size_t found = text_.size();
    scan([&](std::string_view literal) {
      const std::string copy(literal);
      if (!std::isfinite(std::strtod(copy.c_str(), nullptr))) {
        found = static_cast<std::size_t>(literal.data() - text_.data());
        return true;
      }
      return false;
    });
    return found;
  }

 private:
  struct Frame {
    Frame(bool object, std::string container_pointer)
        : is_object(object), pointer(std::move(container_pointer)) {}
    bool is_object;
    std::string pointer;
    std::size_t next_index = 0;
    std::unordered_map<std::string, int> key_lines;  // for duplicate detection
  };

  // Walks the text; stop(literal) is asked about each scalar literal and ends the scan early
  // when it returns true.
  template <class StopAt>
  void scan(StopAt stop) {
    pos_ = starts_with_bom(text_) ? 3 : 0;
    line_ = 1;
    std::vector<Frame> stack;
    std::string pointer;     // pointer of the value about to start
    bool is_member = false;  // its line was already recorded at its key
    while (true) {
      skip_whitespace();
      if (pos_ >= text_.size()) return;
      if (!is_member) (*lines_)[pointer] = line_;
      const char c = text_[pos_];
      bool value_done = false;
      if (c == '{' || c == '[') {
        if (stack.size() == kMaxDepth) {
          throw InputError(file_label_, line_,
                           "nested more than " + std::to_string(kMaxDepth) + " levels deep");
        }
        ++pos_;
        stack.emplace_back(c == '{', pointer);
        skip_whitespace();
        if (pos_ < text_.size() && (text_[pos_] == '}' || text_[pos_] == ']')) {
          ++pos_;
          stack.pop_back();
          value_done = true;
        } else if (c == '{') {
          pointer = read_member_key(stack.back());
          is_member = true;
        } else {
          pointer = stack.back().pointer + "/0";
          stack.back().next_index = 1;
          is_member = false;
        }
      } else if (c == '"') {
        skip_string();
        value_done = true;
      } else {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !is_json_whitespace(text_[pos_]) && text_[pos_] != ',' &&
               text_[pos_] != ']' && text_[pos_] != '}') {
          ++pos_;
        }
        if (stop(text_.substr(start, pos_ - start))) return;
        value_done = true;
      }
      if (!value_done) continue;
      // After a complete value: close containers until one continues with ','.
      while (true) {
        if (stack.empty()) return;
        skip_whitespace();
        if (pos_ >= text_.size()) return;
        const char next = text_[pos_++];
        if (next == ',') {
          Frame& frame = stack.back();
          if (frame.is_object) {
            pointer = read_member_key(frame);
            is_member = true;
          } else {
            pointer = frame.pointer + "/" + std::to_string(frame.next_index++);
            is_member = false;
          }
          break;
        }
        stack.pop_back();  // '}' or ']'
      }
    }
  }

  // Reads `"key" :` and returns the member's pointer, recording the key's line.
  std::string read_member_key(Frame& frame) {
    skip_whitespace();
    const int key_line = line_;
    const std::size_t start = pos_;
    skip_string();
    const std::string key = decode_string(text_.substr(start, pos_ - start));
    skip_whitespace();
    ++pos_;  // ':'
    const auto [previous, inserted] = frame.key_lines.emplace(key, key_line);
    if (!inserted) {
      throw InputError(file_label_, key_line,
                       "duplicate key " + nlohmann::json(key).dump() + " (first at line " +
                           std::to_string(previous->second) + ")");
    }
    std::string pointer = frame.pointer + "/" + escape_pointer_token(key);
    (*lines_)[pointer] = key_line;
    return pointer;
  }

  static std::string decode_string(std::string_view literal) {
    if (literal.find('\\') == std::string_view::npos) {
      return std::string(literal.substr(1, literal.size() - 2));
    }
    return nlohmann::json::parse(literal).get<std::string>();
  }

  void skip_string() {
    ++pos_;  // opening quote
    while (pos_ < text_.size() && text_[pos_] != '"') {
      pos_ += text_[pos_] == '\\' ? 2 : 1;
    }
    ++pos_;  // closing quote (strings cannot contain raw newlines)
  }

  void skip_whitespace() {
    while (pos_ < text_.size() && is_json_whitespace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  const std::string& file_label_;
  std::unordered_map<std::string, int>* lines_ = nullptr;
  std::size_t pos_ = 0;
  int line_ = 1;
};

[[noreturn]] void throw_malformed(std::string_view text, const std::string& file_label,
                                  std::size_t offset, const std::string& reason) {
  throw InputError(file_label, line_of_offset(text, offset),
                   "malformed JSON: " + reason + " (column " +
                       std::to_string(column_of_offset(text, offset)) + ")");
}

}  // namespace

int line_of_offset(std::string_view text, std::size_t offset) {
  const std::string_view before = text.substr(0, std::min(offset, text.size()));
  return 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
}

JsonDocument JsonDocument::parse(std::string_view text, const std::string& file_label) {
  std::string_view body = starts_with_bom(text) ? text.substr(3) : text;
  if (std::all_of(body.begin(), body.end(), is_json_whitespace)) {
    throw InputError(file_label, 1, "empty file");
  }
  JsonDocument doc;
  doc.file_ = file_label;
  try {
    doc.root_ = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points at the last character read; n + 1 means end of input.
    throw_malformed(text, file_label, e.byte == 0 ? 0 : e.byte - 1, short_parse_reason(e.what()));
  } catch (const nlohmann::json::out_of_range&) {
    // The only range error the parser raises: a number literal beyond double (1e999). It
    // carries no position, so find the literal ourselves.
    const std::size_t offset = LineScanner(text, file_label).find_overflowing_number();
    std::size_t end = offset;
    while (end < text.size() && !is_json_whitespace(text[end]) && text[end] != ',' &&
           text[end] != ']' && text[end] != '}') {
      ++end;
    }
    throw_malformed(text, file_label, offset,
                    "number " + std::string(text.substr(offset, end - offset)) +
                        " is out of range for a double");
  }
  LineScanner(text, file_label).record_lines(doc.lines_);
  return doc;
}

JsonDocument JsonDocument::load_file(const std::string& path) {
  return parse(read_input_file(path), path);
}

int JsonDocument::line_of(const nlohmann::json::json_pointer& ptr) const {
  nlohmann::json::json_pointer current = ptr;
  while (true) {
    const auto it = lines_.find(current.to_string());
    if (it != lines_.end()) return it->second;
    if (current.empty()) return 1;
    current = current.parent_pointer();
  }
}

void JsonDocument::fail(const nlohmann::json::json_pointer& ptr, const std::string& reason) const {
  throw InputError(file_, line_of(ptr), reason);
}

}  // namespace sg
