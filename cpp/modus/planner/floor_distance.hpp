// Walking distance to the goal over the floor plan: a grid around the scene, boxes slightly
// inflated, Dijkstra from the goal. It is the planner's heuristic (better than the straight
// line around walls) and tells at once when walls cut the goal off from the start.
#pragma once

#include <vector>

#include "modus/world/scene.hpp"

namespace modus {

class FloorDistance {
 public:
  // Covers the scene's bounds (which must be set) at `cell` metres per cell; a cell is
  // blocked when its centre is within `inflate` of a box.
  FloorDistance(const Scene& scene, double goal_x, double goal_z, double cell, double inflate);

  // Distance from (x, z) to the goal along free cells; infinity when cut off or outside.
  double at(double x, double z) const;
  bool reachable(double x, double z) const;

 private:
  int index(double x, double z) const;
  double min_x_, min_z_, cell_;
  int nx_ = 0, nz_ = 0;
  std::vector<double> distance_;
};

}  // namespace modus
