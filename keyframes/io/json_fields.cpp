#include "keyframes/io/json_fields.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "keyframes/io/input_error.h"
#include "keyframes/io/name_suggestion.h"
#include "keyframes/io/number_text.h"

namespace sg {

namespace {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

// "<prefix><name> " or "<prefix>" for a value without a name (a key of a motion, the file).
std::string subject(const JsonField& field) {
  return field.prefix() + (field.name().empty() ? "" : field.name() + " ");
}

}  // namespace

JsonInput::JsonInput(const JsonDocument& document)
    : root_(&document.root()), file_(document.file()), document_(&document) {}

JsonInput::JsonInput(const nlohmann::json& root, std::string file_label)
    : root_(&root), file_(std::move(file_label)), document_(nullptr) {}

int JsonInput::line_of(const Pointer& ptr) const {
  return document_ ? document_->line_of(ptr) : 0;
}

void JsonInput::fail(const Pointer& ptr, const std::string& reason) const {
  if (document_) document_->fail(ptr, reason);
  throw InputError(file_, 0, (ptr.empty() ? std::string() : ptr.to_string() + ": ") + reason);
}

bool NumberRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (min_open ? !(x > min) : !(x >= min)) return false;
  if (max_open ? !(x < max) : !(x <= max)) return false;
  return true;
}

std::string NumberRange::text() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string("in ") + (min_open ? "(" : "[") + shortest_text(min) + ", " +
           shortest_text(max) + (max_open ? ")" : "]");
  }
  if (has_min) return (min_open ? "> " : ">= ") + shortest_text(min);
  if (has_max) return (max_open ? "< " : "<= ") + shortest_text(max);
  return "finite";
}

