// The environment a plan runs in: boxes standing on the floor (walls are boxes too), doors and
// optional floor bounds. Plain data; where the character starts and is to go is the query's
// (planner/plan_query.hpp), and parsing is in io/scene_json.
#pragma once

#include <string>
#include <vector>

#include "modus/world/box.hpp"
#include "modus/world/door.hpp"

namespace modus {

struct Scene {
  std::string name;
  std::vector<Box> boxes;
  std::vector<Door> doors;  // their leaves move: not in boxes
  bool has_bounds = false;
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;

  bool inside_bounds(double x, double z, double margin) const;
};

}  // namespace modus
