// The assembled motion of a plan as skills lay their layers on it: the character, the state
// of the scene's objects per frame, and the frames where a hand holds a handle.
#pragma once

#include <vector>

#include "modus/motion/motion.hpp"

namespace modus {

struct HandContact {
  int door = -1;                     // -1: no contact at the frame
  int wrist = -1;                    // the holding hand's joint
  Vec3 grip_in_hand = Vec3::Zero();  // the grip point in the hand joint's frame
  Vec3 handle = Vec3::Zero();        // where the handle is at the frame
};

struct LayeredMotion {
  Motion motion;
  Motion base;                                   // the motion before any layer
  std::vector<std::vector<double>> door_angles;  // [door][frame], radians
  std::vector<HandContact> contact;              // per frame

  void reset_layers(int doors) {
    base = motion;
    door_angles.assign(doors, std::vector<double>(motion.frames(), 0.0));
    contact.assign(motion.frames(), HandContact{});
  }
  // A door keeps the angle it was left at: from `frame` on, until another layer moves it.
  void hold_door(int door, int frame, double angle) {
    for (int f = frame; f < motion.frames(); ++f) door_angles[door][f] = angle;
  }
};

}  // namespace modus
