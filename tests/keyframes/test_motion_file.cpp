// Reading motion files: what a valid file becomes, and the exact line and reason of every kind
// of rejected input.
#include <gtest/gtest.h>

#include <string>

#include "fixtures.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"

namespace sg {
namespace {

using test::deg;
using test::expect_input_error;
using test::pose_json;

Motion parse(const std::string& text) {
  return parse_motion(text, "test.json", test::robot_joints());
}

// ---------------------------------------------------------------------------------------------
// Valid files

TEST(MotionFile, ReadsEveryField) {
  const std::string text = R"({
  "format": "sensegraph-motion",
  "version": 1,
  "name": "crawl",
  "description": "hands and knees, starts prone",
  "loop": true,
  "period": 2.4,
  "start_orientation_deg": {"roll": 0, "pitch": 80, "yaw": -15},
  "keys": [
    {"time": 0.0, "interp": "cubic", "pose": )" +
                           pose_json({{"l_hip_pitch", "-45"}}) + R"(},
    {"time": 0.8, "interp": "step", "pose": )" +
                           pose_json({{"l_knee_pitch", "90.5"}}) + R"(},
    {"time": 1.6, "pose": )" +
                           pose_json({{"l_elbow_pitch", "-30"}}) + R"(}
  ]
})";
  const Motion motion = parse(text);
  EXPECT_EQ(motion.name, "crawl");
  EXPECT_EQ(motion.description, "hands and knees, starts prone");
  EXPECT_TRUE(motion.loop);
  EXPECT_EQ(motion.period, 2.4);
  EXPECT_EQ(motion.start, (StartOrientation{0.0, deg(80), deg(-15)}));
  EXPECT_EQ(motion.joints, test::joint_names());
  ASSERT_EQ(motion.keys.size(), 3u);
  EXPECT_EQ(motion.keys[0].time, 0.0);
  EXPECT_EQ(motion.keys[1].time, 0.8);
  EXPECT_EQ(motion.keys[0].interp, Interpolation::Cubic);
  EXPECT_EQ(motion.keys[1].interp, Interpolation::Step);
  EXPECT_EQ(motion.keys[2].interp, Interpolation::Linear);  // the default
  EXPECT_EQ(motion.keys[0].angles[motion.joint_index("l_hip_pitch")], deg(-45));
  EXPECT_EQ(motion.keys[1].angles[motion.joint_index("l_knee_pitch")], deg(90.5));
  EXPECT_EQ(motion.keys[2].angles[motion.joint_index("l_elbow_pitch")], deg(-30));
  EXPECT_EQ(motion.keys[2].angles[motion.joint_index("neck_yaw")], 0.0);
  EXPECT_TRUE(validate_motion(motion, test::robot_joints()).empty());
}

TEST(MotionFile, OptionalFieldsDefault) {
  const Motion motion = parse(R"({"format": "sensegraph-motion", "version": 1, "name": "stand",
    "keys": [{"time": 0.5, "pose": )" +
                              pose_json() + "}]}");
  EXPECT_FALSE(motion.loop);
  EXPECT_EQ(motion.period, 0.0);
  EXPECT_EQ(motion.description, "");
  EXPECT_EQ(motion.start, StartOrientation{});
  ASSERT_EQ(motion.keys.size(), 1u);
  EXPECT_EQ(motion.keys[0].interp, Interpolation::Linear);
}

TEST(MotionFile, PoseOrderInTheFileDoesNotMatter) {
  // The robot defines the order of Motion::joints, whatever order the file lists them in.
  std::string reversed = "{";
  const std::vector<std::string> names = test::joint_names();
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    reversed +=
        (reversed.size() > 1 ? ", \"" : "\"") + *it + "\": " + (*it == "waist_yaw" ? "12" : "0");
  }
  reversed += "}";
  const Motion motion = parse(R"({"format": "sensegraph-motion", "version": 1, "name": "r",
    "keys": [{"time": 0, "pose": )" +
                              reversed + "}]}");
  EXPECT_EQ(motion.joints, names);
  EXPECT_EQ(motion.keys[0].angles[20], deg(12));
}

TEST(MotionFile, LimitsAreInclusive) {
  const Motion motion =
      parse(R"({"format": "sensegraph-motion", "version": 1, "name": "edge",
    "keys": [{"time": 0, "pose": )" +
            pose_json({{"l_knee_pitch", "130"}, {"l_elbow_pitch", "-130"}}) + "}]}");
  EXPECT_EQ(motion.keys[0].angles[3], deg(130));
}

// ---------------------------------------------------------------------------------------------
// Rejected files. Each text states its own line numbers: pose_json() is always one line.

TEST(MotionFileErrors, MalformedJson) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0,, "pose": {}}
  ]
})",
                     4, "malformed JSON: ");
}

