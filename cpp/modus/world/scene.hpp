// The environment: boxes standing on the floor (walls are boxes too), doors, optional floor
// bounds, the start pose and the goal region. Plain data; parsing is in scene_json.
#pragma once

#include <string>
#include <vector>

#include "modus/core/math.hpp"
#include "modus/world/box.hpp"
#include "modus/world/door.hpp"

namespace modus {

struct Scene {
  std::string name;
  std::vector<Box> boxes;
  std::vector<Door> doors;  // their leaves move: not in boxes
  bool has_bounds = false;
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;
  GroundPose start;
  double goal_x = 0, goal_z = 0, goal_radius = 0.25;

  bool inside_bounds(double x, double z, double margin) const;
};

}  // namespace modus
