// The one JSON field reader all loaders use (keyframes/io/json_fields.h): its typed getters,
// range checks, unknown fields, format/version check and the message style, file:line: reason.
#include "keyframes/io/json_fields.h"

#include <gtest/gtest.h>

#include <functional>

#include "keyframes/io/input_error.h"

namespace sg {
namespace {

// Runs read on the document of text and expects InputError("f.json", line, reason).
void expect_error(const std::string& text, int line, const std::string& reason,
                  const std::function<void(const JsonObject&)>& read) {
  const JsonDocument doc = JsonDocument::parse(text, "f.json");
  const JsonInput input(doc);
  try {
    read(json_root_object(input, "test"));
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "f.json");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.reason(), reason) << e.what();
  }
}

TEST(JsonFields, TypedGettersReadTheirValues) {
  const JsonDocument doc = JsonDocument::parse(
      R"({"x": 1.5, "n": -3, "big": 18446744073709551615, "b": true, "s": "hi",
          "a": [1, 2], "names": ["p", "q"], "o": {"y": 2}})",
      "f.json");
  const JsonInput input(doc);
  const JsonObject root = json_root_object(input, "test");
  EXPECT_EQ(root.get("x").number(), 1.5);
  EXPECT_EQ(root.get("n").integer(), -3);
  EXPECT_EQ(root.get("big").unsigned_integer(), 18446744073709551615u);
  EXPECT_TRUE(root.get("b").boolean());
  EXPECT_EQ(root.get("s").string(), "hi");
  EXPECT_EQ(root.get("a").array().numbers(), (std::vector<double>{1, 2}));
  EXPECT_EQ(root.get("names").array().distinct_names(), (std::vector<std::string>{"p", "q"}));
  EXPECT_EQ(root.get("o").object().get("y").number(), 2.0);
  EXPECT_EQ(root.number_or("absent", 7.0), 7.0);
  EXPECT_EQ(root.string_or("s", "x"), "hi");
  EXPECT_FALSE(root.boolean_or("absent", false));
  EXPECT_TRUE(root.has("o"));
  EXPECT_FALSE(root.find("absent").has_value());
}

TEST(JsonFields, WrongTypesNameTheFieldWhatItMustBeAndWhatItIs) {
  const auto number = [](const JsonObject& o) { o.get("x").number(); };
  expect_error("{\n\"x\": \"1.5\"}", 2, "\"x\" must be a number, not a string (\"1.5\")", number);
  expect_error("{\n\"x\": null}", 2, "\"x\" must be a number, not null", number);
  expect_error("{\n\"x\": [1]}", 2, "\"x\" must be a number, not an array", number);
  expect_error("{\n\"x\": {}}", 2, "\"x\" must be a number, not an object", number);
  expect_error("{\n\"x\": true}", 2, "\"x\" must be a number, not a boolean (true)", number);
  expect_error("{\"x\":\n 0.5}", 1, "\"x\" must be an integer, not a number (0.5)",
               [](const JsonObject& o) { o.get("x").integer(); });
  expect_error("{\"x\": 1}", 1, "\"x\" must be true or false, not a number (1)",
               [](const JsonObject& o) { o.get("x").boolean(); });
  expect_error("{\"x\": 1}", 1, "\"x\" must be a string, not a number (1)",
               [](const JsonObject& o) { o.get("x").string(); });
  expect_error("{\"x\": 1}", 1, "\"x\" must be an array, not a number (1)",
               [](const JsonObject& o) { o.get("x").array(); });
  expect_error("{\"x\": 1}", 1, "\"x\" must be an object of angles, not a number (1)",
               [](const JsonObject& o) { o.get("x").object("an object of angles"); });
  // Long values are shortened, so that the message stays one line.
  expect_error("{\"x\": \"" + std::string(100, 'a') + "\"}", 1,
               "\"x\" must be a number, not a string (\"" + std::string(39, 'a') + "...)", number);
  // A control character in a name cannot break the line.
  expect_error("{\"a\\nb\": 1}", 1, "\"a\\nb\" must be a string, not a number (1)",
               [](const JsonObject& o) { o.get("a\nb").string(); });
}

