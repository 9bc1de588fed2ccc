// Motion files cut short, far too big, with a wrong type in each kind of field, or with a
// number that is not finite: each is one InputError at the line where it goes wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fixtures.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {
namespace {

using test::expect_input_error;
using test::pose_json;

// A valid two-key loop, one member per line: the keys are lines 9 and 10, "}" is line 11.
std::string two_key_loop() {
  return R"({
  "format": "sensegraph-motion",
  "version": 1,
  "name": "wave",
  "loop": true,
  "period": 2,
  "start_orientation_deg": {"roll": 0, "pitch": 80, "yaw": 0},
  "keys": [
    {"time": 0, "interp": "cubic", "pose": )" +
         pose_json() + R"(},
    {"time": 1, "interp": "linear", "pose": )" +
         pose_json() + R"(}]
})";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(MotionBadInput, TheTestFileIsValid) {
  EXPECT_EQ(parse_motion(two_key_loop(), "test.json", test::robot_joints()).keys.size(), 2u);
}

// A file cut anywhere, as by an interrupted copy, is malformed at its last line: where the
// parser ran out of text.
TEST(MotionBadInput, ATruncatedFileIsMalformedAtItsEnd) {
  const std::string whole = two_key_loop();
  for (const std::size_t cut : {whole.size() - 1, whole.size() / 2, std::size_t{40}}) {
    const std::string part = whole.substr(0, cut);
    const int last_line = 1 + static_cast<int>(std::count(part.begin(), part.end(), '\n'));
    expect_input_error(part, last_line, "malformed JSON: ");
  }
  // Through the file: the same line, whatever the parser was in the middle of.
  const test::TempDir dir;
  const std::string path = dir.file("cut.json");
  const std::string half = whole.substr(0, whole.size() / 2);
  test::write_file(path, half);
  try {
    load_motion(path, test::robot_joints());
    FAIL() << "loaded a truncated file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(half.begin(), half.end(), '\n')));
    EXPECT_EQ(e.reason().rfind("malformed JSON: ", 0), 0u) << e.what();
  }
}

TEST(MotionBadInput, AnOversizedFileIsRefusedBeforeParsing) {
  const test::TempDir dir;
  const std::string path = dir.file("huge.json");
  test::write_file(path, two_key_loop());
  std::filesystem::resize_file(path, (std::uintmax_t{64} << 20) + 1);  // sparse: no disk used
  try {
    load_motion(path, test::robot_joints());
    FAIL() << "loaded a 64 MiB file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason().rfind("file too large (more than 64 MiB", 0), 0u) << e.what();
  }
}

// One wrong type per kind of field: string, integer, boolean, number, object, array, and a
// member of an object and of an array.
TEST(MotionBadInput, AWrongTypeInAnyFieldNamesFieldAndType) {
  const std::string good = two_key_loop();
  expect_input_error(replaced(good, "\"sensegraph-motion\"", "[\"sensegraph-motion\"]"), 2,
                     "\"format\" is an array, expected \"sensegraph-motion\"");
  expect_input_error(replaced(good, "\"version\": 1", "\"version\": true"), 3,
                     "\"version\" must be an integer, not a boolean (true)");
  expect_input_error(replaced(good, "\"name\": \"wave\"", "\"name\": {}"), 4,
                     "\"name\" must be a string, not an object");
  expect_input_error(replaced(good, "\"loop\": true", "\"loop\": \"yes\""), 5,
                     "\"loop\" must be true or false, not a string (\"yes\")");
  expect_input_error(replaced(good, "\"period\": 2", "\"period\": [2]"), 6,
                     "\"period\" must be a number, not an array");
  expect_input_error(replaced(good, "\"pitch\": 80", "\"pitch\": null"), 7,
                     "\"pitch\" must be a number, not null");
  expect_input_error(
      replaced(replaced(good, "\"keys\": [", "\"keys\": {\"k\": ["), "}]\n}", "}]}\n}"), 8,
      "\"keys\" must be an array, not an object");
  expect_input_error(replaced(good, "\"interp\": \"linear\"", "\"interp\": 1"), 10,
                     "key 1: \"interp\" must be a string, not a number (1)");
  expect_input_error(replaced(good, "\"l_hip_yaw\": 0", "\"l_hip_yaw\": \"0\""), 9,
                     "key 0: \"l_hip_yaw\" must be a number, not a string (\"0\")");
}

// JSON has no NaN or infinity: the literals are malformed and a number too large for a double
// (which would read as infinity) is refused at its line, in every numeric field.
TEST(MotionBadInput, NoNumberCanBeNaNOrInfinite) {
  const std::string good = two_key_loop();
  expect_input_error(replaced(good, "\"period\": 2", "\"period\": NaN"), 6,
                     "malformed JSON: invalid literal");
  expect_input_error(replaced(good, "\"period\": 2", "\"period\": Infinity"), 6,
                     "malformed JSON: invalid literal");
  expect_input_error(replaced(good, "\"period\": 2", "\"period\": -Infinity"), 6, "malformed JSON");
  expect_input_error(replaced(good, "\"period\": 2", "\"period\": 1e400"), 6,
                     "number 1e400 is out of range for a double");
  expect_input_error(replaced(good, "\"yaw\": 0", "\"yaw\": -1e400"), 7,
                     "number -1e400 is out of range for a double");
  expect_input_error(replaced(good, "{\"time\": 1,", "{\"time\": 1e400,"), 10,
                     "number 1e400 is out of range");
  expect_input_error(replaced(good, "\"r_hip_yaw\": 0", "\"r_hip_yaw\": 1e309"), 9,
                     "number 1e309 is out of range");
}

}  // namespace
}  // namespace sg
