#include "keyframes/io/json_document.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "fixtures.h"
#include "keyframes/io/input_error.h"

namespace sg {
namespace {

using Pointer = nlohmann::json::json_pointer;

// Runs f, which must throw InputError, and returns it.
template <class F>
InputError input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", -1, "");
}

TEST(JsonDocument, RecordsTheLineOfEveryValue) {
  const std::string text = R"({
  "name": "wave",
  "keys": [
    {"time": 0.5,
     "pose": {
       "l_knee_pitch":
         30
     }},
    7
  ]
})";
  const JsonDocument doc = JsonDocument::parse(text, "wave.json");
  EXPECT_EQ(doc.file(), "wave.json");
  EXPECT_EQ(doc.root()["keys"][0]["pose"]["l_knee_pitch"], 30);
  EXPECT_EQ(doc.line_of(Pointer("")), 1);
  EXPECT_EQ(doc.line_of(Pointer("/name")), 2);
  EXPECT_EQ(doc.line_of(Pointer("/keys")), 3);
  EXPECT_EQ(doc.line_of(Pointer("/keys/0")), 4);
  EXPECT_EQ(doc.line_of(Pointer("/keys/0/time")), 4);
  EXPECT_EQ(doc.line_of(Pointer("/keys/0/pose")), 5);
  // A member is located by its key, even when the value starts on a later line.
  EXPECT_EQ(doc.line_of(Pointer("/keys/0/pose/l_knee_pitch")), 6);
  EXPECT_EQ(doc.line_of(Pointer("/keys/1")), 9);
}

TEST(JsonDocument, UnknownPointersFallBackToTheNearestAncestor) {
  const std::string text = "{\n  \"keys\": [\n    {\"pose\":\n      {}}]}";
  const JsonDocument doc = JsonDocument::parse(text, "t.json");
  EXPECT_EQ(doc.line_of(Pointer("/keys/0/pose/l_knee_pitch")), 3);
  EXPECT_EQ(doc.line_of(Pointer("/keys/5")), 2);
  EXPECT_EQ(doc.line_of(Pointer("/nothing/here")), 1);
}

TEST(JsonDocument, PointersAreEscapedLikeNlohmann) {
  const std::string text = "{\n\"a/b\": 1,\n\"m~n\": 2,\n\"\\u00e9t\\u00e9\": 3,\n\"q\\\"\": 4}";
  const JsonDocument doc = JsonDocument::parse(text, "t.json");
  EXPECT_EQ(doc.line_of(Pointer() / "a/b"), 2);
  EXPECT_EQ(doc.line_of(Pointer("/a~1b")), 2);
  EXPECT_EQ(doc.line_of(Pointer() / "m~n"), 3);
  EXPECT_EQ(doc.line_of(Pointer() / "\xC3\xA9t\xC3\xA9"), 4);  // escapes are decoded
  EXPECT_EQ(doc.line_of(Pointer() / "q\""), 5);
}

TEST(JsonDocument, ArraysOfContainersAndScalars) {
  const std::string text = "[\n  [1,\n   2],\n  {},\n  [],\n  \"s\"\n]";
  const JsonDocument doc = JsonDocument::parse(text, "t.json");
  EXPECT_EQ(doc.line_of(Pointer("/0")), 2);
  EXPECT_EQ(doc.line_of(Pointer("/0/1")), 3);
  EXPECT_EQ(doc.line_of(Pointer("/1")), 4);
  EXPECT_EQ(doc.line_of(Pointer("/2")), 5);
  EXPECT_EQ(doc.line_of(Pointer("/3")), 6);
}

TEST(JsonDocument, SkipsAByteOrderMark) {
  const JsonDocument doc = JsonDocument::parse("\xEF\xBB\xBF{\n\"a\": 1}", "t.json");
  EXPECT_EQ(doc.root()["a"], 1);
  EXPECT_EQ(doc.line_of(Pointer("/a")), 2);
}

