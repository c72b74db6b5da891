// Walking distance to the goal over the floor plan: a grid over the floor, boxes inflated by a
// clearance, Dijkstra from the goal. It is the planner's heuristic (better than the straight
// line around walls) and tells at once when walls cut the goal off from the start. Doorways
// whose door is still to be opened are portals: passable, at a cost for each crossing.
#pragma once

#include <vector>

#include "modus/world/box.hpp"

namespace modus {

struct FloorPlan {
  double min_x = 0, min_z = 0, max_x = 0, max_z = 0;  // the grid covers this rectangle
  double cell = 0.1;
  struct Block {
    Box box;
    double clearance;  // cells whose centre comes within this of the box are blocked
  };
  struct Portal {
    Box region;   // cells whose centre lies in its footprint are never blocked...
    double cost;  // ...and entering them from outside costs this, added to the walk
  };
  std::vector<Block> blocks;
  std::vector<Portal> portals;
};

class FloorDistance {
 public:
  FloorDistance(const FloorPlan& plan, double goal_x, double goal_z);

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
