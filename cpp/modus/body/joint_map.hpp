// The joint map: what each joint of a humanoid skeleton is (hips, spine, neck, head, each
// side's arm and leg joints) and which part of the body it belongs to, resolved once per
// skeleton. Everything that needs to know a joint's role (the body model, self-collision,
// foot plants, the arm and leg IK, torso avoidance, the mannequin) reads it here.
//
// Names come from naming tables, one per naming scheme (CMU's BVH, Mixamo, ...): a new scheme
// is a new table, not new code. The parts of the joints a table does not name (the spine
// between hips and chest, the neck, fingers, toes' children) follow from the hierarchy.
#pragma once

#include <string>
#include <vector>

#include "modus/core/side.hpp"
#include "modus/motion/foot_plants.hpp"
#include "modus/motion/skeleton.hpp"

namespace modus {

// A naming scheme: candidate names per role, first match wins. In limb names "{Side}" stands
// for Left or Right and "{S}" for L or R.
struct JointNaming {
  std::string scheme;                                           // "CMU", "Mixamo": for messages
  std::vector<std::string> hips, head;                          // the hips default to the root; the head is optional
  std::vector<std::string> clavicle, upper_arm, forearm, hand;  // clavicle: optional
  std::vector<std::string> hip, upper_leg, lower_leg, foot,
      toe;  // hip (a joint between the hips and the thigh): optional
};

// The tables the core knows.
const std::vector<JointNaming>& builtin_joint_namings();

enum class BodyPart {
  Torso,
  Neck,
  Head,
  Clavicle,
  UpperArm,
  Forearm,
  Hand,
  Finger,
  Hip,
  Thigh,
  Shin,
  Foot,
  Toe,
  Other
};

// One side's limb joints; -1 where an optional one is missing.
struct LimbJoints {
  int clavicle = -1;
  int shoulder = -1;  // turns the upper arm
  int elbow = -1;     // turns the forearm
  int wrist = -1;     // turns the hand
  int hip = -1;
  int thigh = -1;  // turns the upper leg
  int knee = -1;   // turns the lower leg
  int ankle = -1;  // turns the foot
  int toe = -1;
};

class JointMap {
 public:
  JointMap() = default;
  // Resolves the roles with the first table that places them all; throws InputError naming
  // the roles the closest table could not place.
  explicit JointMap(const Skeleton& skeleton, const std::vector<JointNaming>& namings = builtin_joint_namings());

  const std::string& scheme() const { return scheme_; }
  int hips() const { return hips_; }
  int chest() const { return chest_; }  // where the arms and the neck branch off
  int head() const { return head_; }    // -1 when there is none
  // The spine from the hips up (the hips left out) to the chest, each joint the child of the one before.
  const std::vector<int>& spine() const { return spine_; }
  const LimbJoints& limbs(Side side) const { return limbs_[static_cast<int>(side)]; }
  BodyPart part(int joint) const { return parts_[joint]; }
  // The side a joint belongs to; false for the trunk and the head.
  bool sided(int joint, Side& side) const;
  FootJoints feet() const;

 private:
  // Parts, sides, the chest and the spine from the roles placed; chest_ stays -1 when the arms
  // do not hang from the spine above the hips.
  void place_parts(const Skeleton& skeleton);

  std::string scheme_;
  int hips_ = -1, chest_ = -1, head_ = -1;
  std::vector<int> spine_;
  LimbJoints limbs_[2];
  std::vector<BodyPart> parts_;
  std::vector<int> sides_;  // -1 none, else a Side
};

}  // namespace modus