std::string json_quoted(std::string_view text) {
  return Json(std::string(text)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string describe_json(const Json& value) {
  constexpr std::size_t kMaxShown = 40;
  std::string shown = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (shown.size() > kMaxShown) shown = shown.substr(0, kMaxShown) + "...";
  switch (value.type()) {
    case Json::value_t::object:
      return "an object";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::null:
      return "null";
    case Json::value_t::string:
      return "a string (" + shown + ")";
    case Json::value_t::boolean:
      return "a boolean (" + shown + ")";
    default:
      return "a number (" + shown + ")";
  }
}

// --- JsonField --------------------------------------------------------------------------------

JsonField::JsonField(const JsonInput& input, const Json& value, Pointer ptr, std::string name,
                     std::string prefix)
    : input_(&input),
      value_(&value),
      ptr_(std::move(ptr)),
      name_(std::move(name)),
      prefix_(std::move(prefix)) {}

JsonField JsonField::named(std::string name) const {
  JsonField out = *this;
  out.name_ = std::move(name);
  return out;
}

JsonField JsonField::with_prefix(std::string prefix) const {
  JsonField out = *this;
  out.prefix_ = std::move(prefix);
  return out;
}

void JsonField::fail(const std::string& reason) const {
  input_->fail(ptr_, prefix_ + reason);
}

void JsonField::fail_type(std::string_view expected) const {
  input_->fail(ptr_, subject(*this) + "must be " + std::string(expected) + ", not " +
                         describe_json(*value_));
}

double JsonField::number(const NumberRange& range) const {
  if (!value_->is_number()) fail_type("a number");
  const double x = value_->get<double>();
  // The parser already refuses literals beyond double range; JSON in memory may still hold
  // a NaN or an infinity.
  if (!std::isfinite(x)) input_->fail(ptr_, subject(*this) + "is not a finite number");
  if (!range.contains(x)) {
    input_->fail(ptr_, subject(*this) + "must be " + range.text() + ", is " + shortest_text(x));
  }
  return x;
}

std::int64_t JsonField::integer(std::int64_t min, std::int64_t max) const {
  if (!value_->is_number_integer()) fail_type("an integer");
  const std::string is = ", is " + value_->dump();
  // nlohmann keeps every non-negative integer as unsigned: beyond INT64_MAX it is too large.
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
    input_->fail(ptr_, subject(*this) + "must be <= " + std::to_string(max) + is);
  }
  const auto x = value_->get<std::int64_t>();
  if (x < min) input_->fail(ptr_, subject(*this) + "must be >= " + std::to_string(min) + is);
  if (x > max) input_->fail(ptr_, subject(*this) + "must be <= " + std::to_string(max) + is);
  return x;
}

std::uint64_t JsonField::unsigned_integer() const {
  if (!value_->is_number_integer()) fail_type("a non-negative integer");
  // Parsed non-negative integers are unsigned; JSON built in memory may hold signed ones.
  if (!value_->is_number_unsigned() && value_->get<std::int64_t>() < 0) {
    input_->fail(ptr_, subject(*this) + "must be >= 0, is " + value_->dump());
  }
  return value_->is_number_unsigned() ? value_->get<std::uint64_t>()
                                      : static_cast<std::uint64_t>(value_->get<std::int64_t>());
}

bool JsonField::boolean() const {
  if (!value_->is_boolean()) fail_type("true or false");
  return value_->get<bool>();
}

std::string JsonField::string() const {
  if (!value_->is_string()) fail_type("a string");
  return value_->get<std::string>();
}

std::string JsonField::non_empty_string() const {
  std::string s = string();
  if (s.empty()) input_->fail(ptr_, subject(*this) + "must not be empty");
  return s;
}

JsonObject JsonField::object(std::string_view expected) const {
  if (!value_->is_object()) fail_type(expected);
  return JsonObject(*this);
}

JsonArray JsonField::array(std::string_view expected) const {
  if (!value_->is_array()) fail_type(expected);
  return JsonArray(*this);
}

// --- JsonObject -------------------------------------------------------------------------------

JsonObject::JsonObject(JsonField self) : self_(std::move(self)) {}

JsonObject JsonObject::in(std::string where) const {
  JsonObject out = *this;
  out.where_ = std::move(where);
  return out;
}

JsonObject JsonObject::with_prefix(std::string prefix) const {
  JsonObject out = *this;
  out.self_ = self_.with_prefix(std::move(prefix));
  return out;
}

JsonField JsonObject::member(std::string_view name, const Json& value) const {
  return JsonField(self_.input(), value, self_.pointer() / std::string(name), json_quoted(name),
                   self_.prefix());
}

bool JsonObject::has(std::string_view name) const {
  return self_.json().contains(name);
}

std::optional<JsonField> JsonObject::find(std::string_view name) const {
  const auto it = self_.json().find(name);
  if (it == self_.json().end()) return std::nullopt;
  return member(name, *it);
}

JsonField JsonObject::get(std::string_view name) const {
  if (auto field = find(name)) return *field;
  self_.fail(json_quoted(name) + " is missing" + where_);
}

std::vector<JsonField> JsonObject::members() const {
  std::vector<JsonField> out;
  std::vector<int> lines;
  for (const auto& [name, value] : self_.json().items()) {
    out.push_back(member(name, value));
    lines.push_back(out.back().line());
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return lines[a] < lines[b]; });
  std::vector<JsonField> sorted;
  sorted.reserve(out.size());
  for (const std::size_t i : order) sorted.push_back(std::move(out[i]));
  return sorted;
}

void JsonObject::allow_only(const std::vector<std::string>& fields) const {
  const auto known = [&](const std::string& name) {
    return std::find(fields.begin(), fields.end(), name) != fields.end();
  };
  // The usual case, every member known, costs no line look-ups.
  bool all_known = true;
  for (auto it = self_.json().begin(); it != self_.json().end(); ++it) {
    all_known = all_known && known(it.key());
  }
  if (all_known) return;
  for (const JsonField& field : members()) {
    const std::string name = field.pointer().back();
    if (!known(name)) {
      field.fail("unknown field " + json_quoted(name) + where_ + did_you_mean(name, fields));
    }
  }
}

double JsonObject::number_or(std::string_view name, double absent, const NumberRange& range) const {
  const auto field = find(name);
  return field ? field->number(range) : absent;
}

