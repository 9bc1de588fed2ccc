// Reading the fields of a JSON file, for every loader of sensegraph (motions, graphs, the robot
// side file, results.json, settings): typed getters that check finiteness and ranges, rejection
// of unknown fields with "did you mean", the "format"/"version" check, and one message style,
// `file:line: reason` through InputError, with the line of the offending value.
//
// The messages read, for a field named "period" (prefix: the context, e.g. "key 3: "):
//   "period" must be a number, not a string ("1.5")
//   "period" must be > 0, is -1
//   "period" is missing                     (at the line of the object; + where, " in \"x\"")
//   unknown field "peroid" (did you mean "period"?)
//   not a sensegraph motion file: "format" is "sensegraph-graph", expected "sensegraph-motion"
//   format version 2 is newer than this sensegraph reads (version 1); update sensegraph ...
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "keyframes/io/json_document.h"

namespace sg {

class JsonObject;
class JsonArray;

// Where values come from: a parsed file (every message has the value's line) or JSON still in
// memory (no lines: the message names the value's JSON pointer instead).
class JsonInput {
 public:
  explicit JsonInput(const JsonDocument& document);
  JsonInput(const nlohmann::json& root, std::string file_label);

  const nlohmann::json& root() const { return *root_; }
  const std::string& file() const { return file_; }
  // 1-based line of the value at ptr; 0 without a document.
  int line_of(const nlohmann::json::json_pointer& ptr) const;
  // Throws InputError(file, line of ptr, reason).
  [[noreturn]] void fail(const nlohmann::json::json_pointer& ptr, const std::string& reason) const;

 private:
  const nlohmann::json* root_;
  std::string file_;
  const JsonDocument* document_;
};

// What a number may be: finite always, and within [min, max] (or open ends).
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: min itself is not allowed
  bool max_open = false;

  static NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static NumberRange non_negative() { return {0.0}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi}; }
  static NumberRange open(double lo, double hi) { return {lo, hi, true, true}; }

  bool contains(double x) const;
  // "> 0", ">= 0", "in [0, 100]", "in (0, 1e+06)"
  std::string text() const;
};

// A JSON name in quotes and escapes ("l_knee", "a\u0001b"), so that a control character in a
// name from the file cannot break the one-line message.
std::string json_quoted(std::string_view text);
// "a string (\"zero\")", "an object", "a number (3)", ... for "must be X, not ...".
std::string describe_json(const nlohmann::json& value);

// One value of the input: what it is, where it is, and how messages name it.
class JsonField {
 public:
  JsonField(const JsonInput& input, const nlohmann::json& value, nlohmann::json::json_pointer ptr,
            std::string name, std::string prefix);

  const nlohmann::json& json() const { return *value_; }
  const nlohmann::json::json_pointer& pointer() const { return ptr_; }
  const JsonInput& input() const { return *input_; }
  // How messages name it: "\"period\"", "\"angles\"[2]", "node 3", or "" for the whole file.
  const std::string& name() const { return name_; }
  // Put before every message about it and the values inside it: "key 3: ", or "".
  const std::string& prefix() const { return prefix_; }
  int line() const { return input_->line_of(ptr_); }

  JsonField named(std::string name) const;
  JsonField with_prefix(std::string prefix) const;

  // Throws InputError(file, line(), prefix() + reason).
  [[noreturn]] void fail(const std::string& reason) const;
  // "<prefix><name> must be <expected>, not <what it is>".
  [[noreturn]] void fail_type(std::string_view expected) const;

  // A finite number in range: "<name> must be > 0, is -1".
  double number(const NumberRange& range = {}) const;
  // An integer (no fraction, no exponent) in [min, max].
  std::int64_t integer(std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t max = std::numeric_limits<std::int64_t>::max()) const;
  // A non-negative integer, all of 64 bits (seeds).
  std::uint64_t unsigned_integer() const;
  bool boolean() const;  // "must be true or false"
  std::string string() const;
  // A string that is not empty: "<name> must not be empty".
  std::string non_empty_string() const;
  // expected: what the message says it must be ("an object", "an object of joint angles").
  JsonObject object(std::string_view expected = "an object") const;
  JsonArray array(std::string_view expected = "an array") const;

 private:
  const JsonInput* input_;
  const nlohmann::json* value_;
  nlohmann::json::json_pointer ptr_;
  std::string name_;
  std::string prefix_;
};

// An object of the input, with its members read by name.
class JsonObject {
 public:
  explicit JsonObject(JsonField self);

  const JsonField& self() const { return self_; }
  std::size_t size() const { return self_.json().size(); }

  // Named in messages about missing and unknown members: " in \"metadata\"".
  JsonObject in(std::string where) const;
  // The prefix passed on to the members (and used for messages about the object itself).
  JsonObject with_prefix(std::string prefix) const;

  bool has(std::string_view name) const;
  std::optional<JsonField> find(std::string_view name) const;
  // A member that must be there: "<prefix>\"name\" is missing<where>" at the object's line.
  JsonField get(std::string_view name) const;
  // The members in the order of the file (nlohmann sorts them by name), so that the first
  // problem reported is the first one a reader of the file meets.
  std::vector<JsonField> members() const;

  // "<prefix>unknown field \"x\"<where> (did you mean \"y\"?)", for the first unknown member
  // in file order.
  void allow_only(const std::vector<std::string>& fields) const;

  // Shorthands for optional members: the value when present, otherwise `absent`.
  double number_or(std::string_view name, double absent, const NumberRange& range = {}) const;
  bool boolean_or(std::string_view name, bool absent) const;
  std::string string_or(std::string_view name, std::string absent) const;

  [[noreturn]] void fail(const std::string& reason) const { self_.fail(reason); }

 private:
  JsonField member(std::string_view name, const nlohmann::json& value) const;

  JsonField self_;
  std::string where_;
};

// An array of the input; its elements are named "<array name>[i]".
class JsonArray {
 public:
  explicit JsonArray(JsonField self);

  const JsonField& self() const { return self_; }
  std::size_t size() const { return self_.json().size(); }
  bool empty() const { return self_.json().empty(); }
  JsonField operator[](std::size_t i) const;

  // Exactly `count` elements, else "<name> has N values but <expected>" (e.g. "the graph has
  // 3 joints"); empty `expected`: "<name> must have <count> values, has N".
  void expect_size(std::size_t count, const std::string& expected = "") const;
  std::vector<double> numbers(const NumberRange& range = {}) const;
  std::vector<std::string> strings() const;
  // Non-empty and distinct: "duplicate name \"knee\" in \"joint_names\"".
  std::vector<std::string> distinct_names() const;

  [[noreturn]] void fail(const std::string& reason) const { self_.fail(reason); }

 private:
  JsonField self_;
};

// The root of a file of the given kind ("motion", "graph", "robot side"), which must be an
// object: "a motion file must be a JSON object, not an array".
JsonObject json_root_object(const JsonInput& input, std::string_view kind);

// The "format" and "version" every sensegraph file starts with:
//   not a sensegraph <kind> file: "format" is missing (expected "format": "<format>")
//   not a sensegraph <kind> file: "format" is "x", expected "<format>"
//   "version" is missing (this sensegraph reads version N)
//   "version" must be an integer, not ...
//   unsupported format version 0 (this sensegraph reads version N)
//   format version M is newer than this sensegraph reads (version N); update sensegraph ...
// Returns the version (1..newest).
std::int64_t check_json_format(const JsonObject& root, std::string_view kind,
                               std::string_view format, std::int64_t newest_version);

}  // namespace sg
