// What the skills change in the world, per search-tree node: how far each door stands open and
// what a hand holds. Nodes refer to states by index; a skill that changes something adds a
// state. State 0 is the scene as given (every door closed, the hands free).
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "modus/core/hashing.hpp"
#include "modus/core/math.hpp"
#include "modus/core/side.hpp"
#include "modus/world/box.hpp"
#include "modus/world/scene.hpp"

namespace modus {

// A hand holding a door's handle, and the layer's posture at the last frame so that the next
// partial motion can continue from it.
struct Grasp {
  int door = -1;                    // -1: the hands are free
  DoorFace face = DoorFace::Front;  // whose handle
  Side side = Side::Right;
  double swivel = 0.0;
  Quat hand_in_leaf = Quat::Identity();  // the hand's world orientation relative to the leaf's turn
  std::vector<Quat> layer_end;           // the whole posture's local rotations at the last frame
  double torso_angle = 0.0;              // torso avoidance at the last frame (radians)
  Vec3 torso_axis = Vec3::UnitX();
};

struct WorldState {
  std::vector<double> door_angles;  // radians, per scene door
  Grasp grasp;
};

class WorldStates {
 public:
  explicit WorldStates(const Scene& scene) : scene_(scene) { reset(); }
  void reset() {
    states_.assign(1, WorldState{std::vector<double>(scene_.doors.size(), 0.0), {}});
    boxes_.clear();
  }
  int add(WorldState state) {
    states_.push_back(std::move(state));
    return static_cast<int>(states_.size()) - 1;
  }
  const WorldState& operator[](int i) const { return states_[i]; }
  int size() const { return static_cast<int>(states_.size()); }
  // What tells states apart for the search's duplicate detection: door angles to 2 degrees, and
  // which hand holds which door.
  uint64_t signature(int i) const {
    Fnv1a hash;
    for (double a : states_[i].door_angles)
      hash.word(static_cast<uint64_t>(static_cast<int64_t>(std::floor(rad_to_deg(a) / 2.0))));
    hash.word(static_cast<uint64_t>(static_cast<int64_t>(states_[i].grasp.door)));
    hash.word(static_cast<uint64_t>(static_cast<int64_t>(states_[i].grasp.side)));
    hash.word(static_cast<uint64_t>(states_[i].grasp.face));
    return hash.value();
  }
  // The scene's boxes and the door leaves as they stand in state i.
  const std::vector<Box>& obstacles(int i) {
    if (static_cast<int>(boxes_.size()) <= i) boxes_.resize(i + 1);
    std::vector<Box>& b = boxes_[i];
    if (b.empty()) {
      b = scene_.boxes;
      for (size_t d = 0; d < scene_.doors.size(); ++d) b.push_back(scene_.doors[d].leaf_box(states_[i].door_angles[d]));
    }
    return b;
  }

 private:
  const Scene& scene_;
  std::deque<WorldState> states_;       // a deque: references stay valid as states are added
  std::deque<std::vector<Box>> boxes_;  // cache of obstacles(i); a deque keeps references valid
};

}  // namespace modus
