#include "keyframes/mirror.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "fixtures.h"

namespace sg {
namespace {

TEST(MirrorMap, TestRobot) {
  const std::vector<std::string> joints = test::joint_names();
  const MirrorMap map = mirror_map_from_names(joints);
  ASSERT_EQ(map.size(), joints.size());
  const auto entry = [&](const std::string& name) {
    const auto index =
        static_cast<std::size_t>(std::find(joints.begin(), joints.end(), name) - joints.begin());
    return std::make_pair(joints[map[index].partner], map[index].sign);
  };
  EXPECT_EQ(entry("l_hip_yaw"), std::make_pair(std::string("r_hip_yaw"), -1.0));
  EXPECT_EQ(entry("l_hip_roll"), std::make_pair(std::string("r_hip_roll"), -1.0));
  EXPECT_EQ(entry("r_hip_roll"), std::make_pair(std::string("l_hip_roll"), -1.0));
  EXPECT_EQ(entry("l_hip_pitch"), std::make_pair(std::string("r_hip_pitch"), 1.0));
  EXPECT_EQ(entry("r_knee_pitch"), std::make_pair(std::string("l_knee_pitch"), 1.0));
  EXPECT_EQ(entry("l_ankle_roll"), std::make_pair(std::string("r_ankle_roll"), -1.0));
  EXPECT_EQ(entry("l_shoulder_roll"), std::make_pair(std::string("r_shoulder_roll"), -1.0));
  EXPECT_EQ(entry("r_arm_yaw"), std::make_pair(std::string("l_arm_yaw"), -1.0));
  EXPECT_EQ(entry("l_elbow_pitch"), std::make_pair(std::string("r_elbow_pitch"), 1.0));
  // Unpaired joints on the midline keep their place; yaw still changes sign.
  EXPECT_EQ(entry("waist_yaw"), std::make_pair(std::string("waist_yaw"), -1.0));
  EXPECT_EQ(entry("neck_yaw"), std::make_pair(std::string("neck_yaw"), -1.0));
  // Every pairing is mutual.
  for (std::size_t j = 0; j < map.size(); ++j) EXPECT_EQ(map[map[j].partner].partner, j);
}

TEST(MirrorMap, LongPrefixesAndUnpairedSides) {
  const MirrorMap map =
      mirror_map_from_names({"left_wrist_roll", "head_pitch", "right_wrist_roll", "l_gripper"});
  EXPECT_EQ(map, (MirrorMap{{2, -1.0}, {1, 1.0}, {0, -1.0}, {3, 1.0}}));
}

TEST(MirrorPose, SwapsAndFlipsAndIsItsOwnInverse) {
  const std::vector<std::string> joints = {"l_hip_roll", "r_hip_roll", "l_knee_pitch",
                                           "r_knee_pitch", "waist_yaw"};
  const MirrorMap map = mirror_map_from_names(joints);
  const std::vector<double> pose = {0.1, -0.3, 0.7, 0.2, 0.45};
  const std::vector<double> mirrored = mirror_pose(map, pose);
  EXPECT_EQ(mirrored, (std::vector<double>{0.3, -0.1, 0.2, 0.7, -0.45}));
  EXPECT_EQ(mirror_pose(map, mirrored), pose);
  EXPECT_THROW(mirror_pose(map, {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace sg
