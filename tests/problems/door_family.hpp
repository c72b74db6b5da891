// A seeded family of door problems, as a new user would make them: a wall with a door of any
// standard size (0.8-1.2 m wide, handle at 0.9-1.1 m, 0.05-0.12 m from the free edge), hinged
// on either side, opening away from the character or towards it, placed and turned anywhere,
// the start anywhere on one side and the goal anywhere on the other; some with furniture near
// the door (as the paper's Figure 6), some beside a wall corner, some with two doors in
// sequence (through a small room), some with the goal on the start's own side (the door is not
// needed). Each problem is a scene file's text, read by the core's own reader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace modus::problems {

struct DoorProblem {
  std::string name;   // "door-17"
  std::string scene;  // scene JSON text (assets/scenes format), with its task
  // What the problem is, for statistics by kind.
  double width = 0.9, handle_height = 1.0, handle_offset = 0.08;
  bool pull = false;         // the first door opens towards the character
  bool hinge_right = false;  // the first door's hinge is on the right, seen from the start's side
  std::string layout;        // "plain", "obstacles", "corner", "two doors", "same side"
  int doors = 1;
  bool crosses = true;  // the goal lies beyond the door(s)
};

// `count` problems from `seed`; every kind and every width class comes up.
std::vector<DoorProblem> door_family(int count, uint64_t seed);

// The task of door scenes: locomotion, then as often as needed reach -> open -> release ->
// locomotion, each door mode optional (the goal mode is locomotion).
std::string door_task_json();

}  // namespace modus::problems
