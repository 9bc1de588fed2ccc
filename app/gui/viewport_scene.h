// The Scene (render/scene.h) the 3D viewport draws, by what it shows: the editor's pose at
// the playhead (forward kinematics, standing on flat ground), the simulation's last published
// state (its terrain, centre-of-mass trail and, optionally, FSR colours), or the posture of
// the graph node selected in the graph view (or, while its route plays or has played, the
// postures along the route, core/graph/heaviest_route.h).
#pragma once

#include "app/gui/gui_app.h"
#include "render/scene.h"

namespace sg {

// flat_ground: drawn under postures that have no simulation. The scene points into app's
// state (its terrain, its robot): draw it before the next sync.
Scene viewport_scene(const GuiApp& app, const Terrain& flat_ground);

const char* viewport_source_name(ViewportSource source);

}  // namespace sg