TEST(MotionFileErrors, NaNIsNotJson) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": NaN, "pose": {}}
  ]
})",
                     4, "malformed JSON: invalid literal");
}

TEST(MotionFileErrors, NumberTooLargeForADouble) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 1, "pose": )" +
                         pose_json({{"l_knee_pitch", "1e999"}}) + R"(}
  ]
})",
                     5, "number 1e999 is out of range");
}

TEST(MotionFileErrors, TopLevelMustBeAnObject) {
  expect_input_error("\n[1, 2]", 2, "a motion file must be a JSON object, not an array");
}

TEST(MotionFileErrors, MissingFormat) {
  expect_input_error(R"({
  "version": 1, "name": "wave", "keys": []
})",
                     1, "not a sensegraph motion file: \"format\" is missing");
}

TEST(MotionFileErrors, WrongFormat) {
  expect_input_error(R"({
  "name": "wave",
  "format": "sensegraph-robot", "version": 1, "keys": []
})",
                     3, "\"format\" is \"sensegraph-robot\", expected \"sensegraph-motion\"");
}

TEST(MotionFileErrors, NewerVersionSaysSo) {
  expect_input_error(R"({
  "format": "sensegraph-motion",
  "version": 3, "name": "wave", "keys": []
})",
                     3,
                     "format version 3 is newer than this sensegraph reads (version 2); update "
                     "sensegraph to read this file");
}

TEST(MotionFileErrors, OlderOrInvalidVersion) {
  expect_input_error(R"({"format": "sensegraph-motion",
  "version": 0, "name": "wave", "keys": []})",
                     2, "unsupported format version 0 (this sensegraph reads version 2)");
  expect_input_error(R"({"format": "sensegraph-motion",
  "version": -3, "name": "wave", "keys": []})",
                     2, "unsupported format version -3");
  expect_input_error(R"({"format": "sensegraph-motion",
  "version": "1", "name": "wave", "keys": []})",
                     2, "\"version\" must be an integer, not a string (\"1\")");
  expect_input_error(R"({"format": "sensegraph-motion",
  "version": 1.5, "name": "wave", "keys": []})",
                     2, "\"version\" must be an integer, not a number (1.5)");
  expect_input_error(R"({"format": "sensegraph-motion",
  "name": "wave", "keys": []})",
                     1, "\"version\" is missing");
}

TEST(MotionFileErrors, UnknownTopLevelFieldIsNamed) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true,
  "peroid": 2.0,
  "keys": []
})",
                     4, "unknown field \"peroid\" (did you mean \"period\"?)");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "author": "me",
  "keys": []
})",
                     3, "unknown field \"author\"");
}

TEST(MotionFileErrors, FirstProblemInFileOrderIsReported) {
  // nlohmann keeps members sorted by name; the report must follow the file instead.
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "zzz": 1,
  "aaa": 2,
  "keys": []
})",
                     3, "unknown field \"zzz\"");
}

TEST(MotionFileErrors, NameMissingOrWrong) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1,
  "keys": []
})",
                     1, "\"name\" is missing");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1,
  "name": 5,
  "keys": []
})",
                     3, "\"name\" must be a string, not a number (5)");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1,
  "name": "",
  "keys": []
})",
                     3, "\"name\" must not be empty");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "n",
  "description": ["a"],
  "keys": []
})",
                     3, "\"description\" must be a string, not an array");
}

TEST(MotionFileErrors, WronglyTypedTime) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": "zero", "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     5, "key 1: \"time\" must be a number, not a string (\"zero\")");
}

TEST(MotionFileErrors, MissingTime) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"pose": )" + pose_json() +
                         R"(}
  ]
})",
                     4, "key 0: \"time\" is missing");
}