TEST(JsonFields, RangesAreCheckedWithTheValueInTheMessage) {
  const auto read = [](NumberRange range) {
    return [range](const JsonObject& o) { o.get("x").number(range); };
  };
  expect_error("{\"x\": -3}", 1, "\"x\" must be > 0, is -3", read(NumberRange::positive()));
  expect_error("{\"x\": 0}", 1, "\"x\" must be > 0, is 0", read(NumberRange::positive()));
  expect_error("{\"x\": -0.01}", 1, "\"x\" must be >= 0, is -0.01",
               read(NumberRange::non_negative()));
  expect_error("{\"x\": 101}", 1, "\"x\" must be in [0, 100], is 101",
               read(NumberRange::closed(0, 100)));
  expect_error("{\"x\": 0}", 1, "\"x\" must be in (0, 1e+06), is 0",
               read(NumberRange::open(0, 1e6)));
  expect_error("{\"x\": 5}", 1, "\"x\" must be >= 6, is 5",
               [](const JsonObject& o) { o.get("x").integer(6); });
  expect_error("{\"x\": 9223372036854775808}", 1,
               "\"x\" must be <= 9223372036854775807, is 9223372036854775808",
               [](const JsonObject& o) { o.get("x").integer(); });
  expect_error("{\"x\": 11}", 1, "\"x\" must be <= 10, is 11",
               [](const JsonObject& o) { o.get("x").integer(0, 10); });
  expect_error("{\"x\": -1}", 1, "\"x\" must be >= 0, is -1",
               [](const JsonObject& o) { o.get("x").unsigned_integer(); });
  expect_error("{\"x\": \"\"}", 1, "\"x\" must not be empty",
               [](const JsonObject& o) { o.get("x").non_empty_string(); });
  EXPECT_TRUE(NumberRange::positive().contains(1e-300));
  EXPECT_FALSE(NumberRange{}.contains(std::numeric_limits<double>::infinity()));
}

TEST(JsonFields, MissingAndUnknownFieldsAreNamedWithASuggestion) {
  expect_error("{\"a\": 1,\n \"o\": {\n\"y\": 1}}", 2, "\"x\" is missing in \"o\"",
               [](const JsonObject& o) { o.get("o").object().in(" in \"o\"").get("x"); });
  // The first unknown field in the order of the file, not in nlohmann's sorted order.
  expect_error("{\"period\": 1,\n \"zz\": 1,\n \"peroid\": 2}", 2, "unknown field \"zz\"",
               [](const JsonObject& o) { o.allow_only({"period"}); });
  expect_error("{\"period\": 1,\n \"peroid\": 2}", 2,
               "unknown field \"peroid\" (did you mean \"period\"?)",
               [](const JsonObject& o) { o.allow_only({"period"}); });
  expect_error(
      "{\"o\": {\n\"rol\": 2}}", 2, "unknown field \"rol\" in \"o\" (did you mean \"roll\"?)",
      [](const JsonObject& o) { o.get("o").object().in(" in \"o\"").allow_only({"roll"}); });
  // members() is in file order.
  const JsonDocument doc = JsonDocument::parse("{\"b\": 1,\n\"a\": 2}", "f.json");
  const JsonInput input(doc);
  const auto members = json_root_object(input, "test").members();
  ASSERT_EQ(members.size(), 2u);
  EXPECT_EQ(members[0].name(), "\"b\"");
  EXPECT_EQ(members[1].line(), 2);
}

