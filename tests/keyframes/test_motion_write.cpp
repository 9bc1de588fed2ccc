// Writing motion files: the exact text, and round trips through it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "fixtures.h"
#include "keyframes/angle_units.h"
#include "keyframes/motion_file.h"

namespace sg {
namespace {

using test::deg;

Motion reparse(const Motion& motion) {
  return parse_motion(motion_to_json(motion), "roundtrip.json", test::robot_joints());
}

TEST(MotionWrite, ExactText) {
  const std::vector<JointLimit> robot = {{"l_knee_pitch", deg(0), deg(130)},
                                         {"neck_yaw", deg(-90), deg(90)}};
  Motion motion;
  motion.name = "nod";
  motion.description = "a short nod";
  motion.joints = {"l_knee_pitch", "neck_yaw"};
  motion.loop = true;
  motion.period = 1.5;
  motion.start.pitch = deg(10);
  motion.keys = {Key{0.0, {deg(30), 0.0}, Interpolation::Cubic, {}},
                 Key{0.75, {deg(45), deg(-20.5)}, Interpolation::Step, {}}};
  const std::string expected = R"({
  "format": "sensegraph-motion",
  "version": 1,
  "name": "nod",
  "description": "a short nod",
  "loop": true,
  "period": 1.5,
  "start_orientation_deg": {
    "roll": 0.0,
    "pitch": 10.0,
    "yaw": 0.0
  },
  "keys": [
    {
      "time": 0.0,
      "interp": "cubic",
      "pose": {
        "l_knee_pitch": 30.0,
        "neck_yaw": 0.0
      }
    },
    {
      "time": 0.75,
      "interp": "step",
      "pose": {
        "l_knee_pitch": 45.0,
        "neck_yaw": -20.5
      }
    }
  ]
}
)";
  EXPECT_EQ(motion_to_json(motion), expected);
  EXPECT_EQ(parse_motion(expected, "nod.json", robot), motion);
}

TEST(MotionWrite, LeavesOutAnEmptyDescriptionAndThePeriodOfANonLoop) {
  const std::string text = motion_to_json(test::three_key_motion());
  EXPECT_EQ(text.find("\"description\""), std::string::npos);
  EXPECT_EQ(text.find("\"period\""), std::string::npos);
  EXPECT_NE(text.find("\"loop\": false"), std::string::npos);
}

TEST(MotionWrite, RoundTripIsExactForAnglesFromDegrees) {
  Motion motion = test::three_key_motion();
  motion.description = "three keys, \"quoted\" and \xC3\xA9";
  motion.start = StartOrientation{deg(-3.5), deg(80), deg(179.25)};
  EXPECT_EQ(reparse(motion), motion);
  motion.loop = true;
  motion.period = 2.25;
  EXPECT_EQ(reparse(motion), motion);
}

TEST(MotionWrite, ArbitraryRadiansComeBackWithinAnUlpAndThenStayPut) {
  std::mt19937_64 rng(7);
  Motion motion = test::three_key_motion();
  const std::vector<JointLimit> robot = test::robot_joints();
  for (Key& key : motion.keys) {
    for (std::size_t j = 0; j < key.angles.size(); ++j) {
      key.angles[j] = std::uniform_real_distribution<double>(robot[j].lower, robot[j].upper)(rng);
    }
  }
  motion.keys[1].time = 0.1 + 0.2;  // a time with no short decimal form
  const Motion once = reparse(motion);
  for (std::size_t i = 0; i < motion.keys.size(); ++i) {
    EXPECT_EQ(once.keys[i].time, motion.keys[i].time);  // times are written exactly
    for (std::size_t j = 0; j < motion.joints.size(); ++j) {
      const double original = motion.keys[i].angles[j];
      const double ulp = std::nextafter(std::fabs(original), INFINITY) - std::fabs(original);
      EXPECT_LE(std::fabs(once.keys[i].angles[j] - original), ulp) << "key " << i << " joint " << j;
    }
  }
  // Once read from a file, a motion is a fixed point of writing and reading.
  EXPECT_EQ(reparse(once), once);
  EXPECT_EQ(motion_to_json(reparse(once)), motion_to_json(once));
  EXPECT_EQ(motion_to_json(once), motion_to_json(motion));
}

TEST(MotionWrite, SaveLoadSaveGivesIdenticalBytes) {
  const test::TempDir dir;
  Motion motion = test::three_key_motion();
  motion.keys[1].angles[3] = 0.123456789;  // not a round number of degrees
  motion.keys[2].angles[0] = -1.0 / 3.0;
  save_motion(motion, dir.file("first.json"));
  const Motion loaded = load_motion(dir.file("first.json"), test::robot_joints());
  save_motion(loaded, dir.file("second.json"));
  EXPECT_EQ(test::read_file(dir.file("first.json")), test::read_file(dir.file("second.json")));
  EXPECT_EQ(load_motion(dir.file("second.json"), test::robot_joints()), loaded);
}

TEST(MotionWrite, DataFileIsInCanonicalForm) {
  // tests/keyframes/data/wave.json is written the way motion_to_json writes: loading and writing
  // it again reproduces it byte for byte, which pins the file layout.
  const std::string path = std::string(SG_SOURCE_DIR) + "/tests/keyframes/data/wave.json";
  const Motion motion = load_motion(path, test::robot_joints());
  EXPECT_EQ(motion.name, "wave");
  EXPECT_TRUE(motion.loop);
  EXPECT_TRUE(validate_motion(motion, test::robot_joints()).empty());
  EXPECT_EQ(motion_to_json(motion), test::read_file(path));
}

TEST(MotionWrite, NegativeZeroIsWrittenAsZero) {
  Motion motion = test::three_key_motion();
  motion.keys[0].angles[1] = -0.0;
  const std::string text = motion_to_json(motion);
  EXPECT_EQ(text.find("-0.0"), std::string::npos);
  EXPECT_EQ(reparse(motion), motion);  // -0.0 == 0.0
}

TEST(MotionWrite, RefusesNumbersNoFileCanHold) {
  Motion motion = test::three_key_motion();
  motion.keys[1].angles[4] = std::nan("");
  EXPECT_THROW(motion_to_json(motion), std::invalid_argument);
  motion = test::three_key_motion();
  motion.keys[2].time = INFINITY;
  EXPECT_THROW(motion_to_json(motion), std::invalid_argument);
  motion = test::three_key_motion();
  motion.keys[0].angles.pop_back();
  EXPECT_THROW(motion_to_json(motion), std::invalid_argument);
  motion = test::three_key_motion();
  motion.name = "bad \xFF utf-8";
  EXPECT_THROW(motion_to_json(motion), std::invalid_argument);
}

TEST(MotionWrite, FailedSaveLeavesTheOldFile) {
  const test::TempDir dir;
  const std::string path = dir.file("wave.json");
  // A directory in the way: the new file is written and synced, but cannot replace it.
  std::filesystem::create_directory(path);
  test::write_file(path + "/keep", "old");
  EXPECT_THROW(save_motion(test::three_key_motion(), path), std::runtime_error);
  EXPECT_EQ(test::read_file(path + "/keep"), "old");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);
  try {
    save_motion(test::three_key_motion(), dir.file("missing/wave.json"));
    FAIL() << "saved into a directory that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              dir.file("missing/wave.json") + ": cannot save: No such file or directory");
  }
}

}  // namespace
}  // namespace sg