TEST(MotionFileErrors, KeysMissingWrongOrEmpty) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave"
})",
                     1, "\"keys\" is missing");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": {}
})",
                     3, "\"keys\" must be an array, not an object");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
  ]
})",
                     3, "\"keys\" is empty: a motion needs at least one key");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    0.5
  ]
})",
                     5, "key 1: must be an object, not a number (0.5)");
}

TEST(MotionFileErrors, UnknownJointSuggestsTheClosest) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 1, "pose": )" +
                         pose_json({{"l_knee_pich", "10"}}) + R"(}
  ]
})",
                     5, "key 1: unknown joint \"l_knee_pich\" (did you mean \"l_knee_pitch\"?)");
}

TEST(MotionFileErrors, UnknownJointWithoutACloseName) {
  try {
    parse(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
          pose_json({{"tail_wag", "10"}}) + R"(}
  ]
})");
    FAIL() << "accepted an unknown joint";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.reason(), "key 0: unknown joint \"tail_wag\"");
  }
}

TEST(MotionFileErrors, JointErrorsPointAtTheirOwnLine) {
  // A pose written one joint per line: the line of the offending joint, not of the key.
  std::string pose = "{\n";
  for (const std::string& name : test::joint_names()) {
    pose += "      \"" + name + "\": " + (name == "r_ankle_roll" ? "40" : "0") + ",\n";
  }
  pose += "      \"zz_extra\": 0,\n      \"aa_extra\": 0\n    }";
  // Line 5 opens the pose, the robot's joints follow on lines 6..27 (r_ankle_roll on 17), then
  // "zz_extra" (28) and "aa_extra" (29). Checked in file order, the bad angle comes first, and
  // without it "zz_extra", although "aa_extra" sorts before it.
  const std::string text = R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0,
     "pose": )" + pose + R"(}
  ]
})";
  expect_input_error(text, 17,
                     "key 0: \"r_ankle_roll\" is 40 deg, outside its limits [-30, 25] deg");
  std::string without_bad_angle = text;
  without_bad_angle.replace(without_bad_angle.find("\"r_ankle_roll\": 40"), 18,
                            "\"r_ankle_roll\": 10");
  expect_input_error(without_bad_angle, 28, "key 0: unknown joint \"zz_extra\"");
}

TEST(MotionFileErrors, KeyMissingJointsNamesThem) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json({}, {"l_knee_pitch"}) + R"(}
  ]
})",
                     4, "key 0: \"pose\" is missing joint \"l_knee_pitch\"");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 1,
      "pose": )" + pose_json({}, {"r_knee_pitch", "l_knee_pitch"}) +
                         R"(}
  ]
})",
                     6, "key 1: \"pose\" is missing 2 joints: \"l_knee_pitch\", \"r_knee_pitch\"");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": {}}
  ]
})",
                     4,
                     "\"pose\" is missing 22 joints: \"l_hip_yaw\", \"l_hip_roll\", "
                     "\"l_hip_pitch\", \"l_knee_pitch\", \"l_ankle_pitch\", \"l_ankle_roll\" "
                     "and 16 more");
}

TEST(MotionFileErrors, PoseMissingOrWrong) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0}
  ]
})",
                     4, "key 0: \"pose\" is missing");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": [0, 0]}
  ]
})",
                     4, "key 0: \"pose\" must be an object of joint angles, not an array");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json({{"waist_yaw", "null"}}) + R"(}
  ]
})",
                     4, "key 0: \"waist_yaw\" must be a number, not null");
}

TEST(MotionFileErrors, DuplicateJointInAPose) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 1, "pose": {"neck_yaw": 0,
                         "neck_yaw": 5}}
  ]
})",
                     6, "duplicate key \"neck_yaw\" (first at line 5)");
}

TEST(MotionFileErrors, AngleOutsideLimitsGivesValueAndLimitsInDegrees) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 0.5, "pose": )" +
                         pose_json() + R"(},
    {"time": 1, "pose": )" +
                         pose_json({{"l_knee_pitch", "170"}}) + R"(}
  ]
})",
                     6, "key 2: \"l_knee_pitch\" is 170 deg, outside its limits [0, 130] deg");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json({{"r_elbow_pitch", "0.25"}}) + R"(}
  ]
})",
                     4, "\"r_elbow_pitch\" is 0.25 deg, outside its limits [-130, 0] deg");
}

