// The multi-modal search's tuning: the heuristic, duplicate detection and grid culling. Each
// number says why it is what it is; the skills have parameters of their own.
#pragma once

namespace modus {

struct SearchParams {
  // f = g + w h; above 1 trades optimality for speed.
  double heuristic_weight = 2.0;
  // Each change of mode still ahead (tau's fewest steps from the node's mode to the goal's)
  // adds this to h: an estimate of what a manipulation costs, which also lets branches that
  // got further through the task go first.
  double mode_change_cost_m = 0.5;
  // Duplicate states: same mode, graph node and world state, same floor cell and heading bin.
  double closed_cell_m = 0.1;
  double closed_heading_deg = 10.0;
  // The walking-distance heuristic's floor grid.
  double floor_cell_m = 0.1;
  // The heuristic's floor keeps this far from every box: no root comes nearer (the torso and
  // the swinging arms stand out further), so gaps the body cannot use read as closed.
  double floor_clearance_m = 0.15;
  // Behind doors left open it keeps half a body's width, so that a gap the body cannot pass
  // reads as closed (and the search does not flood the room in front of a door opened too little).
  double settled_clearance_m = 0.25;
  // A mode whose way on goes through a skill acting at one place heads there first; h counts
  // the walk to within this of that place (where the skill can take over) plus the rest.
  double subgoal_radius_m = 0.5;
  // Without floor bounds the search keeps within this of the start, the goal and every box,
  // so that an unreachable goal exhausts the search instead of running into the time limit.
  double unbounded_room_m = 2.0;
  // Grid culling (paper 4.1): at most this many tree nodes per floor cell of this size, mode
  // and heading quadrant; 0 is no culling. Fewer nodes per cell spread the search
  // (exploration), more let it dig into one region (exploitation); narrow passages want more.
  double cull_cell_m = 0.5;
  int cull_max_nodes = 40;
};

}  // namespace modus
