// The scene as the planner tests it, for pictures: every box (walls included) as the oriented
// box it is, and every door's hinge, leaf and handle, closed and at a few opening angles, so
// that a front end draws exactly what the planner tested instead of a copy of its formulas.
#pragma once

#include <nlohmann/json.hpp>

#include "modus/world/scene.hpp"

namespace modus {

// {name, bounds: {min, max} | null, boxes: [{name, center [x, z], half_size [x, z], height,
// yaw}], doors: [{name, width, thickness, height, max_angle, handle_depth, hinge [x, y, z],
// closed_yaw, opening_turn, poses: [{angle, leaf (a box as above), corners [[x, z] x 4],
// handle [x, y, z] (the front face's grip), back_handle}]}]}. Angles and yaws in radians; a yaw turns the box's own +X
// (its length) from +X toward -Z, as three.js's rotation.y does; a door's leaf stands at yaw closed_yaw + opening_turn
// * angle, turning about its hinge.
nlohmann::json scene_geometry_json(const Scene& scene);

}  // namespace modus
