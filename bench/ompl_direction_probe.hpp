// Which way the installed OMPL's RRTConnect orders the two states when it checks a motion, in
// each tree: a small free problem (one coordinate and time) whose motion validator accepts
// everything and records, for each call checkMotion(s1, s2), which argument is the state
// already in a tree. The timed validator of ompl_rrt_connect.hpp is right for both trees when
// start-tree motions come as (tree node, new state) and goal-tree ones as (new state, tree
// node): both are then in the path's order, start to goal.
#pragma once

namespace modus_bench {

struct DirectionProbe {
  long start_tree_node_first = 0, start_tree_node_second = 0;
  long goal_tree_node_first = 0, goal_tree_node_second = 0;
  long unclassified = 0;  // the joining motion (both states known) and any oddity

  bool path_order() const {
    return start_tree_node_first > 0 && start_tree_node_second == 0 && goal_tree_node_second > 0 &&
           goal_tree_node_first == 0;
  }
};

DirectionProbe probe_rrt_connect_direction();

}  // namespace modus_bench
