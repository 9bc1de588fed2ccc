// The torso's own axes in its root link's frame, for the torso measures (Simulation::torso_roll,
// torso_elevation, torso_front_z, torso_heading, and what is built on them: the roll variance,
// the "fell over" flag, the heading change).
//
// The measures read the root frame as REP 103 has it: x the chest's front, y the left, z along
// the spine to the head. The built-in robot's URDF follows that; a URDF someone else made need
// not (the Poppy Humanoid's pelvis has x to its left and its front at -y, so lying prone its y
// axis points up and read as a root frame it "rolls" 90 degrees).
//
// One axis of the torso a motion's start fixes for any robot: a motion places the robot in the
// attitude it moves in, heading along +x, so the root axis that lies nearest the world's +y at
// the start is the robot's left, whether it starts prone, kneeling or standing. The torso frame
// is the root frame turned by the smallest quarter turn that brings its y axis onto that axis
// (a half turn about z when the axis is -y); its other two axes stay the root's as far as they
// can. For the built-in robot the axis is +y at the start of every motion, so its frame is the
// root's and its measures are unchanged bit for bit. What the start cannot say is which of the
// two other axes is the chest's front and which the spine: a root frame turned about its lateral
// axis as well (not REP 103 up to a turn about z) keeps a wrong elevation and front; roll, the
// fall flag and the heading's changes do not depend on that.
#pragma once

#include <Eigen/Core>

namespace sg {

// Columns: the torso's front, left and head axes in the root link's frame; a rotation whose
// entries are 0 and +-1 (so a product with it is exact). start_rotation: the root link's world
// rotation as the motion places it (without a slope's tilt, which turns about y).
Eigen::Matrix3d torso_frame_from_start(const Eigen::Matrix3d& start_rotation);

}  // namespace sg