bool JsonObject::boolean_or(std::string_view name, bool absent) const {
  const auto field = find(name);
  return field ? field->boolean() : absent;
}

std::string JsonObject::string_or(std::string_view name, std::string absent) const {
  const auto field = find(name);
  return field ? field->string() : absent;
}

// --- JsonArray --------------------------------------------------------------------------------

JsonArray::JsonArray(JsonField self) : self_(std::move(self)) {}

JsonField JsonArray::operator[](std::size_t i) const {
  return JsonField(self_.input(), self_.json()[i], self_.pointer() / i,
                   self_.name() + "[" + std::to_string(i) + "]", self_.prefix());
}

void JsonArray::expect_size(std::size_t count, const std::string& expected) const {
  if (size() == count) return;
  const std::string n = std::to_string(size());
  if (expected.empty()) {
    fail(self_.name() + " must have " + std::to_string(count) + " values, has " + n);
  }
  fail(self_.name() + " has " + n + " values but " + expected);
}

std::vector<double> JsonArray::numbers(const NumberRange& range) const {
  std::vector<double> out;
  out.reserve(size());
  // Fields are made only for a value that fails: graph files hold a few hundred thousand.
  for (std::size_t i = 0; i < size(); ++i) {
    const Json& v = self_.json()[i];
    const double x = v.is_number() ? v.get<double>() : 0.0;
    if (!v.is_number() || !range.contains(x)) (*this)[i].number(range);
    out.push_back(x);
  }
  return out;
}

std::vector<std::string> JsonArray::strings() const {
  std::vector<std::string> out;
  out.reserve(size());
  for (std::size_t i = 0; i < size(); ++i) out.push_back((*this)[i].string());
  return out;
}

std::vector<std::string> JsonArray::distinct_names() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < size(); ++i) {
    const JsonField entry = (*this)[i];
    std::string name = entry.non_empty_string();
    if (!seen.insert(name).second) {
      entry.fail("duplicate name " + json_quoted(name) + " in " + self_.name());
    }
    out.push_back(std::move(name));
  }
  return out;
}

// --- files ------------------------------------------------------------------------------------

JsonObject json_root_object(const JsonInput& input, std::string_view kind) {
  const JsonField root(input, input.root(), Pointer(), "", "");
  if (!input.root().is_object()) {
    root.fail("a " + std::string(kind) + " file must be a JSON object, not " +
              describe_json(input.root()));
  }
  return JsonObject(root);
}

std::int64_t check_json_format(const JsonObject& root, std::string_view kind,
                               std::string_view format, std::int64_t newest_version) {
  const std::string not_ours = "not a sensegraph " + std::string(kind) + " file: ";
  const auto format_field = root.find("format");
  if (!format_field) {
    root.fail(not_ours + "\"format\" is missing (expected \"format\": " + json_quoted(format) +
              ")");
  }
  const Json& f = format_field->json();
  if (!f.is_string() || f.get<std::string>() != format) {
    format_field->fail(not_ours + "\"format\" is " +
                       (f.is_string() ? json_quoted(f.get<std::string>()) : describe_json(f)) +
                       ", expected " + json_quoted(format));
  }
  const std::string newest = std::to_string(newest_version);
  const auto version = root.find("version");
  if (!version) root.fail("\"version\" is missing (this sensegraph reads version " + newest + ")");
  const Json& v = version->json();
  if (!v.is_number_integer()) version->fail_type("an integer");
  // A parsed non-negative integer is unsigned in nlohmann, one built in memory may be signed.
  const bool negative = !v.is_number_unsigned() && v.get<std::int64_t>() < 0;
  if (negative || v.get<std::uint64_t>() < 1) {
    version->fail("unsupported format version " + v.dump() + " (this sensegraph reads version " +
                  newest + ")");
  }
  if (v.get<std::uint64_t>() > static_cast<std::uint64_t>(newest_version)) {
    version->fail("format version " + v.dump() + " is newer than this sensegraph reads (version " +
                  newest + "); update sensegraph to read this file");
  }
  return static_cast<std::int64_t>(v.get<std::uint64_t>());
}

}  // namespace sg
