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
  // The heuristic's floor keeps this far from every box and every door leaf left open: no root
  // comes nearer (the torso and the swinging arms stand out further), so gaps the body cannot
  // use read as closed.
  double floor_clearance_m = 0.15;
  // A door still to be opened on the way (closed, or open too little to pass) adds this to h
  // for each crossing: the three mode changes of reaching, opening and letting go. A task
  // whose door modes are optional then walks round a door it does not need.
  double door_crossing_cost_m = 1.5;
  // A door let go lets the body through once its leaf leaves this much of the doorway free
  // (the body with its swinging arms is about this wide); less, and it is still to be opened.
  double door_passage_m = 0.6;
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