TEST(JsonDocument, FailUsesTheLineOfThePointer) {
  const JsonDocument doc = JsonDocument::parse("{\n\n\"x\": true}", "t.json");
  const InputError e = input_error_of([&] { doc.fail(Pointer("/x"), "x is wrong"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "x is wrong");
  EXPECT_STREQ(e.what(), "t.json:3: x is wrong");
}

TEST(JsonDocument, SyntaxErrorsGiveLineColumnAndAShortReason) {
  const InputError e =
      input_error_of([] { JsonDocument::parse("{\n  \"a\": NaN\n}", "bad.json"); });
  EXPECT_EQ(e.file(), "bad.json");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.reason().rfind("malformed JSON: invalid literal", 0), 0u) << e.reason();
  EXPECT_NE(e.reason().find("(column 8)"), std::string::npos) << e.reason();
  EXPECT_EQ(e.reason().find("json.exception"), std::string::npos) << e.reason();
}

TEST(JsonDocument, MissingCommaIsReportedWhereTheParserNoticesIt) {
  const InputError e =
      input_error_of([] { JsonDocument::parse("{\n  \"a\": 1\n  \"b\": 2\n}", "bad.json"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find("expected '}'"), std::string::npos) << e.reason();
  EXPECT_NE(e.reason().find("(column 5)"), std::string::npos) << e.reason();
}

TEST(JsonDocument, UnexpectedEndIsOnTheLastLine) {
  const InputError e = input_error_of([] { JsonDocument::parse("{\n  \"a\": [1,\n", "bad.json"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.reason().find("unexpected end of input"), std::string::npos) << e.reason();
}

TEST(JsonDocument, ColumnsCountCharactersNotBytes) {
  // "é" is two bytes; the stray x is the 9th character of its line.
  const InputError e =
      input_error_of([] { JsonDocument::parse("{\"\xC3\xA9\": 1 x}", "bad.json"); });
  EXPECT_NE(e.reason().find("(column 9)"), std::string::npos) << e.reason();
}

TEST(JsonDocument, NumbersBeyondDoubleRangeAreLocated) {
  const InputError e = input_error_of(
      [] { JsonDocument::parse("{\n  \"a\": 1,\n  \"b\": [2, -1e999]\n}", "bad.json"); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "malformed JSON: number -1e999 is out of range for a double (column 12)");
}

TEST(JsonDocument, DuplicateKeysAreRejected) {
  const InputError e = input_error_of([] {
    JsonDocument::parse("{\n  \"a\": 1,\n  \"b\": {\"a\": 2},\n  \"a\": 3\n}", "dup.json");
  });
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.reason(), "duplicate key \"a\" (first at line 2)");
}

TEST(JsonDocument, EmptyTextIsAnEmptyFile) {
  for (const char* text : {"", "  \n\t\r\n", "\xEF\xBB\xBF"}) {
    const InputError e = input_error_of([&] { JsonDocument::parse(text, "e.json"); });
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.reason(), "empty file");
  }
}

TEST(JsonDocument, NestingDepthIsLimited) {
  const auto nested = [](int depth) {
    return std::string(depth, '[') + "\n1" + std::string(depth, ']');
  };
  const JsonDocument doc = JsonDocument::parse(nested(512), "deep.json");
  std::string deepest;
  for (int i = 0; i < 512; ++i) deepest += "/0";
  EXPECT_EQ(doc.line_of(Pointer(deepest)), 2);
  // Far deeper input is refused quickly instead of recording ever longer pointers.
  const InputError e = input_error_of([&] { JsonDocument::parse(nested(100000), "deep.json"); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.reason(), "nested more than 512 levels deep");
}

TEST(JsonDocument, LoadFileReadsAndLocates) {
  const test::TempDir dir;
  const std::string path = dir.file("m.json");
  test::write_file(path, "{\n  \"a\": [true]\n}\n");
  const JsonDocument doc = JsonDocument::load_file(path);
  EXPECT_EQ(doc.file(), path);
  EXPECT_EQ(doc.root()["a"][0], true);
  EXPECT_EQ(doc.line_of(Pointer("/a/0")), 2);
}

TEST(JsonDocument, LoadFileErrors) {
  const test::TempDir dir;
  const std::string missing = dir.file("missing.json");
  InputError e = input_error_of([&] { JsonDocument::load_file(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason(), "cannot open file: No such file or directory");

  e = input_error_of([&] { JsonDocument::load_file(dir.path().string()); });
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason(), "cannot open file: Is a directory");

  const std::string empty = dir.file("empty.json");
  test::write_file(empty, "\n\n");
  e = input_error_of([&] { JsonDocument::load_file(empty); });
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.reason(), "empty file");

  // A sparse file just over the limit: cheap to create, and rejected however it is read.
  const std::string huge = dir.file("huge.json");
  test::write_file(huge, "");
  std::filesystem::resize_file(huge, (std::uintmax_t{64} << 20) + 1);
  e = input_error_of([&] { JsonDocument::load_file(huge); });
  EXPECT_EQ(e.line(), 0);
  EXPECT_EQ(e.reason().rfind("file too large", 0), 0u) << e.reason();
}

TEST(JsonDocument, LineOfOffset) {
  EXPECT_EQ(line_of_offset("a\nb\nc", 0), 1);
  EXPECT_EQ(line_of_offset("a\nb\nc", 1), 1);  // the newline itself ends line 1
  EXPECT_EQ(line_of_offset("a\nb\nc", 2), 2);
  EXPECT_EQ(line_of_offset("a\nb\nc", 4), 3);
  EXPECT_EQ(line_of_offset("a\nb\nc", 99), 3);  // clamped to the end
}

}  // namespace
}  // namespace sg