TEST(MotionFileErrors, KeyTimesMustStrictlyIncrease) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 1.5, "pose": )" +
                         pose_json() + R"(},
    {"time": 1.2, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     6,
                     "key 2: \"time\" 1.2 s is not after the previous key's time 1.5 s "
                     "(times must strictly increase)");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0.5, "pose": )" +
                         pose_json() + R"(},
    {"time": 0.5, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     5, "key 1: \"time\" 0.5 s is not after the previous key's time 0.5 s");
}

TEST(MotionFileErrors, NegativeTime) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": -0.25, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     4, "key 0: \"time\" is -0.25 s; times must not be negative");
}

TEST(MotionFileErrors, LoopPeriodMustFollowTheLastKey) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true,
  "period": 2.0,
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 2.4, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     4,
                     "\"period\" 2 s must be greater than the last key's time 2.4 s (the keys of "
                     "a loop lie in [0, period))");
  // Equal is not enough either: the first key comes back at the period.
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true, "period": 1,
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"time": 1, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     3, "\"period\" 1 s must be greater than the last key's time 1 s");
}

TEST(MotionFileErrors, LoopPeriodMissingOrNotPositive) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true,
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     3, "\"loop\" is true but \"period\" is missing");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true,
  "period": 0,
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     4, "\"period\" must be positive, is 0 s");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true,
  "period": -2,
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     4, "\"period\" must be positive, is -2 s");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": true,
  "period": "2 s",
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     4, "\"period\" must be a number, not a string (\"2 s\")");
}

TEST(MotionFileErrors, PeriodWithoutLoop) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "period": 2,
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     3, "\"period\" is given but \"loop\" is not true");
}

TEST(MotionFileErrors, LoopMustBeABoolean) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "loop": "yes",
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     3, "\"loop\" must be true or false, not a string (\"yes\")");
}

TEST(MotionFileErrors, UnknownInterpolation) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "interp": "spline", "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     4,
                     "key 0: unknown interpolation \"spline\"; expected \"step\", \"linear\" or "
                     "\"cubic\"");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(,
     "interp": "cubc"}
  ]
})",
                     5, "unknown interpolation \"cubc\" (did you mean \"cubic\"?)");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "interp": 3, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     4, "key 0: \"interp\" must be a string, not a number (3)");
}

TEST(MotionFileErrors, UnknownKeyField) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "wave",
  "keys": [
    {"time": 0, "pose": )" +
                         pose_json() + R"(},
    {"tme": 1, "pose": )" +
                         pose_json() + R"(}
  ]
})",
                     5, "key 1: unknown field \"tme\" (did you mean \"time\"?)");
}

TEST(MotionFileErrors, StartOrientation) {
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "crawl",
  "start_orientation_deg": {"pitch": 80,
                            "rol": 0},
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     4,
                     "unknown field \"rol\" in \"start_orientation_deg\" (did you mean \"roll\"?)");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "crawl",
  "start_orientation_deg": {"pitch": "80"},
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     3, "\"pitch\" must be a number, not a string (\"80\")");
  expect_input_error(R"({
  "format": "sensegraph-motion", "version": 1, "name": "crawl",
  "start_orientation_deg": [0, 80, 0],
  "keys": [{"time": 0, "pose": )" +
                         pose_json() + R"(}]
})",
                     3, "\"start_orientation_deg\" must be an object");
}

TEST(MotionFileErrors, DataFileWithABadAngle) {
  // tests/keyframes/data/bad_limit.json: a pose written one joint per line.
  const std::string path = std::string(SG_SOURCE_DIR) + "/tests/keyframes/data/bad_limit.json";
  try {
    load_motion(path, test::robot_joints());
    FAIL() << "accepted " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 43);
    EXPECT_EQ(e.reason(), "key 1: \"l_knee_pitch\" is -12.5 deg, outside its limits [0, 130] deg");
    EXPECT_EQ(std::string(e.what()), path + ":43: " + e.reason());
  }
}

TEST(MotionFileErrors, UnreadableFile) {
  try {
    load_motion("/nonexistent/dir/wave.json", test::robot_joints());
    FAIL() << "loaded a file that does not exist";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason(), "cannot open file: No such file or directory");
  }
}

}  // namespace
}  // namespace sg