TEST(JsonFields, PrefixesNamesAndArrayElements) {
  expect_error("{\"keys\": [{},\n {\"t\": \"x\"}]}", 2,
               "key 1: \"t\" must be a number, not a string (\"x\")", [](const JsonObject& o) {
                 const JsonArray keys = o.get("keys").array();
                 keys[1].with_prefix("key 1: ").object().get("t").number();
               });
  expect_error("{\"keys\": [{},\n 3]}", 2, "key 1: must be an object, not a number (3)",
               [](const JsonObject& o) {
                 o.get("keys").array()[1].named("").with_prefix("key 1: ").object();
               });
  expect_error("{\"a\": [1,\n \"2\"]}", 2, "\"a\"[1] must be a number, not a string (\"2\")",
               [](const JsonObject& o) { o.get("a").array().numbers(); });
  expect_error(
      "{\"a\": [1, 2]}", 1, "\"a\" has 2 values but the graph has 1 joints",
      [](const JsonObject& o) { o.get("a").array().expect_size(1, "the graph has 1 joints"); });
  expect_error("{\"a\": [1, 2]}", 1, "\"a\" must have 3 values, has 2",
               [](const JsonObject& o) { o.get("a").array().expect_size(3); });
  expect_error("{\"a\": [\"k\",\n \"k\"]}", 2, "duplicate name \"k\" in \"a\"",
               [](const JsonObject& o) { o.get("a").array().distinct_names(); });
  expect_error("{\"a\": [\"\"]}", 1, "\"a\"[0] must not be empty",
               [](const JsonObject& o) { o.get("a").array().distinct_names(); });
}

TEST(JsonFields, FormatAndVersion) {
  const auto check = [](const JsonObject& o) { check_json_format(o, "test", "sg-test", 2); };
  expect_error(
      "{}", 1,
      "not a sensegraph test file: \"format\" is missing (expected \"format\": \"sg-test\")",
      check);
  expect_error("{\n\"format\": \"sg-other\"}", 2,
               "not a sensegraph test file: \"format\" is \"sg-other\", expected \"sg-test\"",
               check);
  expect_error("{\n\"format\": 7}", 2,
               "not a sensegraph test file: \"format\" is a number (7), expected \"sg-test\"",
               check);
  expect_error("{\"format\": \"sg-test\"}", 1,
               "\"version\" is missing (this sensegraph reads version 2)", check);
  expect_error("{\"format\": \"sg-test\",\n \"version\": \"1\"}", 2,
               "\"version\" must be an integer, not a string (\"1\")", check);
  expect_error("{\"format\": \"sg-test\",\n \"version\": 0}", 2,
               "unsupported format version 0 (this sensegraph reads version 2)", check);
  expect_error("{\"format\": \"sg-test\",\n \"version\": -1}", 2,
               "unsupported format version -1 (this sensegraph reads version 2)", check);
  // Beyond 32 bits must not wrap to a small version.
  expect_error("{\"format\": \"sg-test\",\n \"version\": 4294967297}", 2,
               "format version 4294967297 is newer than this sensegraph reads (version 2); "
               "update sensegraph to read this file",
               check);
  const JsonDocument doc = JsonDocument::parse(R"({"format": "sg-test", "version": 2})", "f.json");
  const JsonInput input(doc);
  EXPECT_EQ(check_json_format(json_root_object(input, "test"), "test", "sg-test", 2), 2);
  const JsonDocument array = JsonDocument::parse("[1]", "f.json");
  const JsonInput array_input(array);
  try {
    json_root_object(array_input, "test");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json:1: a test file must be a JSON object, not an array");
  }
}

// JSON still in memory has no lines: the message names the value's JSON pointer.
TEST(JsonFields, JsonInMemoryNamesThePointer) {
  const nlohmann::json j = {{"runs", {{{"v", "fast"}}}}};
  const JsonInput input(j, "results.json");
  try {
    json_root_object(input, "test").get("runs").array()[0].object().get("v").number();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_STREQ(e.what(),
                 "results.json: /runs/0/v: \"v\" must be a number, not a string (\"fast\")");
  }
}

// nlohmann keeps parsed non-negative integers unsigned, but JSON built in memory holds signed
// ones: both read alike.
TEST(JsonFields, SignedAndUnsignedIntegersReadAlike) {
  const nlohmann::json j = {{"format", "sg-test"}, {"version", 1}, {"seed", 2}, {"neg", -2}};
  const JsonInput input(j, "mem");
  const JsonObject root = json_root_object(input, "test");
  EXPECT_EQ(check_json_format(root, "test", "sg-test", 1), 1);
  EXPECT_EQ(root.get("seed").unsigned_integer(), 2u);
  EXPECT_EQ(root.get("seed").integer(0, 5), 2);
  EXPECT_THROW(root.get("neg").unsigned_integer(), InputError);
  EXPECT_EQ(root.get("neg").integer(), -2);
}

}  // namespace
}  // namespace sg
