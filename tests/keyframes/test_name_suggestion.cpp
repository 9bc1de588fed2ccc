#include "keyframes/io/name_suggestion.h"

#include <gtest/gtest.h>

#include "fixtures.h"

namespace sg {
namespace {

TEST(NameSuggestion, EditDistance) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("period", "peroid"), 2u);
  EXPECT_EQ(edit_distance("l_knee_pitch", "l_knee_pich"), 1u);
}

TEST(NameSuggestion, SuggestsOnlyPlausibleTypos) {
  const std::vector<std::string> joints = test::joint_names();
  EXPECT_EQ(closest_name("l_knee_pich", joints), "l_knee_pitch");
  EXPECT_EQ(closest_name("r_elbow_pitc", joints), "r_elbow_pitch");
  EXPECT_EQ(closest_name("L_hip_yaw", joints), "l_hip_yaw");
  EXPECT_EQ(closest_name("tail_wag", joints), std::nullopt);  // too far from everything
  EXPECT_EQ(closest_name("neck_yaw", joints), std::nullopt);  // exact names are not typos
  // Short names need a proportionally closer match: "ab" is 2 edits from "cd" but no typo.
  EXPECT_EQ(closest_name("ab", {"cd"}), std::nullopt);
  EXPECT_EQ(closest_name("tme", {"time", "pose"}), "time");
}

TEST(NameSuggestion, DidYouMean) {
  EXPECT_EQ(did_you_mean("peroid", {"loop", "period"}), " (did you mean \"period\"?)");
  EXPECT_EQ(did_you_mean("author", {"loop", "period"}), "");
}

}  // namespace
}  // namespace sg
