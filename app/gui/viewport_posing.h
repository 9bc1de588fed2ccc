// What the 3D viewport does to the motion: posing the editor's posture with the mouse (the
// math is pose_drag.h's), keying the simulated posture, and the onion skin's ghosts. The
// viewport panel calls these from its mouse input; tests call them directly.
//
// Pixels are the viewport picture's: (0, 0) at its top left, ViewportState::width x height.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "app/gui/gui_app.h"
#include "render/scene.h"

namespace sg {

// The mouse pressed at `pixel`. On a link of the editor's posture, selects the joint that turns
// it (Editor::select_joint), highlights the link and starts a drag: turning that joint, or with
// `reach` (Shift) moving the grabbed point by IK over the link's limb. False elsewhere — on
// empty space, on the torso (the root: no joint turns it), or while the viewport shows the
// simulation or a graph node — where the drag is the camera's.
bool viewport_press(GuiApp& app, const Eigen::Vector2d& pixel, bool reach);
// The mouse at `pixel` with the button held: the drag's posture, previewed
// (Editor::set_dragged_angles).
void viewport_drag(GuiApp& app, const Eigen::Vector2d& pixel);
// The button let go: a drag becomes one undoable edit (Editor::set_angles_at_playhead); a
// click on the link picked before selects the next joint above it (link_joints).
void viewport_release(GuiApp& app);

// The simulation's posture — its encoders' angles as last published, clamped into the joints'
// limits — as the key at the playhead (replacing that key's angles, or a new key): one
// undoable edit. Throws std::invalid_argument when nothing has been simulated yet.
void key_from_simulation(GuiApp& app);

// The editor's posture as the viewport shows it: standing on the ground, or during a drag with
// the root where the drag began.
std::vector<Eigen::Isometry3d> editor_link_poses(const GuiApp& app);
// The link picked in the viewport, while its joint is the selected one (-1: none).
int highlighted_link(const GuiApp& app);
// The onion skin (ViewportState::onion_skin): the keys before and after the playhead, each
// standing on the ground, blue before and orange after. Empty when it is off.
std::vector<GhostPosture> onion_ghosts(const GuiApp& app);

}  // namespace sg
